// Left and right halves of the default head mirror each other: skin vertices with their rig
// attributes, and the muscle pairs.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <toml++/toml.h>

#include "heads/head_files.h"

namespace yuz::test {
namespace {

using Key = std::array<long long, 3>;
Key key_of(const glm::dvec3& p) {
    return {std::llround(p.x * 1000), std::llround(p.y * 1000), std::llround(p.z * 1000)};
}

TEST(DefaultHeadSymmetry, EveryVertexHasAMirrorImageWithTheSameRig) {
    const ObjSkin skin = read_obj_skin(default_head_dir() / "skin.obj");
    const auto attr = read_attributes(default_head_dir() / "skin.attr");
    ASSERT_EQ(attr.size(), skin.positions.size());
    std::map<Key, std::size_t> at;
    for (std::size_t v = 0; v < skin.positions.size(); ++v) at[key_of(skin.positions[v])] = v;
    std::size_t missing = 0, different = 0;
    for (std::size_t v = 0; v < skin.positions.size(); ++v) {
        const glm::dvec3 p = skin.positions[v];
        const auto it = at.find(key_of({-p.x, p.y, p.z}));
        if (it == at.end()) {
            ++missing;
            continue;
        }
        const AttrLine &a = attr[v], &b = attr[it->second];
        const char mirrored_lid = a.lid == 'L' ? 'R' : a.lid == 'R' ? 'L' : '-';
        if (a.tag != b.tag || std::abs(a.jaw - b.jaw) > 1e-4 || b.lid != mirrored_lid ||
            std::abs(a.lid_weight - b.lid_weight) > 1e-4)
            ++different;
    }
    EXPECT_EQ(missing, 0u);
    EXPECT_EQ(different, 0u);
}

struct MuscleRow {
    glm::dvec3 attachment, insertion;
    double fall_start, fall_finish, zone, clamp;
    std::string tag;
    std::string yields_to_blink;  // "left", "right" or empty
};

glm::dvec3 vec3(const toml::table& t, const char* key) {
    const auto& a = *t.get_as<toml::array>(key);
    return {a[0].value<double>().value(), a[1].value<double>().value(),
            a[2].value<double>().value()};
}

TEST(DefaultHeadSymmetry, HasTheFortyFourMusclesInMirroredPairsOrOnTheMidline) {
    const auto toml = toml::parse_file((default_head_dir() / "head.toml").string());
    std::map<std::string, MuscleRow> muscles;
    for (const auto& node : *toml["muscle"].as_array()) {
        const auto& t = *node.as_table();
        muscles[t["name"].value<std::string>().value()] = {
            vec3(t, "attachment"),
            vec3(t, "insertion"),
            t["fall_start"].value<double>().value(),
            t["fall_finish"].value<double>().value(),
            t["zone_degrees"].value<double>().value(),
            t["clamp"].value<double>().value(),
            t["tag"].value<std::string>().value(),
            t["yields_to_blink"].value_or(std::string())};
    }
    const std::set<std::string> paired = {"Zygomatic_Major",
                                          "Depressor_Anguli_Oris",
                                          "Frontalis_Inner",
                                          "Frontalis_Major",
                                          "Frontalis_Outer",
                                          "Levator_Labii_Alaeque_Nasi",
                                          "Levator_Labii_Alaeque_Nasi_Inner",
                                          "Corrugator_Supercilii",
                                          "Frontalis_Secondary",
                                          "Levator_Anguli_Oris",
                                          "Depressor_Labii_Inferioris",
                                          "Mentalis",
                                          "Risorius",
                                          "Zygomatic_Minor",
                                          "Levator_Labii_Superioris",
                                          "Buccinator",
                                          "Incisivus_Labii_Inferioris",
                                          "Orbicularis_Oculi",
                                          "Orbicularis_Oculi_Palpebral"};
    EXPECT_EQ(muscles.size(), 44u);
    const auto mirror = [](glm::dvec3 p) { return glm::dvec3{-p.x, p.y, p.z}; };
    const auto same = [](glm::dvec3 a, glm::dvec3 b) {
        return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z) < 1e-6;
    };
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const auto& n : paired) pairs.push_back({"L_" + n, "R_" + n});
    pairs.push_back({"Orbicularis_Oris_Left", "Orbicularis_Oris_Right"});
    for (const auto& [l, r] : pairs) {
        ASSERT_TRUE(muscles.count(l)) << l;
        ASSERT_TRUE(muscles.count(r)) << r;
        const auto &a = muscles[l], &b = muscles[r];
        EXPECT_TRUE(same(mirror(a.attachment), b.attachment)) << l;
        EXPECT_TRUE(same(mirror(a.insertion), b.insertion)) << l;
        EXPECT_EQ(a.fall_start, b.fall_start) << l;
        EXPECT_EQ(a.fall_finish, b.fall_finish) << l;
        EXPECT_EQ(a.zone, b.zone) << l;
        EXPECT_EQ(a.tag, b.tag) << l;
        // A lower lid's raiser yields to its own eye's blink: the mirror image to the other's.
        const std::string mirrored_eye = a.yields_to_blink == "left"    ? "right"
                                         : a.yields_to_blink == "right" ? "left"
                                                                        : "";
        EXPECT_EQ(b.yields_to_blink, mirrored_eye) << l;
        if (!a.yields_to_blink.empty()) EXPECT_EQ(a.yields_to_blink, "left") << l;
        if (l.rfind("L_", 0) == 0) EXPECT_GT(a.insertion.x, 0) << l << " is on the face's left";
    }
    for (const char* mid : {"Orbicularis_Oris_Upper", "Orbicularis_Oris_Lower",
                            "Orbicularis_Oris_Protrude", "Procerus"}) {
        ASSERT_TRUE(muscles.count(mid)) << mid;
        EXPECT_EQ(muscles[mid].attachment.x, 0) << mid;
        EXPECT_EQ(muscles[mid].insertion.x, 0) << mid;
        EXPECT_EQ(muscles[mid].yields_to_blink, "") << mid << " is on the midline, of no one eye";
    }
}

}  // namespace
}  // namespace yuz::test

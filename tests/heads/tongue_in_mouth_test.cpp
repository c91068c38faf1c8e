// The default head's tongue lies inside the mouth as a real one does: inside the lower dental
// arch, clear of every tooth and gum of both rows, and in the cavity between the floor of the
// mouth and the palate, at rest and in every letter's posture (d t n and l raise its tip to
// behind the upper incisors). Its back once ran through the lower premolars and molars, hidden
// inside the mouth.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec4.hpp>
#include <glm/vector_relational.hpp>

#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "heads/default_head.h"
#include "heads/head_files.h"
#include "heads/skin_rays.h"
#include "script/parser.h"
#include "script/utterance.h"
#include "timeline/timeline.h"

namespace yuz::test {
namespace {

using Solid = PartSurface;  // one closed surface of a posed part

// The tongue, closed: its back is open (it goes on into the throat), so a fan from the open
// rim's centre caps it there.
Solid closed_tongue(const PosedHead& posed) {
    Solid s = part_surface(posed, "tongue");
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (const auto& t : s.triangles)
        for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> rim;
    glm::dvec3 centre{0.0};
    for (const auto& [e, n] : uses)
        if (!uses.count({e.second, e.first})) rim.push_back(e), centre += s.positions[e.first];
    if (rim.empty()) return s;
    s.positions.push_back(centre / double(rim.size()));
    const auto c = static_cast<std::uint32_t>(s.positions.size() - 1);
    for (const auto& [a, b] : rim) s.triangles.push_back({b, a, c});
    return s;
}

// How many of `points` lie inside the closed `solid` (an odd number of its surface's crossings
// straight up from the point), and one of them.
std::pair<std::size_t, glm::dvec3> inside(const std::vector<glm::dvec3>& points,
                                          const Solid& solid) {
    const AxisRays up(solid.positions, solid.triangles, 1, +1);
    std::size_t n = 0;
    glm::dvec3 example{0.0};
    for (const glm::dvec3& p : points)
        if (up.crossings(p) % 2 == 1) ++n, example = p;
    return {n, example};
}

class TongueInMouth : public ::testing::Test {
  protected:
    // Rest and every letter's posture, posed.
    static std::vector<std::pair<std::string, PosedHead>> postures() {
        std::vector<std::pair<std::string, PosedHead>> out;
        out.emplace_back("rest", pose(default_head(), FaceState{}));
        for (int i = 0; i < kVisualClassCount; ++i) {
            const auto c = static_cast<VisualClass>(i);
            FaceState s;
            add_pose(s, default_database().posture(c));
            s.tongue = default_database().posture(c).tongue;
            out.emplace_back(visual_class_key(c), pose(default_head(), s));
        }
        return out;
    }
    // The face between letters as a clip says `text` on this head (thesis inbetweens, or the
    // coarticulated mouth): `count` frames between the keys of letters `from` and `from + 1`.
    static std::vector<std::pair<std::string, PosedHead>> between(
        std::string_view text, std::size_t from, bool coarticulated, bool rest_tongue,
        int count = 6) {
        Diagnostics d;
        const Utterance u =
            make_utterance(parse_script(text, {"s.txt", 1, 1}, ScriptEncoding::Utf8, d), d);
        const AnimationDesc a;
        const LetterTimes times = fixed_rate_letter_times(u, a);
        std::optional<CoarticulationModel> model;
        if (coarticulated) model = load_coarticulation_model(default_coarticulation_file(), d);
        Timeline t = model ? build_timeline(u, default_database(), a, times, *model)
                           : build_timeline(u, default_database(), a, times);
        EXPECT_FALSE(d.has_errors());
        if (rest_tongue) t.use_rest_tongue(default_head().tongue.value().rest);
        const std::vector<LetterKey> keys = t.letter_keys();
        std::vector<std::pair<std::string, PosedHead>> out;
        for (int i = 1; i <= count; ++i) {
            const Ticks at = keys[from].time + (keys[from + 1].time - keys[from].time) * i /
                                                   (count + 1);
            out.emplace_back(std::string(text) + " at tick " + std::to_string(at),
                             pose(default_head(), t.state_at(at)));
        }
        return out;
    }
};

void expect_none(const std::string& posture, const std::string& what,
                 const std::pair<std::size_t, glm::dvec3>& found) {
    if (std::getenv("YUZ_TEST_VERBOSE") && found.first)
        std::printf("%s: %zu %s, e.g. (%.1f, %.1f, %.1f)\n", posture.c_str(), found.first,
                    what.c_str(), found.second.x, found.second.y, found.second.z);
    EXPECT_EQ(found.first, 0u) << posture << ": " << what << ", e.g. (" << found.second.x << ", "
                               << found.second.y << ", " << found.second.z << ")";
}

// No tongue vertex is inside a tooth or a gum of either row, and no tooth or gum vertex is
// inside the tongue (so neither pokes through the other between vertices).
TEST_F(TongueInMouth, ClearOfEveryToothAndGum) {
    for (const auto& [name, posed] : postures()) {
        const Solid tongue = closed_tongue(posed);
        for (const char* row : {"teeth_lower", "teeth_upper"})
            for (const char* material : {"teeth", "gums"}) {
                const Solid s = part_surface(posed, row, material);
                ASSERT_FALSE(s.triangles.empty()) << row << " " << material;
                const std::string what = std::string(row) + " " + material;
                expect_none(name, "tongue vertices inside the " + what,
                            inside(tongue.positions, s));
                std::vector<glm::dvec3> used;
                for (const auto& t : s.triangles)
                    for (auto v : t) used.push_back(s.positions[v]);
                expect_none(name, what + " vertices inside the tongue", inside(used, tongue));
            }
    }
}

// Between a letter that raises the tongue's tip and one that closes the jaw with no tongue of
// its own, the tip comes down as the jaw closes: it once stayed up into b (the next letter's
// tongue carried over whole) and the closing incisors and gums cut into it.
TEST_F(TongueInMouth, ComesDownAsTheJawClosesAfterD) {
    std::size_t worst = 0;
    for (bool coarticulated : {false, true}) {
        for (const auto& [name, posed] : between("adba", 1, coarticulated, true)) {
            const Solid tongue = closed_tongue(posed);
            for (const char* material : {"teeth", "gums"}) {
                const auto found = inside(tongue.positions, part_surface(posed, "teeth_upper", material));
                expect_none(name + (coarticulated ? " (coarticulated)" : ""),
                            std::string("tongue vertices inside the upper ") + material, found);
            }
        }
        // Without the rest tongue, d's stays up and passes into the upper row (the check above
        // can fail).
        for (const auto& [name, posed] : between("adba", 1, coarticulated, false)) {
            const Solid tongue = closed_tongue(posed);
            for (const char* material : {"teeth", "gums"})
                worst = std::max(
                    worst, inside(tongue.positions, part_surface(posed, "teeth_upper", material)).first);
        }
    }
    if (std::getenv("YUZ_TEST_VERBOSE"))
        std::printf("without the rest tongue: up to %zu tongue vertices in the upper row\n", worst);
    EXPECT_GT(worst, 0u);
}

// The tongue stays in the mouth's cavity: no tongue vertex is inside the skin's body (under
// the floor of the mouth, over the palate, in the cheeks), and no skin vertex inside the
// tongue.
TEST_F(TongueInMouth, BetweenTheFloorOfTheMouthAndThePalate) {
    for (const auto& [name, posed] : postures()) {
        const Solid tongue = closed_tongue(posed);
        const Solid skin = part_surface(posed, "face");
        expect_none(name, "tongue vertices inside the skin", inside(tongue.positions, skin));
        glm::dvec3 lo(1e9), hi(-1e9);
        for (const auto& p : tongue.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        std::vector<glm::dvec3> near;
        for (const auto& p : skin.positions)
            if (glm::all(glm::greaterThan(p, lo)) && glm::all(glm::lessThan(p, hi)))
                near.push_back(p);
        expect_none(name, "skin vertices inside the tongue", inside(near, tongue));
    }
}

}  // namespace
}  // namespace yuz::test

// Bad head files give file, line and column; the classic face loads as the notes say.

#include <gtest/gtest.h>

#include <fstream>

#include <fmt/core.h>

#include "core/error.h"
#include "face/classic_files.h"
#include "face/head_loader.h"
#include "face/synthetic_head.h"

namespace yuz {
namespace {

const std::filesystem::path kClassic =
    std::filesystem::path(YUZ_SHARED_DIR) / "reference" / "parke-waters-face";

TEST(ClassicFace, MirroredHalvesMake882Triangles) {
    const ClassicFace face = load_classic_face(kClassic / "faceline.dat", kClassic / "index.dat");
    EXPECT_EQ(face.file_entry_count, 238u);
    EXPECT_EQ(face.triangles.size(), 882u);
    EXPECT_EQ(face.left_node_count, 256u);
    // Midline nodes are shared: the right half adds only the nodes off it.
    std::size_t midline = 0;
    for (std::size_t i = 0; i < face.left_node_count; ++i) midline += face.positions[i].x == 0;
    EXPECT_EQ(face.positions.size(), 2 * 256 - midline);
    // Node 1 of the file is (0, -2.28, 8.875), a midline node.
    EXPECT_EQ(face.positions[0], glm::vec3(0, -2.28f, 8.875f));
}

TEST(ClassicFace, MuscleFileReadsInsertionThenAttachment) {
    const auto muscles = load_classic_muscles(kClassic / "muscle.dat", MuscleFormula::Waters1987);
    EXPECT_EQ(muscles.size(), 18u);
    EXPECT_EQ(muscles[0].name, "L_Zygomatic_Major");
    EXPECT_EQ(muscles[0].insertion, glm::vec3(-1.57f, -2.221f, 7.82f));  // mouth corner
    EXPECT_EQ(muscles[0].attachment, glm::vec3(-3.805f, 0.868f, 6.6f));  // cheekbone
    EXPECT_FLOAT_EQ(muscles[0].fall_finish, 4.8f);
    EXPECT_FLOAT_EQ(muscles[0].zone_degrees, 45);
    EXPECT_EQ(muscles[0].loc.line, 3);
}

TEST(ClassicFace, BadFilesNameFileAndLine) {
    const auto dir = test::fresh_dir("bad_classic");
    test::write_file(dir / "faceline.dat", "3\n0 0 0\n-1 0 0\n-1 x 0\n");
    test::write_file(dir / "index.dat", "1\n1 2 3 3\n");
    try {
        load_classic_face(dir / "faceline.dat", dir / "index.dat");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.loc().line, 4);
        EXPECT_EQ(e.loc().column, 4);
        EXPECT_NE(std::string(e.what()).find("faceline.dat:4:4:"), std::string::npos) << e.what();
    }
    test::write_file(dir / "faceline.dat", "3\n0 0 0\n-1 0 0\n-1 1 0\n");
    test::write_file(dir / "index.dat", "2\n1 2 3 3\n1000 1 2 4\n");
    try {
        load_classic_face(dir / "faceline.dat", dir / "index.dat");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("index.dat:3:10:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);
    }
    test::write_file(dir / "muscle.dat", "1\nM\n0 0 0\n1 1 1\n0.1 4.8 245.0 1.0\n");
    try {
        load_classic_muscles(dir / "muscle.dat", MuscleFormula::Waters1987);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.loc().line, 5);
        EXPECT_NE(std::string(e.what()).find("zone"), std::string::npos);
    }
}

TEST(HeadToml, LoadsTheSyntheticHead) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("load")));
    EXPECT_EQ(head.name, "synthetic");
    EXPECT_EQ(head.eyes.size(), 2u);
    EXPECT_EQ(head.eyelids.size(), 2u);
    EXPECT_TRUE(head.jaw && head.teeth && head.tongue);
    EXPECT_EQ(head.muscles[1].name, "L_Frontalis");
    EXPECT_EQ(head.muscles[1].formula, MuscleFormula::Waters1987);  // overrides the head
    EXPECT_EQ(head.muscles[0].formula, MuscleFormula::ParkeWaters1996);
    EXPECT_TRUE(head.material_index("teeth"));  // defaults for parts head.toml leaves out
}

TEST(HeadToml, ErrorsNameFileLineAndColumn) {
    struct Case {
        std::string extra, want;
    };
    const std::vector<Case> cases = {
        {"[jaww]\npivot = [0, 0, 0]\n", "unknown key 'jaww' in the head file (known keys: name, units"},
        {"[[muscle]]\nname = \"Y\"\nattachment = [0, 0, 0]\ninsertion = [0, 0, 1]\n"
         "fall_start = \"far\"\n",
         "'fall_start' must be a number, not string"},
        {"[[muscle]]\nname = \"X\"\nattachment = [0, 0]\n", "three numbers"},
        {"bogus = 1\n", "unknown key 'bogus'"},
        {"[materials.lips]\nalbedo = [2, 0, 0]\n", "0 to 1"},
        {"[materials.lips]\nsubsurface_radius = [1, -0.5, 0]\n", "0 to 100 (head units)"},
        {"[hair.eyebrows]\nregion = \"fur\"\n", "the skin has no material `fur`"},
        {"[hair.eyebrows]\nregion = \"skin\"\ncount = -3\n", "must be from 0 to 100000"},
        {"[hair.eyebrows]\nregion = \"skin\"\ncoumt = 5\n", "unknown key 'coumt'"},
        // Expression wrinkles: a depth past 1, a spacing of none.
        {"[materials.lips]\nwrinkles = 2\n", "'wrinkles' must be from 0 to 1"},
        {"[materials.lips]\nwrinkle_spacing = 0\n", "'wrinkle_spacing' must be positive"},
        // A lower lid's raiser yields to the blink of one eye, named by its side.
        {"[[muscle]]\nname = \"Z\"\nattachment = [0, 0, 0]\ninsertion = [0, 0, 1]\n"
         "fall_start = 1\nfall_finish = 2\nzone_degrees = 30\nyields_to_blink = \"middle\"\n",
         "expected \"left\" or \"right\", not `middle`"},
    };
    for (const Case& c : cases) {
        test::SyntheticHead options;
        options.extra_toml = c.extra;
        const auto dir = test::write_synthetic_head(test::fresh_dir("bad_toml"), options);
        const std::string message = test::head_load_error(dir);
        EXPECT_NE(message.find(c.want), std::string::npos) << message;
        EXPECT_NE(message.find("head.toml:"), std::string::npos) << message;
        // "file:line:column:" with a line past the generated part.
        const auto after = message.find("head.toml:") + 10;
        EXPECT_GT(std::stoi(message.substr(after)), 50) << message;
    }
}

// The lips' furrows: a bad value is named at its own line and column in head.toml, and lip
// lines without the mouth they fan from are an error, not furrows drawn about the origin.
TEST(HeadToml, BadLipLinesNameTheirLineAndColumn) {
    struct Case {
        std::string extra, key, want;
    };
    const std::vector<Case> cases = {
        {"[materials.lips]\nmouth_centre = [0, -70, 98]\nlip_lines = 1.5\n", "lip_lines",
         "must be from 0 to 1"},
        {"[materials.lips]\nmouth_centre = [0, -70, 98]\nlip_line_spacing = -0.7\n",
         "lip_line_spacing", "must be positive"},
        {"[materials.lips]\nmouth_centre = [0, -70, 98]\nmouth_half_width = 0\n",
         "mouth_half_width", "must be positive"},
        {"[materials.lips]\nlip_lines = 0.3\n", "lip_lines",
         "needs the lips' mouth_centre or the head's [mouth] stomion"},
    };
    for (const Case& c : cases) {
        test::SyntheticHead options;
        options.extra_toml = c.extra;
        const auto dir = test::write_synthetic_head(test::fresh_dir("bad_lips"), options);
        // Where the key's value stands in the file written.
        std::ifstream in(dir / "head.toml");
        std::string line;
        int number = 0, at = 0;
        while (std::getline(in, line)) {
            ++number;
            if (line.rfind(c.key + " = ", 0) == 0) at = number;
        }
        ASSERT_GT(at, 0);
        const std::string where =
            fmt::format("head.toml:{}:{}:", at, c.key.size() + 4);  // the value's column
        const std::string message = test::head_load_error(dir);
        EXPECT_NE(message.find(where), std::string::npos) << message << " (want " << where << ")";
        EXPECT_NE(message.find(c.want), std::string::npos) << message;
    }
}

// The lips' furrows are drawn about the head's stomion when their material names no centre
// of its own, and about the material's mouth_centre when it does.
TEST(HeadToml, LipLinesCentreOnTheStomionUnlessTheMaterialGivesOne) {
    const auto lips_centre = [](const std::string& extra) {
        test::SyntheticHead options;
        options.extra_toml = extra;
        const auto dir = test::write_synthetic_head(test::fresh_dir("lip_centre"), options);
        const Head head = load_head(dir);
        for (const MaterialParams& m : head.materials)
            if (m.name == "lips") return m.mouth_centre;
        ADD_FAILURE() << "no lips material";
        return glm::vec3(0.0f);
    };
    const std::string mouth = "[mouth]\nstomion = [1, -40, 12]\n";
    EXPECT_EQ(lips_centre(mouth + "[materials.lips]\nlip_lines = 0.3\n"), glm::vec3(1, -40, 12));
    const std::string own = "[materials.lips]\nlip_shade = 0.1\nmouth_centre = [0, -41, 10]\n";
    EXPECT_EQ(lips_centre(mouth + own), glm::vec3(0, -41, 10));
}

TEST(HeadToml, MissingPartsAndBadReferencesAreErrors) {
    const auto dir = test::fresh_dir("missing");
    test::write_file(dir / "head.toml", "name = \"x\"\nunits = \"mm\"\n");
    EXPECT_NE(test::head_load_error(dir).find("the head file needs the key 'mesh'"), std::string::npos) << test::head_load_error(dir);
    test::write_file(dir / "head.toml", "name = \"x\"\nunits = \"mm\"\n[mesh]\nskin = \"nope.obj\"\n");
    EXPECT_NE(test::head_load_error(dir).find("head.toml:4:8:"), std::string::npos) << test::head_load_error(dir);
    test::write_file(dir / "skin.obj",
          "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl teeth\nf 1 2 3\nusemtl scales\nf 1 2 4\n");
    test::write_file(dir / "head.toml", "name = \"x\"\nunits = \"mm\"\n[mesh]\nskin = \"skin.obj\"\n");
    EXPECT_NE(test::head_load_error(dir).find("skin.obj:7:"), std::string::npos) << test::head_load_error(dir);
    test::write_file(dir / "skin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl scales\nf 1 2 3\n");
    EXPECT_NE(test::head_load_error(dir).find("skin.obj:4:"), std::string::npos) << test::head_load_error(dir);
    EXPECT_NE(test::head_load_error(dir).find("scales"), std::string::npos);
    test::write_file(dir / "skin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    test::write_file(dir / "skin.attr", "UPPER 0 - 0\nLOWER 0.5 - 0\nSIDEWAYS 0 - 0\n");
    test::write_file(
        dir / "head.toml",
        "name = \"x\"\nunits = \"mm\"\n[mesh]\nskin = \"skin.obj\"\nattributes = \"skin.attr\"\n");
    EXPECT_NE(test::head_load_error(dir).find("skin.attr:3:1:"), std::string::npos) << test::head_load_error(dir);
    test::write_file(dir / "skin.attr", "UPPER 0 - 0\nLOWER 0.5 L 1\nBOTH 0 - 0\n");
    EXPECT_NE(test::head_load_error(dir).find("skin.attr:2:"), std::string::npos) << test::head_load_error(dir);
    test::write_file(dir / "skin.attr", "UPPER 0 - 0\n");
    EXPECT_NE(test::head_load_error(dir).find("1 entries for the skin's 3 vertices"), std::string::npos);
    // Classic muscles (read in place, by absolute path) with a tag for a muscle they lack.
    test::write_file(dir / "head.toml",
          "name = \"x\"\nunits = \"mm\"\n[mesh]\nskin = \"skin.obj\"\n[muscles]\nclassic = \"" +
              (kClassic / "muscle.dat").string() +
              "\"\ntags = { L_Zygomatic_Major = \"LOWER\", L_Nose = \"UPPER\" }\n");
    EXPECT_NE(test::head_load_error(dir).find("head.toml:7:"), std::string::npos) << test::head_load_error(dir);
    EXPECT_NE(test::head_load_error(dir).find("L_Nose"), std::string::npos);
}

}  // namespace
}  // namespace yuz

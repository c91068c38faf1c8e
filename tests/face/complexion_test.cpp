// The skin's complexion (skin.attr's tint columns) and wrinkle map (the column after them):
// loaded per vertex, the tint kept through posing and render-time subdivision, both optional
// for old heads, and bad values named by file:line:column.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <glm/common.hpp>

#include "core/error.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "face/synthetic_head.h"

namespace yuz {
namespace {

// A square of skin in four triangles about a middle vertex, with `attr` as its skin.attr;
// `extra_toml` is appended to its head.toml.
std::filesystem::path square_head(const std::string& name, const std::string& attr,
                                  const std::string& extra_toml = "") {
    const auto dir = test::fresh_dir(name);
    test::write_file(dir / "skin.obj",
          "v -10 -10 0\nv 10 -10 0\nv 10 10 0\nv -10 10 0\nv 0 0 1\n"
          "f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n");
    test::write_file(dir / "skin.attr", attr);
    test::write_file(dir / "head.toml",
          "name = \"square\"\nunits = \"mm\"\n[mesh]\nskin = \"skin.obj\"\n"
          "attributes = \"skin.attr\"\n" + extra_toml);
    return dir;
}

// The head at rest with its skin subdivided twice.
PosedHead refined_rest_pose(const Head& head) {
    PoseOptions options;
    options.refine = 2;
    return pose(head, FaceState{}, options);
}

// The same skin.attr line for each of the square's five vertices.
std::string on_every_vertex(const std::string& line) {
    std::string out;
    for (int v = 0; v < 5; ++v) out += line;
    return out;
}

const char* kTinted =
    "# TAG JAW_WEIGHT LID LID_WEIGHT TINT_R TINT_G TINT_B\n"
    "BOTH 0 - 0 1.1 0.9 0.9\nBOTH 0 - 0 1.1 0.9 0.9\nBOTH 0 - 0 0.8 0.85 0.9\n"
    "BOTH 0 - 0 0.8 0.85 0.9\nBOTH 0 - 0 1 1 1\n";

TEST(Complexion, LoadsOneTintPerVertexAndPosesWithIt) {
    const Head head = load_head(square_head("complexion_ok", kTinted));
    ASSERT_EQ(head.skin.complexion.size(), 5u);
    EXPECT_FLOAT_EQ(head.skin.complexion[0].r, 1.1f);
    EXPECT_FLOAT_EQ(head.skin.complexion[2].g, 0.85f);
    const PosedHead posed = pose(head, FaceState{});
    ASSERT_EQ(posed.meshes[0].part, "face");
    EXPECT_EQ(posed.meshes[0].tint, head.skin.complexion);
}

TEST(Complexion, SubdividedSkinCarriesASmoothTintWithinTheControlValues) {
    const Head head = load_head(square_head("complexion_refined", kTinted));
    const PosedHead posed = refined_rest_pose(head);
    const PosedMesh& face = posed.meshes[0];
    ASSERT_EQ(face.tint.size(), face.positions.size());
    ASSERT_GT(face.tint.size(), 5u);
    for (const glm::vec3& t : face.tint) {
        EXPECT_GE(t.r, 0.8f - 1e-6f);
        EXPECT_LE(t.r, 1.1f + 1e-6f);
    }
    // Smooth: the red changes by at most half as much along a refined edge as along the
    // control mesh's sides (0.3 from the red bottom to the darker top), yet still varies.
    float step = 0, low = 2, high = 0;
    for (const glm::uvec3& t : face.triangles)
        for (int k = 0; k < 3; ++k)
            step = std::max(step, std::abs(face.tint[t[k]].r - face.tint[t[(k + 1) % 3]].r));
    for (const glm::vec3& t : face.tint) {
        low = std::min(low, t.r);
        high = std::max(high, t.r);
    }
    EXPECT_LT(step, 0.15f);
    EXPECT_GT(high - low, 0.15f);
}

TEST(Complexion, AHeadWithoutTintColumnsIsOneEvenColour) {
    const Head head = load_head(square_head("complexion_none",
                                            "BOTH 0 - 0\nBOTH 0 - 0\nBOTH 0 - 0\nBOTH 0 - 0\n"
                                            "BOTH 0 - 0\n"));
    EXPECT_TRUE(head.skin.complexion.empty());
    EXPECT_TRUE(pose(head, FaceState{}).meshes[0].tint.empty());
}

// Loads a square head (in a folder called `name`) whose skin.attr has `bad` as its second line
// among four `ok` lines, and expects the load to fail naming skin.attr:`where` and saying `what`.
struct AttrErrors {
    std::string name, ok;
    void operator()(const std::string& bad, const std::string& where,
                    const std::string& what) const {
        const std::string e = test::head_load_error(square_head(name, ok + bad + ok + ok + ok));
        EXPECT_NE(e.find("skin.attr:" + where + ":"), std::string::npos) << e;
        EXPECT_NE(e.find(what), std::string::npos) << e;
    }
};

TEST(Complexion, BadTintsNameFileLineAndColumn) {
    const AttrErrors expect_error{"complexion_bad", "BOTH 0 - 0 1 1 1\n"};
    expect_error("BOTH 0 - 0 1 -0.2 1\n", "2:14", "TINT_G must be a number of 0 or more");
    expect_error("BOTH 0 - 0 1 1 pink\n", "2:16", "found `pink`");
    expect_error("BOTH 0 - 0 nan 1 1\n", "2:12", "TINT_R");
    expect_error("BOTH 0 - 0 1 1\n", "2:1", "found 6 fields");
    // One line without the tint when the others have it.
    expect_error("BOTH 0 - 0\n", "2:1", "the entry on line 1 has 7");
    // Too few entries for the skin's vertices: named at the file's end.
    const std::string short_file = expect_error.ok + expect_error.ok;
    const std::string e = test::head_load_error(square_head("complexion_short", short_file));
    EXPECT_NE(e.find("2 entries for the skin's 5 vertices"), std::string::npos) << e;
}

TEST(WrinkleMap, LoadsOneValuePerVertexAfterTheTint) {
    const Head head = load_head(square_head("wrinkle_ok",
                                            "BOTH 0 - 0 1 1 1 1\nBOTH 0 - 0 1 1 1 0.5\n"
                                            "BOTH 0 - 0 1 1 1 0\nBOTH 0 - 0 1 1 1 1\n"
                                            "BOTH 0 - 0 1 1 1 0.25\n"));
    ASSERT_EQ(head.skin.wrinkle.size(), 5u);
    EXPECT_FLOAT_EQ(head.skin.wrinkle[1], 0.5f);
    EXPECT_FLOAT_EQ(head.skin.wrinkle[2], 0.0f);
    EXPECT_EQ(head.skin.complexion.size(), 5u);
    // Without the column there is no map: the skin creases fully everywhere.
    EXPECT_TRUE(load_head(square_head("wrinkle_none", kTinted)).skin.wrinkle.empty());
}

TEST(WrinkleMap, BadValuesNameFileLineAndColumn) {
    const AttrErrors expect_error{"wrinkle_bad", "BOTH 0 - 0 1 1 1 1\n"};
    expect_error("BOTH 0 - 0 1 1 1 1.5\n", "2:18", "WRINKLE must be a number from 0 to 1");
    expect_error("BOTH 0 - 0 1 1 1 deep\n", "2:18", "found `deep`");
    // One line without the map when the others have it.
    expect_error("BOTH 0 - 0 1 1 1\n", "2:1", "the entry on line 1 has 8");
}

// The wrinkle map's spacing column, after its depth: finer furrows where the skin is thin.
TEST(WrinkleMap, LoadsTheSpacingShareAfterTheDepth) {
    const Head head = load_head(square_head("wrinkle_spacing_ok",
                                            "BOTH 0 - 0 1 1 1 1 1\nBOTH 0 - 0 1 1 1 0.5 0.5\n"
                                            "BOTH 0 - 0 1 1 1 0 1\nBOTH 0 - 0 1 1 1 1 0.25\n"
                                            "BOTH 0 - 0 1 1 1 0.25 1\n"));
    ASSERT_EQ(head.skin.wrinkle_spacing.size(), 5u);
    EXPECT_FLOAT_EQ(head.skin.wrinkle_spacing[1], 0.5f);
    EXPECT_FLOAT_EQ(head.skin.wrinkle_spacing[3], 0.25f);
    EXPECT_FLOAT_EQ(head.skin.wrinkle[3], 1.0f);
    // Without it, the material's spacing everywhere.
    EXPECT_TRUE(
        load_head(square_head("wrinkle_spacing_none", on_every_vertex("BOTH 0 - 0 1 1 1 1\n")))
            .skin.wrinkle_spacing.empty());
}

TEST(WrinkleMap, BadSpacingsNameFileLineAndColumn) {
    const AttrErrors expect_error{"wrinkle_spacing_bad", "BOTH 0 - 0 1 1 1 1 1\n"};
    expect_error("BOTH 0 - 0 1 1 1 1 0\n", "2:20", "WRINKLE_SPACING must be over 0");
    expect_error("BOTH 0 - 0 1 1 1 1 2\n", "2:20", "WRINKLE_SPACING must be a number from 0 to 1");
    expect_error("BOTH 0 - 0 1 1 1 1 fine\n", "2:20", "found `fine`");
    expect_error("BOTH 0 - 0 1 1 1 1\n", "2:1", "the entry on line 1 has 9");
}

// The furrow guide's two columns, after the spacing: the guide's value (any number, head
// units) and its weight.
TEST(WrinkleMap, LoadsTheFurrowGuideAfterTheSpacing) {
    // Without the columns there is no guide.
    EXPECT_TRUE(
        load_head(square_head("furrow_guide_none", on_every_vertex("BOTH 0 - 0 1 1 1 1 1\n")))
            .skin.furrow_guide.empty());
    const Head head = load_head(square_head("furrow_guide_ok",
                                            "BOTH 0 - 0 1 1 1 1 1 -12.5 1\n"
                                            "BOTH 0 - 0 1 1 1 1 1 0 0\n"
                                            "BOTH 0 - 0 1 1 1 1 1 3.25 0.5\n"
                                            "BOTH 0 - 0 1 1 1 1 1 40 1\n"
                                            "BOTH 0 - 0 1 1 1 1 1 7 0.25\n"));
    ASSERT_EQ(head.skin.furrow_guide.size(), 5u);
    EXPECT_FLOAT_EQ(head.skin.furrow_guide[0].x, -12.5f);
    EXPECT_FLOAT_EQ(head.skin.furrow_guide[2].x, 3.25f);
    EXPECT_FLOAT_EQ(head.skin.furrow_guide[2].y, 0.5f);
    EXPECT_FLOAT_EQ(head.skin.wrinkle_spacing[2], 1.0f);
}

// Posed with the skin subdivided, the guide's values and weights are refined with it, each
// within the control vertices' (the two travel packed together through the refiner).
TEST(WrinkleMap, SubdividedSkinCarriesTheFurrowGuide) {
    const Head head = load_head(square_head("furrow_guide_refined",
                                            "BOTH 0 - 0 1 1 1 1 1 -10 0\n"
                                            "BOTH 0 - 0 1 1 1 1 1 -10 0\n"
                                            "BOTH 0 - 0 1 1 1 1 1 10 1\n"
                                            "BOTH 0 - 0 1 1 1 1 1 10 1\n"
                                            "BOTH 0 - 0 1 1 1 1 1 0 0.5\n",
                                            "[materials.skin]\nwrinkles = 0.5\n"));
    const PosedHead posed = refined_rest_pose(head);
    const PosedMesh& face = posed.meshes[0];
    ASSERT_EQ(face.furrow_guide.size(), face.positions.size());
    ASSERT_GT(face.furrow_guide.size(), 5u);
    glm::vec2 low(1e9f), high(-1e9f);
    for (const glm::vec2& g : face.furrow_guide) {
        EXPECT_GE(g.x, -10.0f - 1e-4f);
        EXPECT_LE(g.x, 10.0f + 1e-4f);
        EXPECT_GE(g.y, -1e-4f);
        EXPECT_LE(g.y, 1.0f + 1e-4f);
        low = glm::min(low, g);
        high = glm::max(high, g);
    }
    // Both still vary over the square, as their control values do.
    EXPECT_GT(high.x - low.x, 10.0f);
    EXPECT_GT(high.y - low.y, 0.5f);
}

TEST(WrinkleMap, BadFurrowGuidesNameFileLineAndColumn) {
    const AttrErrors expect_error{"furrow_guide_bad", "BOTH 0 - 0 1 1 1 1 1 0 1\n"};
    struct Case {
        const char *bad, *where, *what;
    };
    for (const Case& c : {
             Case{"BOTH 0 - 0 1 1 1 1 1 high 1\n", "2:22", "FURROW_GUIDE must be a number"},
             Case{"BOTH 0 - 0 1 1 1 1 1 inf 1\n", "2:22", "found `inf`"},
             Case{"BOTH 0 - 0 1 1 1 1 1 0 2\n", "2:24",
                  "FURROW_GUIDE_WEIGHT must be a number from 0 to 1"},
             // The guide without its weight is an entry of 10 fields, which no form has.
             Case{"BOTH 0 - 0 1 1 1 1 1 0\n", "2:1", "found 10 fields"},
             Case{"BOTH 0 - 0 1 1 1 1 1\n", "2:1", "the entry on line 1 has 11"},
         })
        expect_error(c.bad, c.where, c.what);
}

}  // namespace
}  // namespace yuz

// The default head's skin is one closed, consistently oriented 2-manifold whose only
// boundaries are the two eye openings.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include <toml++/toml.h>
#include <glm/geometric.hpp>

#include "heads/head_files.h"

namespace yuz::test {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

class DefaultSkin : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        skin_ = new ObjSkin(read_obj_skin(default_head_dir() / "skin.obj"));
    }
    static void TearDownTestSuite() { delete skin_; }
    static ObjSkin* skin_;
};
ObjSkin* DefaultSkin::skin_ = nullptr;

std::vector<glm::dvec3> eye_centers() {
    const auto toml = toml::parse_file((default_head_dir() / "head.toml").string());
    std::vector<glm::dvec3> out;
    for (const auto& e : *toml["eye"].as_array()) {
        const auto& c = *e.as_table()->get_as<toml::array>("center");
        out.push_back({c[0].value<double>().value(), c[1].value<double>().value(),
                       c[2].value<double>().value()});
    }
    return out;
}

TEST_F(DefaultSkin, IsFineEnoughForCloseUps) {
    std::size_t face = 0;
    for (const auto& t : skin_->triangles) {
        const glm::dvec3 c =
            (skin_->positions[t[0]] + skin_->positions[t[1]] + skin_->positions[t[2]]) / 3.0;
        if (c.z > 20 && c.y > -125 && c.y < 75) ++face;  // in front of the ears, chin to hairline
    }
    EXPECT_GE(face, 20000u);
}

TEST_F(DefaultSkin, EveryEdgeHasTwoTrianglesRunningOppositeWaysButTheEyeOpenings) {
    std::map<Edge, int> directed;
    for (const auto& t : skin_->triangles)
        for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    std::map<std::uint32_t, std::uint32_t> boundary_next;
    for (const auto& [e, n] : directed) {
        ASSERT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used twice the same way";
        if (!directed.count({e.second, e.first})) {
            ASSERT_FALSE(boundary_next.count(e.first)) << "boundary pinches at " << e.first;
            boundary_next[e.first] = e.second;
        }
    }
    // Boundary edges chain into loops; there must be exactly two, one round each eye.
    std::set<std::uint32_t> seen;
    std::vector<glm::dvec3> loop_centres;
    for (const auto& [start, unused] : boundary_next) {
        if (seen.count(start)) continue;
        glm::dvec3 sum(0);
        std::size_t n = 0;
        std::uint32_t v = start;
        do {
            seen.insert(v);
            sum += skin_->positions[v];
            ++n;
            ASSERT_TRUE(boundary_next.count(v)) << "open boundary at " << v;
            v = boundary_next[v];
        } while (v != start);
        loop_centres.push_back(sum / static_cast<double>(n));
    }
    ASSERT_EQ(loop_centres.size(), 2u);
    const auto eyes = eye_centers();
    ASSERT_EQ(eyes.size(), 2u);
    for (const auto& c : loop_centres) {
        double best = 1e9;
        for (const auto& e : eyes) best = std::min(best, glm::length(c - e));
        EXPECT_LT(best, 16.0) << "a boundary loop that is not an eye opening";
    }
}

TEST_F(DefaultSkin, EveryVertexHasOneFanOfTriangles) {
    const std::size_t nv = skin_->positions.size();
    std::vector<std::vector<std::uint32_t>> around(nv);
    for (std::uint32_t t = 0; t < skin_->triangles.size(); ++t)
        for (auto v : skin_->triangles[t]) around[v].push_back(t);
    for (std::uint32_t v = 0; v < nv; ++v) {
        ASSERT_FALSE(around[v].empty()) << "vertex " << v << " is unused";
        // Triangles round v joined through edges at v must form one connected fan.
        const auto& tris = around[v];
        std::vector<int> comp(tris.size(), -1);
        int comps = 0;
        for (std::size_t s = 0; s < tris.size(); ++s) {
            if (comp[s] >= 0) continue;
            std::vector<std::size_t> stack{s};
            comp[s] = comps;
            while (!stack.empty()) {
                const std::size_t a = stack.back();
                stack.pop_back();
                for (std::size_t b = 0; b < tris.size(); ++b) {
                    if (comp[b] >= 0) continue;
                    int shared = 0;
                    for (auto x : skin_->triangles[tris[a]])
                        for (auto y : skin_->triangles[tris[b]]) shared += (x == y && x != v);
                    if (shared > 0) {
                        comp[b] = comps;
                        stack.push_back(b);
                    }
                }
            }
            ++comps;
        }
        ASSERT_EQ(comps, 1) << "vertex " << v << " joins " << comps << " separate fans";
    }
}

TEST_F(DefaultSkin, IsASphereWithTwoHolesFacingOutwards) {
    std::set<Edge> edges;
    double volume = 0, min_area = 1e9;
    for (const auto& t : skin_->triangles) {
        for (int k = 0; k < 3; ++k)
            edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
        const auto &a = skin_->positions[t[0]], &b = skin_->positions[t[1]],
                   &c = skin_->positions[t[2]];
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
        min_area = std::min(min_area, 0.5 * glm::length(glm::cross(b - a, c - a)));
    }
    const long euler = static_cast<long>(skin_->positions.size()) -
                       static_cast<long>(edges.size()) + static_cast<long>(skin_->triangles.size());
    EXPECT_EQ(euler, 0);  // 2 - 2 holes
    // An adult head and neck hold roughly 4 to 6 litres.
    EXPECT_GT(volume, 3.5e6);
    EXPECT_LT(volume, 7.0e6);
    EXPECT_GT(min_area, 1e-7);
}

TEST_F(DefaultSkin, HasTheMaterialGroupsTheHeadNeeds) {
    std::map<std::string, std::size_t> count;
    for (const auto& m : skin_->materials) ++count[m];
    for (const char* m : {"skin", "lips", "eyebrow", "inner_mouth"}) EXPECT_GT(count[m], 200u) << m;
}

TEST_F(DefaultSkin, HasHumanProportions) {
    glm::dvec3 lo(1e9), hi(-1e9);
    for (const auto& p : skin_->positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Head width with ears, depth nose to back of head, height crown to collar (mm).
    EXPECT_GT(hi.x - lo.x, 150);
    EXPECT_LT(hi.x - lo.x, 185);
    EXPECT_GT(hi.z - lo.z, 195);
    EXPECT_LT(hi.z - lo.z, 225);
    EXPECT_GT(hi.y - lo.y, 290);
    EXPECT_LT(hi.y - lo.y, 340);
}

}  // namespace
}  // namespace yuz::test

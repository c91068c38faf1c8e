// The default head's complexion as the renderer gets it: redder cheeks, nose and ears, a darker,
// cooler beard area, a yellower forehead, the same on both sides, and lips left their colour.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "heads/default_head.h"

namespace yuz::test {
namespace {

// The tint of the front-most skin vertex within 1.5 mm of (x, y) seen from in front.
glm::vec3 tint_at(float x, float y) {
    const Head& head = default_head();
    float best_z = -1e9f;
    glm::vec3 tint(0.0f);
    for (std::size_t v = 0; v < head.skin.positions.size(); ++v) {
        const glm::vec3& p = head.skin.positions[v];
        if (std::hypot(p.x - x, p.y - y) < 1.5f && p.z > best_z) {
            best_z = p.z;
            tint = head.skin.complexion[v];
        }
    }
    return tint;
}

// The tint of the ear's outermost vertex about its middle (it stands out of the head's side).
glm::vec3 ear_tint() {
    const Head& head = default_head();
    float best_x = 0;
    glm::vec3 tint(0.0f);
    for (std::size_t v = 0; v < head.skin.positions.size(); ++v) {
        const glm::vec3& p = head.skin.positions[v];
        if (std::abs(p.y + 20) < 3 && std::abs(p.z + 10) < 3 && p.x > best_x) {
            best_x = p.x;
            tint = head.skin.complexion[v];
        }
    }
    return tint;
}

float redness(const glm::vec3& t) {
    return t.r / t.g;
}
float lightness(const glm::vec3& t) {
    return 0.2126f * t.r + 0.7152f * t.g + 0.0722f * t.b;
}

TEST(DefaultHeadComplexion, HasATintForEveryVertex) {
    ASSERT_EQ(default_head().skin.complexion.size(), default_head().skin.positions.size());
}

TEST(DefaultHeadComplexion, CheeksNoseAndEarsAreRedderThanTheForehead) {
    ASSERT_FALSE(default_head().skin.complexion.empty());
    const glm::vec3 forehead = tint_at(0, 45), cheek = tint_at(38, -34);
    EXPECT_GT(redness(cheek), 1.06f * redness(forehead));
    EXPECT_GT(redness(tint_at(0, -43)), 1.06f * redness(forehead));  // the nose's tip
    EXPECT_GT(redness(ear_tint()), 1.06f * redness(forehead));
    // The forehead is yellower than the cheek: less blue for its green.
    EXPECT_LT(forehead.b / forehead.g, cheek.b / cheek.g);
}

TEST(DefaultHeadComplexion, TheBeardAreaIsDarkerAndCoolerThanTheCheekbone) {
    ASSERT_FALSE(default_head().skin.complexion.empty());
    const glm::vec3 cheekbone = tint_at(48, -18);
    for (const glm::vec2 p : {glm::vec2(0, -58), glm::vec2(35, -90), glm::vec2(0, -105)}) {
        const glm::vec3 beard = tint_at(p.x, p.y);
        EXPECT_LT(lightness(beard), 0.96f * lightness(cheekbone)) << p.x << ", " << p.y;
        EXPECT_GT(beard.b / beard.r, cheekbone.b / cheekbone.r) << p.x << ", " << p.y;
    }
}

TEST(DefaultHeadComplexion, RoundTheEyesTheSkinIsDarker) {
    ASSERT_FALSE(default_head().skin.complexion.empty());
    // Under the lower lid, against the cheekbone below and outside it.
    EXPECT_LT(lightness(tint_at(30, -12)), 0.95f * lightness(tint_at(48, -18)));
}

TEST(DefaultHeadComplexion, IsTheSameOnBothSidesAndNeverExtreme) {
    const Head& head = default_head();
    ASSERT_FALSE(head.skin.complexion.empty());
    using Key = std::array<long, 3>;
    const auto key_of = [](const glm::vec3& p) {
        return Key{std::lround(p.x * 100), std::lround(p.y * 100), std::lround(p.z * 100)};
    };
    std::map<Key, std::size_t> at;
    for (std::size_t v = 0; v < head.skin.positions.size(); ++v)
        at[key_of(head.skin.positions[v])] = v;
    std::size_t compared = 0;
    for (std::size_t v = 0; v < head.skin.positions.size(); ++v) {
        const glm::vec3 t = head.skin.complexion[v];
        for (int c = 0; c < 3; ++c) {
            EXPECT_GT(t[c], 0.8f) << v;  // subtle: within 20% of the skin's own colour
            EXPECT_LT(t[c], 1.2f) << v;
        }
        const glm::vec3 p = head.skin.positions[v];
        const auto it = at.find(key_of({-p.x, p.y, p.z}));
        if (p.x <= 0.5f || it == at.end()) continue;
        const glm::vec3 d = head.skin.complexion[it->second] - t;
        EXPECT_LT(std::max({std::abs(d.r), std::abs(d.g), std::abs(d.b)}), 1.5e-3f) << v;
        ++compared;
    }
    EXPECT_GT(compared, head.skin.positions.size() / 3);
}

TEST(DefaultHeadComplexion, LeavesTheLipsTheirOwnColour) {
    ASSERT_FALSE(default_head().skin.complexion.empty());
    const Head& head = default_head();
    const auto lips = head.material_index("lips");
    ASSERT_TRUE(lips);
    // The middle of the lower lip's vermilion: no skin triangle there.
    const glm::vec3 t = tint_at(0, static_cast<float>(head.stomion->y) - 6);
    EXPECT_EQ(t, glm::vec3(1.0f));
}

}  // namespace
}  // namespace yuz::test

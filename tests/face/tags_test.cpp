// Table 4.1, and its effect on a head: an UPPER muscle never moves LOWER skin and so on.

#include <gtest/gtest.h>

#include "face/head_loader.h"
#include "face/pose.h"
#include "face/synthetic_head.h"

namespace yuz {
namespace {

TEST(RegionTags, Table41) {
    using A = ActionTag;
    using R = RegionTag;
    const R all[] = {R::Upper, R::Lower, R::Both, R::None, R::JawRot, R::EyeBlink};
    // Rows of Table 4.1: UPPER LOWER BOTH NONE JAW_ROT EYEBLINK.
    const std::pair<A, std::array<bool, 6>> table[] = {
        {A::Upper, {true, false, true, false, false, false}},
        {A::Lower, {false, true, true, false, false, false}},
        {A::Both, {true, true, true, false, false, false}},
        {A::JawRot, {false, true, true, false, true, false}},
        {A::EyeBlink, {false, false, false, false, false, true}},
    };
    for (const auto& [action, row] : table)
        for (int v = 0; v < 6; ++v)
            EXPECT_EQ(action_moves(action, all[v]), row[v])
                << "action " << static_cast<int>(action) << " vertex " << region_tag_name(all[v]);
}

TEST(RegionTags, MusclesMoveOnlyTheirRegions) {
    const Head head = load_head(test::write_synthetic_head(test::fresh_dir("tags")));
    for (const auto& [name, allowed] : std::vector<std::pair<std::string, ActionTag>>{
             {"L_Zygomatic_Major", ActionTag::Lower},
             {"L_Frontalis", ActionTag::Upper},
             {"L_Orbicularis_Horizontal", ActionTag::Both}}) {
        FaceState state;
        state.muscles[name] = 1.0;
        const PosedHead posed = pose(head, state);
        int moved = 0;
        for (std::size_t v = 0; v < head.skin.positions.size(); ++v) {
            if (posed.meshes[0].positions[v] == head.skin.positions[v]) continue;
            ++moved;
            EXPECT_TRUE(action_moves(allowed, head.skin.tags[v]))
                << name << " moved vertex " << v << " tagged "
                << region_tag_name(head.skin.tags[v]);
        }
        EXPECT_GT(moved, 0) << name;
    }
}

}  // namespace
}  // namespace yuz

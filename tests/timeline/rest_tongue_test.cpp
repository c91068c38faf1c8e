// A letter with no tongue of its own (b, a, a pause) has the head's rest tongue once the
// timeline knows it: the tongue comes down from d's raised tip as the jaw closes for b, instead
// of d's tongue carrying over whole into b, where it stood in the closing teeth.

#include <gtest/gtest.h>

#include "timeline/timeline.h"
#include "timeline/timeline_test_util.h"

namespace yuz {
namespace {

// A rest tongue unlike d's: every measure of d's, the tip's height lowered by 0.5.
TongueShape rest_unlike(const TongueShape& d) {
    TongueShape rest = d;
    rest.sections[3].height -= 0.5;
    rest.base[1] -= 0.25;
    return rest;
}

const PoseKey& key_of(const Timeline& t, std::size_t letter) {
    std::size_t seen = 0;
    for (const PoseKey& k : t.keys())
        if (k.kind == KeyKind::Letter && seen++ == letter) return k;
    throw std::out_of_range("letter key");
}

Timeline said(std::string_view text, const std::optional<CoarticulationModel>& model = {}) {
    const auto u = test::utterance_of(text);
    const AnimationDesc a;
    const LetterTimes times = fixed_rate_letter_times(u, a);
    return model ? build_timeline(u, test::shipped_database(), a, times, *model)
                 : build_timeline(u, test::shipped_database(), a, times);
}

double tip_height(const FaceState& s) { return s.tongue.value().sections[3].height; }

TEST(RestTongue, LettersWithoutATongueMoveToTheHeadsRest) {
    const TongueShape d = test::shipped_database().posture(VisualClass::DTN).tongue.value();
    ASSERT_FALSE(test::shipped_database().posture(VisualClass::BMP).tongue);
    const TongueShape rest = rest_unlike(d);

    Timeline t = said("db");
    const Ticks at_d = key_of(t, 0).time, at_b = key_of(t, 1).time, mid = (at_d + at_b) / 2;
    // Before: d's tongue, tip up, all the way to b's key.
    EXPECT_EQ(t.state_at(mid).tongue, d);
    t.use_rest_tongue(rest);
    EXPECT_EQ(t.state_at(at_d).tongue, d);
    EXPECT_EQ(t.state_at(at_b).tongue, rest);
    // Between the keys the tip comes down as far as the jaw has closed.
    const FaceState between = t.state_at(mid);
    const double jaw_d = t.state_at(at_d).jaw_degrees, jaw_b = t.state_at(at_b).jaw_degrees;
    ASSERT_NE(jaw_d, jaw_b);
    const double f = (between.jaw_degrees - jaw_d) / (jaw_b - jaw_d);
    EXPECT_GT(f, 0.05);
    EXPECT_LT(f, 0.95);
    EXPECT_NEAR(tip_height(between),
                d.sections[3].height + f * (rest.sections[3].height - d.sections[3].height), 1e-9);
}

TEST(RestTongue, TheCoarticulatedTongueLowersIntoB) {
    Diagnostics diags;
    const auto model = load_coarticulation_model(default_coarticulation_file(), diags);
    ASSERT_TRUE(model);
    const TongueShape d = test::shipped_database().posture(VisualClass::DTN).tongue.value();
    const TongueShape rest = rest_unlike(d);

    Timeline t = said("adba", model);
    const Ticks at_d = key_of(t, 1).time, at_b = key_of(t, 2).time;
    EXPECT_NEAR(tip_height(t.state_at(at_b)), d.sections[3].height, 1e-9)
        << "without the rest tongue, d's carries over whole";
    t.use_rest_tongue(rest);
    const double up = d.sections[3].height, down = rest.sections[3].height;
    // d's tip is up at d (it dominates the tongue there) and mostly down by b's time.
    EXPECT_GT(tip_height(t.state_at(at_d)), up - 0.25 * (up - down));
    EXPECT_LT(tip_height(t.state_at(at_b)), up - 0.5 * (up - down));
    // The vowels around it, with no tongue of their own, are at rest.
    EXPECT_NEAR(tip_height(t.state_at(key_of(t, 3).time + kTicksPerSecond)), down, 1e-6);
}

}  // namespace
}  // namespace yuz

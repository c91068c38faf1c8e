#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "database/database.h"
#include "script/parser.h"
#include "script/utterance.h"
#include "timeline/coarticulation.h"

namespace yuz {

namespace {

constexpr Ticks kLetter = kTicksPerSecond / 10;  // 100 ms a letter

struct Fixture {
    Database db;
    CoarticulationModel model;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Diagnostics diags;
        auto db = load_database(default_database_dir(), diags);
        auto model = load_coarticulation_model(default_coarticulation_file(), diags);
        EXPECT_FALSE(diags.has_errors()) << (diags.items().empty() ? "" : diags.items()[0].str());
        return Fixture{*db, *model};
    }();
    return f;
}

// The targets of a word spoken one letter every 100 ms, the first at 100 ms; ğ holds the
// posture and class of the letter before it.
std::vector<ArticulationTarget> targets_of(std::u32string_view word) {
    std::vector<ArticulationTarget> out;
    Ticks t = kLetter;
    for (char32_t c : word) {
        const auto letter = letter_from_char(c, ScriptEncoding::Utf8);
        const auto cls = visual_class(*letter);
        if (cls)
            out.push_back({fixture().db.posture(*cls), cls, t});
        else
            out.push_back({out.back().posture, out.back().visual_class, t});
        t += kLetter;
    }
    return out;
}

double muscle(const Pose& p, const std::string& name) {
    const auto it = p.muscles.find(name);
    return it == p.muscles.end() ? 0.0 : it->second;
}

Pose at(const std::vector<ArticulationTarget>& targets, std::size_t letter) {
    return coarticulated_pose(fixture().model, targets, targets[letter].peak);
}

const std::string kRound = "Orbicularis_Oris_Protrude";
const std::string kSpread = "L_Risorius";

}  // namespace

// The data the test relies on: o rounds and i spreads; k, l and t do neither much on their own.
TEST(Coarticulation, DatabaseHasRoundAndSpreadVowels) {
    const auto& db = fixture().db;
    EXPECT_GT(muscle(db.posture(VisualClass::OO), kRound), 0.3);
    EXPECT_GT(muscle(db.posture(VisualClass::EIY), kSpread), 0.3);
    EXPECT_LT(muscle(db.posture(VisualClass::HKG), kRound), 0.1);
    EXPECT_LT(muscle(db.posture(VisualClass::DTN), kSpread), 0.2);
}

// Forward and backward coarticulation (thesis 6.2): the lips round through k and l of `kol`,
// and stay spread through the t of `bit`.
TEST(Coarticulation, KolRoundsItsConsonantsBitSpreadsThem) {
    const auto kol = targets_of(U"kol");
    const double o_round = muscle(fixture().db.posture(VisualClass::OO), kRound);
    for (std::size_t consonant : {0u, 2u}) {
        const Pose p = at(kol, consonant);
        EXPECT_GT(muscle(p, kRound), 0.5 * o_round) << "letter " << consonant << " of kol";
        EXPECT_LT(muscle(p, kSpread), 0.15);
    }
    const auto bit = targets_of(U"bit");
    const Pose t = at(bit, 2);
    const double i_spread = muscle(fixture().db.posture(VisualClass::EIY), kSpread);
    const double t_spread = muscle(fixture().db.posture(VisualClass::DTN), kSpread);
    EXPECT_LT(muscle(t, kRound), 0.05);
    EXPECT_GT(muscle(t, kSpread), t_spread + 0.5 * (i_spread - t_spread));
    // The thesis's pure keyframes would show k and t with their own lips: here they differ.
    EXPECT_GT(muscle(at(kol, 0), kRound), muscle(t, kRound) + 0.2);
}

// A consonant between two vowels takes their shape: d in `udu` is round, in `ede` spread.
TEST(Coarticulation, ConsonantBetweenVowelsTakesTheirShape) {
    const Pose udu = at(targets_of(U"udu"), 1);
    const Pose ede = at(targets_of(U"ede"), 1);
    const double u_round = muscle(fixture().db.posture(VisualClass::UU), kRound);
    EXPECT_GT(muscle(udu, kRound), 0.6 * u_round);
    EXPECT_LT(muscle(ede, kRound), 0.05);
    EXPECT_GT(muscle(ede, kSpread), muscle(udu, kSpread) + 0.2);
}

// b m p close the lips fully at their time, and f v bring the lower lip to the teeth, whatever
// the vowels around them: every lip muscle and the jaw equal their own posture exactly.
TEST(Coarticulation, BilabialsAndLabiodentalsAreExactAtTheirTime) {
    for (std::u32string_view word : {U"aba", U"umu", U"ipi", U"ofo", U"eve"}) {
        const auto targets = targets_of(word);
        const Pose& own = targets[1].posture;
        const Pose p = at(targets, 1);
        EXPECT_EQ(p.jaw_degrees, own.jaw_degrees);
        for (const auto& [name, value] : p.muscles) {
            EXPECT_EQ(value, muscle(own, name)) << name;
        }
        // ... and only near it: halfway to the next vowel the vowel shows again.
        const Pose between =
            coarticulated_pose(fixture().model, targets, targets[1].peak + kLetter / 2);
        EXPECT_NE(between.jaw_degrees, own.jaw_degrees);
        // Close to the time the lips are still nearly closed (no jump at the exact instant).
        const Pose near =
            coarticulated_pose(fixture().model, targets, targets[1].peak + kTicksPerSecond / 1000);
        EXPECT_NEAR(near.jaw_degrees, own.jaw_degrees, 0.1);
    }
}

// Far from every letter (a long pause) the weights do not underflow into NaN.
TEST(Coarticulation, FarFromAllLettersStaysFinite) {
    const auto targets = targets_of(U"kol");
    const Pose p = coarticulated_pose(fixture().model, targets, 120 * kTicksPerSecond);
    EXPECT_TRUE(std::isfinite(p.jaw_degrees));
    // the slowest-fading letter wins: here o, whose carry-over rate is the smallest
    EXPECT_NEAR(p.jaw_degrees, targets[1].posture.jaw_degrees, 1e-9);
    EXPECT_TRUE(coarticulated_pose(fixture().model, {}, 0) == Pose{});
}

TEST(Coarticulation, DeterministicAcrossThreads) {
    const auto targets = targets_of(U"merhabanasılsın");
    std::vector<Pose> a, b;
    auto run = [&](std::vector<Pose>& out) {
        for (Ticks t = 0; t < 17 * kLetter; t += kTicksPerSecond / 25)
            out.push_back(coarticulated_pose(fixture().model, targets, t));
    };
    std::thread t1([&] { run(a); });
    std::thread t2([&] { run(b); });
    t1.join();
    t2.join();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i] == b[i]) << "frame " << i;
}

TEST(Coarticulation, ModelFileErrorsNameTheirPlace) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "coarticulation";
    std::filesystem::create_directories(dir);
    std::ifstream in(default_coarticulation_file());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto replace = [&](const std::string& from, const std::string& to) {
        text.replace(text.find(from), from.size(), to);
    };
    replace("exact = [\"lips\", \"jaw\"]", "exact = [\"lipz\", \"jaw\"]");
    replace("dominance = 1.0", "dominance = -1.0");
    const auto path = dir / "bad.toml";
    std::ofstream(path) << text;
    Diagnostics diags;
    EXPECT_FALSE(load_coarticulation_model(path, diags));
    ASSERT_EQ(diags.error_count(), 2u);
    EXPECT_NE(diags.items()[0].str().find("bad.toml:"), std::string::npos);
    std::string all;
    for (const auto& d : diags.items()) all += d.str() + "\n";
    EXPECT_NE(all.find("'lipz' is not an articulator"), std::string::npos) << all;
    EXPECT_NE(all.find("dominance"), std::string::npos) << all;
}

// From an utterance and its letter times: a target per letter at its keyframe, ğ holding the
// vowel before it, and the rest mouth only in real pauses.
TEST(Coarticulation, TargetsOfAnUtterance) {
    Diagnostics diags;
    const Utterance u = make_utterance(
        parse_script("dağ bu", FileLoc{"s", 1, 1}, ScriptEncoding::Utf8, diags), diags);
    ASSERT_EQ(u.letter_count(), 5u);
    LetterTimes times;
    const Ticks ms = kTicksPerSecond / 1000;
    // d a ğ, a 300 ms pause, b u; the clip ends 200 ms after the last letter.
    times.letters = {{100 * ms, 80 * ms},
                     {180 * ms, 100 * ms},
                     {280 * ms, 100 * ms},
                     {680 * ms, 70 * ms},
                     {750 * ms, 120 * ms}};
    times.end = 1070 * ms;
    const auto targets = articulation_targets(fixture().model, u, times, fixture().db);
    ASSERT_EQ(targets.size(),
              5u + 2u);  // the 300 ms pause and the 200 ms lead-out; not the 100 ms lead-in
    EXPECT_EQ(targets[0].peak, 100 * ms);
    EXPECT_EQ(targets[2].visual_class, std::optional<VisualClass>(VisualClass::A));  // ğ holds a
    EXPECT_EQ(targets[3].visual_class, std::nullopt);
    EXPECT_EQ(targets[3].peak, 530 * ms);
    EXPECT_EQ(targets[6].peak, 970 * ms);
    for (std::size_t i = 1; i < targets.size(); ++i)
        EXPECT_GE(targets[i].peak, targets[i - 1].peak);
    // In the middle of the long pause the mouth is nearer rest than any letter's posture.
    const Pose mid = coarticulated_pose(fixture().model, targets, 530 * ms);
    EXPECT_LT(mid.jaw_degrees, 0.5 * fixture().db.posture(VisualClass::A).jaw_degrees);
}

}  // namespace yuz

// Scenes timed from speech: espeak-ng and a timing file, coarticulation, automatic behaviour,
// and the scene keys' errors.
#include <gtest/gtest.h>

#include <fmt/core.h>

#include <fstream>

#include "scene/scene_animation.h"
#include "scene/scene_loader.h"
#include "speech/lip_sync.h"

namespace yuz {

namespace {

std::filesystem::path out_dir(const std::string& name) {
    auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "speech_scene" / name;
    std::filesystem::create_directories(dir);
    return dir;
}

SceneDesc scene_from(const std::string& toml, const std::filesystem::path& dir) {
    const auto file = dir / "s.toml";
    std::ofstream(file) << toml << "[output]\ndirectory = 'out'\n";
    return load_scene(file);
}

std::string only_error(const std::string& toml) {
    Diagnostics d;
    parse_scene("[script]\ntext = 'a'\n" + toml, "t.toml", d);
    return d.error_count() == 1 ? d.items()[0].str() : fmt::format("{} errors", d.error_count());
}

// A Praat TextGrid with one interval per letter at exactly the times of `t`.
void write_textgrid(const SpeechTiming& t, const std::string& letters,
                    const std::filesystem::path& file) {
    std::ofstream o(file);
    const double end = static_cast<double>(t.duration) / kTicksPerSecond;
    std::vector<std::tuple<double, double, std::string>> iv;
    double at = 0;
    for (std::size_t k = 0; k < t.letters.size(); ++k) {
        const double s = static_cast<double>(t.letters[k].start) / kTicksPerSecond;
        const double e = static_cast<double>(t.letters[k].end()) / kTicksPerSecond;
        if (s > at) iv.emplace_back(at, s, "");
        iv.emplace_back(s, e, std::string(1, letters[k]));
        at = e;
    }
    if (end > at) iv.emplace_back(at, end, "");
    o << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = " << end
      << "\ntiers? <exists>\nsize = 1\nitem []:\n    item [1]:\n        class = \"IntervalTier\"\n"
      << "        name = \"phones\"\n        xmin = 0\n        xmax = " << end
      << "\n        intervals: size = " << iv.size() << "\n";
    o.precision(17);
    for (std::size_t k = 0; k < iv.size(); ++k)
        o << "        intervals [" << k + 1 << "]:\n            xmin = " << std::get<0>(iv[k])
          << "\n            xmax = " << std::get<1>(iv[k]) << "\n            text = \""
          << std::get<2>(iv[k]) << "\"\n";
}

}  // namespace

TEST(SpeechScene, EspeakTimingGivesAudioAndAClipAsLongAsIt) {
    const auto dir = out_dir("espeak");
    const SceneDesc scene =
        scene_from("[script]\ntext = 'merhaba dede'\n[animation]\ntiming = 'espeak'\n", dir);
    const SceneAnimation anim = animate_scene(scene);
    ASSERT_TRUE(anim.audio_timing);
    EXPECT_EQ(anim.audio, speech_wav_path(scene));
    EXPECT_TRUE(std::filesystem::is_regular_file(anim.audio));
    EXPECT_EQ(anim.audio.filename(), "frame.wav");
    EXPECT_NE(anim.timeline.timing_source().find("espeak-ng"), std::string::npos);
    // the whole clip is the audio's length within one frame
    const Ticks clip = anim.timeline.frame_time(anim.timeline.frame_count() - 1);
    EXPECT_LE(std::llabs(clip - anim.audio_timing->duration), anim.timeline.ticks_per_frame());
    // the picture leads the sound by the default 40 ms
    const Ticks lead = ticks_from_ms(kDefaultPictureLeadMs);
    const auto keys = anim.timeline.letter_keys();
    ASSERT_EQ(keys.size(), 11u);
    for (std::size_t k = 1; k < keys.size(); ++k)
        EXPECT_EQ(keys[k].time, anim.audio_timing->letters[k].start - lead) << k;
}

TEST(SpeechScene, EspeakAndATextGridOfTheSameTimesGiveTheSameTimeline) {
    const auto dir = out_dir("same");
    const std::string script = "[script]\ntext = 'merhaba dede'\n";
    const SceneAnimation spoken =
        animate_scene(scene_from(script + "[animation]\ntiming = 'espeak'\n", dir));
    write_textgrid(*spoken.audio_timing, "merhabadede", dir / "x.TextGrid");
    std::filesystem::copy_file(spoken.audio, dir / "x.wav",
                               std::filesystem::copy_options::overwrite_existing);
    const SceneAnimation read = animate_scene(scene_from(
        script + "[animation]\ntiming = 'file'\ntiming_file = 'x.TextGrid'\naudio = 'x.wav'\n",
        dir));
    ASSERT_EQ(read.letter_times.letters.size(), spoken.letter_times.letters.size());
    const auto a = spoken.timeline.letter_keys(), b = read.timeline.letter_keys();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].letter, b[k].letter);
        // TextGrid times are decimal seconds: allow a microsecond of rounding
        EXPECT_LE(std::llabs(a[k].time - b[k].time), kTicksPerSecond / 1000000) << k;
    }
    ASSERT_EQ(spoken.timeline.frame_count(), read.timeline.frame_count());
    for (int f = 0; f < spoken.timeline.frame_count(); ++f) {
        const FaceState x = spoken.timeline.frame(f).state, y = read.timeline.frame(f).state;
        for (const auto& [name, v] : x.muscles) EXPECT_NEAR(v, y.muscles.at(name), 1e-3) << f;
        EXPECT_NEAR(x.jaw_degrees, y.jaw_degrees, 1e-3) << f;
    }
    EXPECT_EQ(read.audio, dir / "x.wav");
}

TEST(SpeechScene, BilabialClosesAtItsTimeUnderCoarticulation) {
    const auto dir = out_dir("bilabial");
    const SceneAnimation anim = animate_scene(
        scene_from("[script]\ntext = 'aba'\n[animation]\ncoarticulation = 'cohen-massaro'\n", dir));
    ASSERT_TRUE(anim.timeline.coarticulated());
    const auto keys = anim.timeline.letter_keys();
    ASSERT_EQ(keys.size(), 3u);
    const Pose& b = anim.database.posture(*visual_class(Letter::b));
    const FaceState at_b = anim.timeline.state_at(keys[1].time);
    for (const char* m : {"Orbicularis_Oris_Upper", "Orbicularis_Oris_Lower"}) {
        ASSERT_TRUE(b.muscles.count(m)) << m;
        EXPECT_NEAR(at_b.muscles.at(m), b.muscles.at(m), 1e-9) << m;
    }
    // and it differs from the thesis's interpolation between the keys (the model is in use)
    const SceneAnimation thesis =
        animate_scene(scene_from("[script]\ntext = 'aba'\n", out_dir("bilabial-thesis")));
    const Ticks mid = (keys[0].time + keys[1].time) / 2;
    EXPECT_NE(anim.timeline.state_at(mid).muscles, thesis.timeline.state_at(mid).muscles);
}

TEST(SpeechScene, AutomaticBlinksWhenEnabledDeterministicAndScriptedOnesWin) {
    const std::string text = "[script]\ntext = 'merhaba nasılsın, yeni araban nasıl? çok güzel.'\n";
    auto blinks_of = [&](const std::string& extra, const std::string& name) {
        return animate_scene(scene_from(text + "[animation]\n" + extra, out_dir(name)))
            .timeline.blinks();
    };
    EXPECT_TRUE(blinks_of("", "off").left.moves.empty());
    EXPECT_TRUE(blinks_of("[animation.auto]\nblinks = false\n", "off2").left.moves.empty());
    const BlinkTracks on = blinks_of("[animation.auto]\nblinks = true\nseed = 7\n", "on");
    EXPECT_GE(on.left.moves.size(), 2u);
    EXPECT_EQ(on.left.moves.size(), on.right.moves.size());
    const BlinkTracks again = blinks_of("[animation.auto]\nblinks = true\nseed = 7\n", "again");
    ASSERT_EQ(again.left.moves.size(), on.left.moves.size());
    for (std::size_t k = 0; k < on.left.moves.size(); ++k)
        EXPECT_EQ(again.left.moves[k].start, on.left.moves[k].start);

    // an explicit blink: it is kept, and no automatic one comes within the clearance of it
    const std::string tagged =
        "[script]\ntext = 'merhaba nasılsın, \\b{BLINK 0 3}\\b{BLINK 0 2}yeni araban nasıl? çok "
        "güzel. bugün hava çok "
        "güzel, yarın da güzel olacak.'\n";
    const auto scripted =
        animate_scene(scene_from(tagged, out_dir("tagged-off"))).timeline.blinks().left.moves;
    ASSERT_FALSE(scripted.empty());
    const auto moves =
        animate_scene(
            scene_from(tagged + "[animation.auto]\nblinks = true\nseed = 7\n", out_dir("tagged")))
            .timeline.blinks()
            .left.moves;
    EXPECT_GT(moves.size(), scripted.size());
    const Ticks clear = ticks_from_seconds(1.5);
    std::size_t kept = 0;
    for (const LidMove& m : moves) {
        bool is_scripted = false;
        for (const LidMove& s : scripted) is_scripted |= s.start == m.start && s.to == m.to;
        if (is_scripted) {
            ++kept;
            continue;
        }
        for (const LidMove& s : scripted)
            EXPECT_TRUE(m.end() + clear <= s.start || m.start >= s.end() + clear)
                << "automatic lid move at " << m.start << " near a scripted one at " << s.start;
    }
    EXPECT_EQ(kept, scripted.size());
}

// The brows a user sees: the inner frontalis contraction of a frame.
double brows_at(const SceneAnimation& a, Ticks t) {
    const auto& m = a.timeline.state_at(t).muscles;
    auto it = m.find("L_Frontalis_Inner");
    return it == m.end() ? 0 : it->second;
}

TEST(SpeechScene, AutomaticEyebrowsRiseOnQuestionsAndStressedWordsNotOverTags) {
    const std::string text =
        "[script]\ntext = 'merhaba nasılsın? yeni araban çok güzel! bugün hava nasıl?'\n";
    auto anim = [&](const std::string& extra, const std::string& name) {
        return animate_scene(scene_from(text + extra, out_dir(name)));
    };
    const SceneAnimation off = anim("", "brows-off");
    const SceneAnimation on = anim("[animation.auto]\neyebrows = true\n", "brows-on");
    EXPECT_TRUE(off.timeline.auto_brows().empty());
    // the question words "nasılsın" and "nasıl" and the stressed word "çok" (before the verb
    // "güzel") of the exclamation: three raises at the words' first letters
    const auto& raises = on.timeline.auto_brows();
    ASSERT_EQ(raises.size(), 3u);
    EXPECT_EQ(raises[0].loc.column, 17);  // n of nasılsın (the text starts at column 9)
    EXPECT_EQ(raises[1].loc.column, 39);  // ç of çok
    EXPECT_EQ(raises[2].loc.column, 61);  // n of nasıl
    for (const BrowRaise& r : raises) {
        EXPECT_LT(r.start, r.peak);
        EXPECT_LT(r.release, r.end);
        const Ticks mid = (r.peak + r.release) / 2;
        EXPECT_GT(brows_at(on, mid), 0.3) << "brows not raised at " << mid;
        EXPECT_EQ(brows_at(off, mid), 0.0);
        EXPECT_EQ(brows_at(on, r.end + 1), 0.0);  // and lowered again
    }
    // the mouth is the same: the raise only adds the brows
    const Ticks mid0 = (raises[0].peak + raises[0].release) / 2;
    EXPECT_EQ(on.timeline.state_at(mid0).jaw_degrees, off.timeline.state_at(mid0).jaw_degrees);

    // a script that sets EYEBROW on the first question keeps its own level there
    const SceneAnimation tagged = animate_scene(scene_from(
        "[script]\ntext = 'merhaba \\b{EYEBROW 2}nasılsın?\\e{EYEBROW -1} yeni araban çok güzel! "
        "bugün hava nasıl?'\n[animation.auto]\neyebrows = true\n",
        out_dir("brows-tagged")));
    ASSERT_EQ(tagged.timeline.auto_brows().size(), 2u);
    EXPECT_GT(tagged.timeline.auto_brows()[0].peak, raises[0].release);

    // statements: seeded, repeatable, about half of them raise
    std::string statements = "[script]\ntext = '";
    for (int k = 0; k < 20; ++k) statements += "bugün hava çok güzel. ";
    statements += "'\n[animation.auto]\neyebrows = true\nseed = 3\n";
    const auto a = animate_scene(scene_from(statements, out_dir("brows-s1"))).timeline.auto_brows();
    const auto b = animate_scene(scene_from(statements, out_dir("brows-s2"))).timeline.auto_brows();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].start, b[k].start);
    EXPECT_GE(a.size(), 5u);
    EXPECT_LE(a.size(), 15u);
}

TEST(SpeechScene, KeyErrorsArePlaced) {
    EXPECT_EQ(only_error("[animation]\ntiming = 'x'\n"),
              "t.toml:4:10: error: 'timing' is \"x\"; it must be one of \"fixed\", \"espeak\", "
              "\"file\"");
    EXPECT_EQ(only_error("[animation]\ntiming = 'file'\n"),
              "t.toml:4:10: error: timing = \"file\" needs 'timing_file' (a Praat TextGrid or an "
              "Audacity label track)");
    EXPECT_EQ(only_error("[animation]\nvoice = 'tr'\n"),
              "t.toml:4:9: error: 'voice' is for timing = \"espeak\" (timing is \"fixed\")");
    EXPECT_EQ(only_error("[animation]\ntiming = 'espeak'\npicture_lead_ms = 200\n"),
              "t.toml:5:19: error: a picture lead of 200 ms is outside the lip-sync tolerance "
              "(ITU-R BT.1359: picture at most 125 ms early or 45 ms late)");
    EXPECT_EQ(only_error("[animation]\ncoarticulation = 'x'\n"),
              "t.toml:4:18: error: 'coarticulation' is \"x\"; it must be one of \"none\", "
              "\"cohen-massaro\"");
    EXPECT_EQ(only_error("[animation.auto]\nblink = true\n"),
              "t.toml:4:1: error: unknown key 'blink' in [animation.auto] (known keys: blinks, "
              "gaze, eyebrows, seed)");
}

}  // namespace yuz

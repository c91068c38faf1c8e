#pragma once
// Small helpers shared by the speech tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "speech/speech_timing.h"
#include "speech/spoken_text.h"

namespace yuz::test {

inline SpokenText words(const std::string& utf8) {
    return spoken_text_from_utf8(utf8, FileLoc{"<test>", 1, 1});
}

inline std::filesystem::path output_dir(const std::string& name) {
    const auto dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "speech" / name;
    std::filesystem::create_directories(dir);
    return dir;
}

// Every letter timed, in order, never overlapping, inside the clip.
inline void expect_well_formed(const SpeechTiming& t, std::size_t letters) {
    ASSERT_EQ(t.letters.size(), letters);
    Ticks previous_end = 0;
    for (std::size_t i = 0; i < t.letters.size(); ++i) {
        EXPECT_GT(t.letters[i].duration, 0) << "letter " << i;
        EXPECT_GE(t.letters[i].start, previous_end) << "letter " << i;
        previous_end = t.letters[i].end();
    }
    EXPECT_LE(previous_end, t.duration);
}

// The InputError message `f` throws ("" if it throws none).
template <typename F>
std::string input_error_of(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace yuz::test

#include <gtest/gtest.h>

#include "speech/lip_sync.h"
#include "speech_test_util.h"

namespace yuz {

TEST(LipSync, PictureLeadsTheSoundByTheLead) {
    SpeechTiming audio;
    audio.duration = ticks_from_ms(1000);
    audio.letters = {{ticks_from_ms(20), ticks_from_ms(80), "k"},
                     {ticks_from_ms(100), ticks_from_ms(120), "o"},
                     {ticks_from_ms(300), ticks_from_ms(100), "l"}};
    const SpeechTiming picture = picture_timing(audio, ticks_from_ms(kDefaultPictureLeadMs));
    EXPECT_EQ(picture.duration, audio.duration);
    // The first letter cannot start before the clip: it starts at 0 and keeps its end.
    EXPECT_EQ(picture.letters[0].start, 0);
    EXPECT_EQ(picture.letters[0].end(), ticks_from_ms(60));
    EXPECT_EQ(picture.letters[1].start, ticks_from_ms(60));
    EXPECT_EQ(picture.letters[2].start, ticks_from_ms(260));
    EXPECT_EQ(picture.letters[2].duration, ticks_from_ms(100));
    test::expect_well_formed(picture, 3);
}

TEST(LipSync, LeadMustBeWithinBroadcastTolerance) {
    EXPECT_NO_THROW(check_picture_lead(40, {}));
    EXPECT_NO_THROW(check_picture_lead(125, {}));
    EXPECT_NO_THROW(check_picture_lead(-45, {}));
    EXPECT_NE(test::input_error_of([] {
                  check_picture_lead(126, FileLoc{"s.toml", 3, 7});
              }).find("s.toml:3:7:"),
              std::string::npos);
    EXPECT_THROW(check_picture_lead(-46, {}), InputError);
}

}  // namespace yuz

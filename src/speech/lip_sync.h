#pragma once
// Lip sync: the mouth leads the sound slightly.
//
// ITU-R BT.1359 puts the threshold of detectability at sound 45 ms before the picture and
// 125 ms after it: viewers forgive a mouth that moves early far more than one that moves late,
// as in nature, where light arrives before sound. yuz shifts the letter keyframes earlier than
// the audio by `picture_lead`, 40 ms by default: a frame shows the state at its own time, so an
// event reaches the picture on the first frame at or after (event - lead); at 25 fps (40 ms a
// frame) the picture is then between 0 and 40 ms early and never late; at 24 fps at most 1.7 ms
// late. Both are well inside the tolerance. A lead outside [-45 ms, +125 ms] is refused.

#include "core/file_loc.h"
#include "core/ticks.h"
#include "speech/speech_timing.h"

namespace yuz {

inline constexpr double kDefaultPictureLeadMs = 40.0;
inline constexpr double kMaxPictureLeadMs = 125.0;  // picture early (sound late): BT.1359
inline constexpr double kMaxPictureLagMs = 45.0;    // picture late (sound early): BT.1359

// An InputError at `where` if `lead_ms` is outside the tolerance.
void check_picture_lead(double lead_ms, const FileLoc& where);

// The letter times the picture uses: every letter `lead` earlier than it is heard (letters
// are never before 0; a first letter that would be is shortened, never reordered). The clip's
// duration and audio stay as they are.
SpeechTiming picture_timing(const SpeechTiming& audio, Ticks lead);

}  // namespace yuz

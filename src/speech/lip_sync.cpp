#include "speech/lip_sync.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"

namespace yuz {

void check_picture_lead(double lead_ms, const FileLoc& where) {
    if (!(lead_ms <= kMaxPictureLeadMs && lead_ms >= -kMaxPictureLagMs)) {
        throw InputError(where,
                         fmt::format("a picture lead of {} ms is outside the lip-sync tolerance "
                                     "(ITU-R BT.1359: picture at most {} ms early or {} ms late)",
                                     lead_ms, kMaxPictureLeadMs, kMaxPictureLagMs));
    }
}

SpeechTiming picture_timing(const SpeechTiming& audio, Ticks lead) {
    SpeechTiming out = audio;
    Ticks previous_end = 0;
    for (auto& l : out.letters) {
        const Ticks start = std::max(l.start - lead, previous_end);
        const Ticks end = std::max(l.end() - lead, start + 1);
        l.start = start;
        l.duration = end - start;
        previous_end = end;
    }
    return out;
}

}  // namespace yuz

#pragma once
// Praat TextGrids (long and short text formats, UTF-8 or UTF-16), as forced aligners such as the
// Montreal Forced Aligner write them: interval tiers of phones or words. Point tiers are read
// and kept but carry no letter timing. Malformed files are InputErrors at file:line:column.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/file_loc.h"
#include "core/ticks.h"
#include "speech/speech_timing.h"

namespace yuz {

struct TextGridTier {
    std::string name;
    bool intervals = true;  // IntervalTier; false for a TextTier (points: start == end)
    Ticks start = 0, end = 0;
    std::vector<TimedLabel> items;  // in time order, never overlapping
    FileLoc loc;                    // where the tier's class is written
};

struct TextGrid {
    Ticks start = 0, end = 0;
    std::vector<TextGridTier> tiers;
};

// Parses the text of a TextGrid; `file` names it in messages.
TextGrid parse_textgrid(std::string_view bytes, const std::string& file);
TextGrid read_textgrid(const std::filesystem::path& path);

// Writes `grid` in Praat's long text format, UTF-8, atomically. Times are written to the
// nanosecond, finer than a tick's rounding, so reading the file back gives the same ticks.
void write_textgrid(const std::filesystem::path& path, const TextGrid& grid);

}  // namespace yuz

#pragma once
// Audacity label tracks (File > Export > Labels): one label per line, `start<TAB>end<TAB>text`,
// times in seconds. Lines that start with a backslash carry a label's frequency range (spectral
// selection) and are skipped. Malformed lines are InputErrors at file:line:column.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "speech/speech_timing.h"

namespace yuz {

std::vector<TimedLabel> parse_audacity_labels(std::string_view text, const std::string& file);
std::vector<TimedLabel> read_audacity_labels(const std::filesystem::path& path);

}  // namespace yuz

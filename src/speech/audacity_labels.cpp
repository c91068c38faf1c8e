#include "speech/audacity_labels.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace yuz {

namespace {

int characters(std::string_view s) {
    int n = 0;
    for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return n;
}

Ticks parse_seconds(std::string_view field, const FileLoc& loc, const char* what) {
    std::string s(field);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
    std::size_t lead = 0;
    while (lead < s.size() && s[lead] == ' ') ++lead;
    s.erase(0, lead);
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        throw InputError(loc, fmt::format("{} '{}' is not a number of seconds", what, field));
    }
    if (v < 0) throw InputError(loc, fmt::format("{} is negative", what));
    return ticks_from_seconds(v);
}

}  // namespace

std::vector<TimedLabel> parse_audacity_labels(std::string_view text, const std::string& file) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::vector<TimedLabel> labels;
    int line_number = 0;
    Ticks previous_end = 0;
    while (!text.empty()) {
        ++line_number;
        const auto newline = text.find('\n');
        std::string_view line = text.substr(0, newline);
        text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
        if (line.front() == '\\') continue;  // spectral selection of the label above

        const auto tab1 = line.find('\t');
        if (tab1 == std::string_view::npos) {
            throw InputError(FileLoc{file, line_number, 1},
                             "expected start<TAB>end<TAB>label (an Audacity label track)");
        }
        const auto tab2 = line.find('\t', tab1 + 1);
        const std::string_view start_field = line.substr(0, tab1);
        const std::string_view end_field = line.substr(
            tab1 + 1, tab2 == std::string_view::npos ? std::string_view::npos : tab2 - tab1 - 1);
        const FileLoc start_loc{file, line_number, 1};
        const FileLoc end_loc{file, line_number, characters(line.substr(0, tab1 + 1)) + 1};
        TimedLabel l;
        l.start = parse_seconds(start_field, start_loc, "the start");
        l.end = parse_seconds(end_field, end_loc, "the end");
        if (l.end < l.start) throw InputError(end_loc, "the label ends before it starts");
        if (l.start < previous_end) {
            throw InputError(start_loc,
                             "the label starts before the previous one ends (labels must be in "
                             "time order without overlaps)");
        }
        previous_end = l.end;
        if (tab2 != std::string_view::npos) {
            l.label = std::string(line.substr(tab2 + 1));
            l.loc = FileLoc{file, line_number, characters(line.substr(0, tab2 + 1)) + 1};
        } else {
            l.loc = FileLoc{file, line_number, characters(line) + 1};
        }
        labels.push_back(std::move(l));
    }
    return labels;
}

std::vector<TimedLabel> read_audacity_labels(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the label file", path.string()));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parse_audacity_labels(bytes.str(), path.string());
}

}  // namespace yuz

#include "face/skin_attributes.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include <fmt/core.h>

#include "core/error.h"

namespace yuz {

SkinAttributes load_skin_attributes(const std::filesystem::path& path, std::size_t vertex_count) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open file", path.string()));
    const std::string file = path.string();
    SkinAttributes attr;
    std::string line;
    int number = 0;
    std::size_t form = 0;  // fields per entry, set by the first one (4; 7 with a tint; 8 with
                           // a tint and the wrinkle map; 9 with its spacing too; 11 with the
                           // furrow guide as well)
    int form_line = 0;
    while (std::getline(in, line)) {
        ++number;
        if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::vector<std::pair<std::string, int>> fields;  // text, column
        for (std::size_t i = 0; i < line.size();) {
            if (std::isspace(static_cast<unsigned char>(line[i]))) {
                ++i;
                continue;
            }
            const std::size_t start = i;
            while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
            fields.emplace_back(line.substr(start, i - start), static_cast<int>(start) + 1);
        }
        if (fields.empty()) continue;
        const auto at = [&](std::size_t k) { return FileLoc{file, number, fields[k].second}; };
        if (fields.size() != 4 && fields.size() != 7 && fields.size() != 8 &&
            fields.size() != 9 && fields.size() != 11)
            throw InputError(at(0), fmt::format("expected `TAG JAW_WEIGHT LID LID_WEIGHT` and "
                                                "optionally `TINT_R TINT_G TINT_B` and then "
                                                "`WRINKLE`, `WRINKLE_SPACING` and `FURROW_GUIDE "
                                                "FURROW_GUIDE_WEIGHT`, found {} fields",
                                                fields.size()));
        if (form == 0) {
            form = fields.size();
            form_line = number;
        } else if (fields.size() != form) {
            throw InputError(at(0), fmt::format("{} fields, but the entry on line {} has {}: "
                                                "give the complexion tint and the wrinkle map "
                                                "on every line or on none",
                                                fields.size(), form_line, form));
        }
        const auto tag = parse_region_tag(fields[0].first);
        if (!tag)
            throw InputError(at(0), fmt::format("unknown tag `{}` (UPPER, LOWER, BOTH, NONE, "
                                                "JAW_ROT or EYEBLINK)",
                                                fields[0].first));
        // Field k as a finite number from lo to hi, else an error naming it and `range`.
        const auto number_in = [&](std::size_t k, std::string_view what, float lo, float hi,
                                   std::string_view range) {
            const std::string& s = fields[k].first;
            float v = 0;
            auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v) || v < lo ||
                v > hi)
                throw InputError(at(k), fmt::format("{} must be {}, found `{}`", what, range, s));
            return v;
        };
        constexpr float kUnbounded = std::numeric_limits<float>::infinity();
        const auto weight = [&](std::size_t k, std::string_view what) {
            return number_in(k, what, 0, 1, "a number from 0 to 1");
        };
        const std::string& lid = fields[2].first;
        if (lid != "-" && lid != "L" && lid != "R")
            throw InputError(at(2), fmt::format("LID must be `-`, `L` or `R`, found `{}`", lid));
        if (attr.tags.size() == vertex_count)
            throw InputError(at(0),
                             fmt::format("more entries than the skin's {} vertices", vertex_count));
        attr.tags.push_back(*tag);
        attr.jaw_weights.push_back(weight(1, "JAW_WEIGHT"));
        attr.lids.push_back(lid[0]);
        attr.lid_weights.push_back(weight(3, "LID_WEIGHT"));
        if (form >= 7) {
            const auto tint = [&](std::size_t k, std::string_view what) {
                return number_in(k, what, 0, kUnbounded, "a number of 0 or more");
            };
            attr.complexion.emplace_back(tint(4, "TINT_R"), tint(5, "TINT_G"), tint(6, "TINT_B"));
        }
        if (form >= 8) attr.wrinkle.push_back(weight(7, "WRINKLE"));
        if (form >= 9) {
            const float s = weight(8, "WRINKLE_SPACING");
            if (!(s > 0))
                throw InputError(at(8), fmt::format("WRINKLE_SPACING must be over 0, found `{}`",
                                                    fields[8].first));
            attr.wrinkle_spacing.push_back(s);
        }
        if (form == 11)
            attr.furrow_guide.emplace_back(
                number_in(9, "FURROW_GUIDE", -kUnbounded, kUnbounded, "a number"),
                weight(10, "FURROW_GUIDE_WEIGHT"));
        attr.lines.push_back(number);
    }
    if (attr.tags.size() != vertex_count)
        throw InputError(
            FileLoc{file, number, 0},
            fmt::format("{} entries for the skin's {} vertices", attr.tags.size(), vertex_count));
    return attr;
}

}  // namespace yuz

#include "script/tags.h"

#include <algorithm>
#include <string>
#include <vector>

namespace yuz {

namespace {
constexpr std::array<const char*, kTagNameCount> kNames{
    "SURPRISE", "DISGUST", "FEAR",    "ANGER",     "HAPPINESS", "SADNESS",
    "SMILE",    "EYEBROW", "EYEGAZE", "PUPILSIZE", "IRISSIZE",  "BLINK"};

int edit_distance(std::string_view a, std::string_view b) {
    std::vector<int> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        int diag = row[0];
        row[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const int up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}
}  // namespace

const char* tag_name_str(TagName t) {
    return kNames[static_cast<int>(t)];
}

std::optional<TagName> tag_name_from(std::string_view s) {
    for (int k = 0; k < kTagNameCount; ++k)
        if (s == kNames[k]) return static_cast<TagName>(k);
    return std::nullopt;
}

const char* expression_name(Expression e) {
    return kNames[static_cast<int>(e)];
}
const char* level_overlay_name(LevelOverlay o) {
    return o == LevelOverlay::Smile ? "SMILE" : "EYEBROW";
}

const std::array<Expression, kExpressionCount>& all_expressions() {
    static constexpr std::array<Expression, kExpressionCount> all{
        Expression::Surprise, Expression::Disgust,   Expression::Fear,
        Expression::Anger,    Expression::Happiness, Expression::Sadness};
    return all;
}

std::optional<TagName> closest_tag_name(std::string_view s) {
    std::string upper(s);
    for (char& c : upper)
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    std::optional<TagName> best;
    int best_d = 3;  // suggest only within two edits
    for (int k = 0; k < kTagNameCount; ++k) {
        const int d = edit_distance(upper, kNames[k]);
        if (d < best_d) {
            best_d = d;
            best = static_cast<TagName>(k);
        }
    }
    return best;
}

}  // namespace yuz

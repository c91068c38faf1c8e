#pragma once
// The tags of Table 7.1: six expressions with intensity levels, two overlays with intensity
// levels (SMILE, EYEBROW) and four procedural overlays (EYEGAZE, PUPILSIZE, IRISSIZE, BLINK).

#include <array>
#include <optional>
#include <string_view>

namespace yuz {

enum class Expression { Surprise, Disgust, Fear, Anger, Happiness, Sadness };
inline constexpr int kExpressionCount = 6;

// The overlays whose intensity is a level 1-10 between two definitions in the database.
enum class LevelOverlay { Smile, Eyebrow };
inline constexpr int kLevelOverlayCount = 2;

enum class TagName {
    Surprise,
    Disgust,
    Fear,
    Anger,
    Happiness,
    Sadness,  // expressions (same order as Expression)
    Smile,
    Eyebrow,  // level overlays
    Eyegaze,
    Pupilsize,
    Irissize,
    Blink  // procedural overlays
};
inline constexpr int kTagNameCount = 12;

// Levels run 1..10 (7.1.2); `\e{... -1}` removes.
inline constexpr int kMinLevel = 1;
inline constexpr int kMaxLevel = 10;
inline constexpr int kRemoveLevel = -1;

// Plausible ranges (human eyes): gaze within +-45 degrees of ahead; pupil 1-9 mm across
// (constricted .. dark-adapted); iris 8-14 mm (adult corneal diameters run about 10-13).
inline constexpr double kMaxGazeDegrees = 45;
inline constexpr double kMinPupilMm = 1, kMaxPupilMm = 9;
inline constexpr double kMinIrisMm = 8, kMaxIrisMm = 14;

const char* tag_name_str(TagName t);  // "HAPPINESS"
std::optional<TagName> tag_name_from(std::string_view s);
const char* expression_name(Expression e);
const char* level_overlay_name(LevelOverlay o);
const std::array<Expression, kExpressionCount>& all_expressions();

inline bool is_expression(TagName t) {
    return static_cast<int>(t) < kExpressionCount;
}
inline bool is_level_overlay(TagName t) {
    return t == TagName::Smile || t == TagName::Eyebrow;
}

// The closest tag name to a misspelling, if one is close enough to suggest.
std::optional<TagName> closest_tag_name(std::string_view s);

}  // namespace yuz

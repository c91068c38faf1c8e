#pragma once
// The thesis's own database files (A.4): letters.dat (Figure A.4) and expressions.dat
// (Figure A.5), white-space separated, so data written for the thesis's system can be used.
//
// letters.dat, per letter: its name (thesis ASCII, e.g. "a" or "S"), 35 muscle contractions,
// the jaw angle (negative opens: the figure's -8.0 is 8 degrees down), the tongue base x y z,
// then 4 tongue sections of width height thickness length midline: 59 numbers.
// expressions.dat, per expression: its name, 35 contractions at the lowest level, 35 at the
// highest, the jaw angle at the lowest and at the highest level (negative opens): 72 numbers.
// The 35 values map, in order, to the first 35 muscles of the canonical list (muscles.toml).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "database/pose.h"
#include "script/letters.h"

namespace yuz {

inline constexpr int kThesisMuscleCount = 35;
inline constexpr int kThesisLetterNumbers = kThesisMuscleCount + 1 + 3 + 4 * 5;  // 59
inline constexpr int kThesisExpressionNumbers = 2 * kThesisMuscleCount + 2;      // 72

struct ThesisLetter {
    std::string name;
    std::optional<Letter> letter;  // the name read in the thesis's ASCII encoding
    Pose pose;                     // tongue in the thesis head's units
    FileLoc loc;
};

struct ThesisExpression {
    std::string name;
    LevelDefinition definition;
    FileLoc loc;
};

// `muscles` is the canonical list (at least 35 names). Problems go to diags, with positions.
std::vector<ThesisLetter> read_thesis_letters(std::string_view text, const std::string& file,
                                              const std::vector<std::string>& muscles,
                                              Diagnostics& diags);
std::vector<ThesisExpression> read_thesis_expressions(std::string_view text,
                                                      const std::string& file,
                                                      const std::vector<std::string>& muscles,
                                                      Diagnostics& diags);

}  // namespace yuz

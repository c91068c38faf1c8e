#pragma once
// Digits in a script are read as Turkish number words ("42" -> "kırk iki"), as a speaker would
// say them, instead of being an error.

#include <optional>
#include <string>
#include <string_view>

namespace yuz {

// Up to this many digits (999 trilyon ...) are read as one number.
inline constexpr std::size_t kMaxNumberDigits = 15;

// The words for a run of ASCII digits, separated by single spaces, in UTF-8 lowercase. A run
// with a leading zero ("007") is read digit by digit, as Turkish speakers read codes. Empty if
// the run is longer than kMaxNumberDigits (and not led by zero) or contains a non-digit.
std::optional<std::string> turkish_number_words(std::string_view digits);

}  // namespace yuz

#include "database/thesis_format.h"

#include <fmt/core.h>

#include <charconv>
#include <cmath>

namespace yuz {

namespace {

struct Word {
    std::string text;
    FileLoc loc;
    std::optional<double> number;
};

std::optional<double> as_number(const std::string& s) {
    const char* first = s.data();
    if (!s.empty() && s[0] == '+') ++first;
    double v = 0;
    auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::vector<Word> split(std::string_view text, const std::string& file) {
    std::vector<Word> words;
    int line = 1, column = 1;
    Word cur;
    auto flush = [&] {
        if (cur.text.empty()) return;
        cur.number = as_number(cur.text);
        words.push_back(cur);
        cur = Word{};
    };
    for (char c : text) {
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
            flush();
        } else {
            if (cur.text.empty()) cur.loc = {file, line, column};
            cur.text += c;
        }
        if (c == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
            ++column;  // count characters, not UTF-8 continuation bytes
        }
    }
    flush();
    return words;
}

struct Entry {
    Word name;
    std::vector<double> numbers;
};

// Groups words into entries: a name followed by its numbers.
std::vector<Entry> entries(std::string_view text, const std::string& file, const char* kind,
                           Diagnostics& diags) {
    std::vector<Entry> out;
    for (const Word& w : split(text, file)) {
        if (!w.number) {
            out.push_back({w, {}});
        } else if (out.empty()) {
            diags.error(w.loc, fmt::format("expected the name of {} before its numbers", kind));
            out.push_back({Word{"?", w.loc, {}}, {*w.number}});
        } else {
            out.back().numbers.push_back(*w.number);
        }
    }
    return out;
}

void set_muscles(Pose& pose, const std::vector<std::string>& muscles, const double* values) {
    for (int k = 0; k < kThesisMuscleCount; ++k) pose.muscles[muscles[k]] = values[k];
}

bool enough_muscles(const std::vector<std::string>& muscles, const std::string& file,
                    Diagnostics& diags) {
    if (static_cast<int>(muscles.size()) >= kThesisMuscleCount) return true;
    diags.error(
        FileLoc{file, 0, 0},
        fmt::format("the thesis format needs 35 muscles, the muscle list has {}", muscles.size()));
    return false;
}

}  // namespace

std::vector<ThesisLetter> read_thesis_letters(std::string_view text, const std::string& file,
                                              const std::vector<std::string>& muscles,
                                              Diagnostics& diags) {
    std::vector<ThesisLetter> out;
    if (!enough_muscles(muscles, file, diags)) return out;
    for (const Entry& e : entries(text, file, "a letter", diags)) {
        if (static_cast<int>(e.numbers.size()) != kThesisLetterNumbers) {
            diags.error(e.name.loc,
                        fmt::format("letter '{}' has {} numbers; a letter has {} (35 muscle "
                                    "contractions, the jaw angle, the tongue base x y z and 4 "
                                    "tongue sections of 5)",
                                    e.name.text, e.numbers.size(), kThesisLetterNumbers));
            continue;
        }
        ThesisLetter l;
        l.name = e.name.text;
        l.loc = e.name.loc;
        if (l.name.size() == 1)
            l.letter =
                letter_from_char(static_cast<unsigned char>(l.name[0]), ScriptEncoding::Ascii);
        if (!l.letter)
            diags.warning(l.loc, fmt::format("'{}' is not a letter of the thesis's ASCII "
                                             "alphabet",
                                             l.name));
        const double* n = e.numbers.data();
        set_muscles(l.pose, muscles, n);
        l.pose.jaw_degrees = 0.0 - n[35];  // the thesis writes opening as negative
        TongueShape t;
        t.base = {n[36], n[37], n[38]};
        for (int s = 0; s < 4; ++s) {
            const double* p = n + 39 + 5 * s;
            t.sections[s] = {p[0], p[1], p[2], p[3], p[4]};
        }
        l.pose.tongue = t;
        out.push_back(l);
    }
    return out;
}

std::vector<ThesisExpression> read_thesis_expressions(std::string_view text,
                                                      const std::string& file,
                                                      const std::vector<std::string>& muscles,
                                                      Diagnostics& diags) {
    std::vector<ThesisExpression> out;
    if (!enough_muscles(muscles, file, diags)) return out;
    for (const Entry& e : entries(text, file, "an expression", diags)) {
        if (static_cast<int>(e.numbers.size()) != kThesisExpressionNumbers) {
            diags.error(e.name.loc,
                        fmt::format("expression '{}' has {} numbers; an expression has {} (35 "
                                    "contractions at the lowest level, 35 at the highest, and "
                                    "the jaw angle at each)",
                                    e.name.text, e.numbers.size(), kThesisExpressionNumbers));
            continue;
        }
        ThesisExpression x;
        x.name = e.name.text;
        x.loc = e.name.loc;
        const double* n = e.numbers.data();
        set_muscles(x.definition.low, muscles, n);
        set_muscles(x.definition.high, muscles, n + 35);
        x.definition.low.jaw_degrees = 0.0 - n[70];
        x.definition.high.jaw_degrees = 0.0 - n[71];
        out.push_back(x);
    }
    return out;
}

}  // namespace yuz

#include "script/parser.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "script/tokenizer.h"

namespace yuz {

namespace {

// A plain decimal number: optional sign, digits, optional fraction. No exponents, hex or inf.
std::optional<double> parse_number(const std::string& s) {
    std::size_t k = 0;
    if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
    std::size_t digits = 0;
    while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k, ++digits;
    if (k < s.size() && s[k] == '.') {
        ++k;
        while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k, ++digits;
    }
    if (digits == 0 || k != s.size()) return std::nullopt;
    const char* first = s.data() + (s[0] == '+' ? 1 : 0);
    double v = 0;
    auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

class Parser {
  public:
    explicit Parser(Diagnostics& diags) : diags_(diags) {}

    void add(const Token& t, ParsedScript& out) {
        switch (t.kind) {
            case TokenKind::Letter:
                out.events.push_back(LetterEvent{t.letter, t.loc});
                return;
            case TokenKind::Space:
                out.events.push_back(PauseEvent{0, t.loc});
                return;
            case TokenKind::Punctuation:
                out.events.push_back(PauseEvent{t.punctuation, t.loc});
                return;
            case TokenKind::Tag:
                if (auto e = tag(t)) out.events.push_back(*e);
                return;
        }
    }

  private:
    std::optional<ScriptEvent> tag(const Token& t) {
        const TagWord& head = t.words.front();
        const auto name = tag_name_from(head.text);
        if (!name) {
            std::string msg = fmt::format("unknown tag '{}'", head.text);
            if (auto near = closest_tag_name(head.text))
                msg += fmt::format(" (did you mean {}?)", tag_name_str(*near));
            else
                msg +=
                    " (tags: SURPRISE DISGUST FEAR ANGER HAPPINESS SADNESS SMILE EYEBROW "
                    "EYEGAZE PUPILSIZE IRISSIZE BLINK)";
            diags_.error(head.loc, msg);
            return std::nullopt;
        }
        const bool begin = t.verb == 'b';
        const char* n = tag_name_str(*name);
        if (is_expression(*name) || is_level_overlay(*name)) return level_tag(t, *name, begin);
        if (!begin) {
            diags_.error(t.loc, fmt::format("\\e{{{}}} is not a tag: {} is set with \\b and "
                                            "changed by setting it again",
                                            n, n));
            return std::nullopt;
        }
        switch (*name) {
            case TagName::Eyegaze: {
                if (!count(t, 2, "a yaw and a pitch in degrees")) return std::nullopt;
                auto yaw = number(t.words[1], n, "yaw");
                auto pitch = number(t.words[2], n, "pitch");
                if (!yaw || !pitch) return std::nullopt;
                bool ok = in_range(t.words[1], *yaw, -kMaxGazeDegrees, kMaxGazeDegrees,
                                   "EYEGAZE yaw", "degrees");
                ok = in_range(t.words[2], *pitch, -kMaxGazeDegrees, kMaxGazeDegrees,
                              "EYEGAZE pitch", "degrees") &&
                     ok;
                if (!ok) return std::nullopt;
                return GazeTag{*yaw, *pitch, t.loc};
            }
            case TagName::Pupilsize:
            case TagName::Irissize: {
                const bool pupil = *name == TagName::Pupilsize;
                if (!count(t, 1, "a diameter in millimetres")) return std::nullopt;
                auto mm = number(t.words[1], n, "diameter");
                if (!mm) return std::nullopt;
                if (!in_range(t.words[1], *mm, pupil ? kMinPupilMm : kMinIrisMm,
                              pupil ? kMaxPupilMm : kMaxIrisMm,
                              pupil ? "PUPILSIZE diameter" : "IRISSIZE diameter", "mm"))
                    return std::nullopt;
                return EyeSizeTag{pupil, *mm, t.loc};
            }
            case TagName::Blink:
                return blink(t);
            default:
                return std::nullopt;
        }
    }

    std::optional<ScriptEvent> level_tag(const Token& t, TagName name, bool begin) {
        const char* n = tag_name_str(name);
        if (!count(t, 1, begin ? "a level from 1 to 10" : "a level from 1 to 10, or -1 to remove"))
            return std::nullopt;
        const TagWord& w = t.words[1];
        auto v = number(w, n, "level");
        if (!v) return std::nullopt;
        const bool whole = *v == std::floor(*v);
        const bool ok =
            whole && ((*v >= kMinLevel && *v <= kMaxLevel) || (!begin && *v == kRemoveLevel));
        if (!ok) {
            if (begin && *v == kRemoveLevel)
                diags_.error(w.loc, fmt::format("\\b{{{} -1}}: -1 removes an expression and "
                                                "belongs in \\e{{{} -1}}",
                                                n, n));
            else
                diags_.error(w.loc, fmt::format("{} level {} is out of range: levels are whole "
                                                "numbers from 1 to 10{}",
                                                n, w.text, begin ? "" : " (or -1 to remove)"));
            return std::nullopt;
        }
        return LevelTag{name, begin, static_cast<int>(*v), t.loc};
    }

    std::optional<ScriptEvent> blink(const Token& t) {
        if (!count(t, 2,
                   "an eye (0 right, 1 left) and an action (0 open, 1 close, 2 open both, "
                   "3 close both)"))
            return std::nullopt;
        auto p1 = number(t.words[1], "BLINK", "eye");
        auto p2 = number(t.words[2], "BLINK", "action");
        if (!p1 || !p2) return std::nullopt;
        if (!(*p2 == 0 || *p2 == 1 || *p2 == 2 || *p2 == 3)) {
            diags_.error(t.words[2].loc, fmt::format("BLINK action {} is not 0 (open), 1 (close), "
                                                     "2 (open both) or 3 (close both)",
                                                     t.words[2].text));
            return std::nullopt;
        }
        const int action = static_cast<int>(*p2);
        BlinkTag b;
        b.loc = t.loc;
        b.close = action == 1 || action == 3;
        if (action >= 2) {
            b.eyes = BlinkEyes::Both;  // the thesis: p1 is then any number
        } else {
            if (!(*p1 == 0 || *p1 == 1)) {
                diags_.error(t.words[1].loc, fmt::format("BLINK eye {} is not 0 (right) or 1 "
                                                         "(left)",
                                                         t.words[1].text));
                return std::nullopt;
            }
            b.eyes = *p1 == 0 ? BlinkEyes::Right : BlinkEyes::Left;
        }
        return b;
    }

    bool count(const Token& t, std::size_t wanted, const char* what) {
        const std::size_t got = t.words.size() - 1;
        if (got == wanted) return true;
        const TagWord& head = t.words.front();
        diags_.error(got > wanted ? t.words[wanted + 1].loc : head.loc,
                     fmt::format("{} takes {} parameter{} ({}), got {}", head.text, wanted,
                                 wanted == 1 ? "" : "s", what, got));
        return false;
    }

    std::optional<double> number(const TagWord& w, const char* tag, const char* what) {
        auto v = parse_number(w.text);
        if (!v) diags_.error(w.loc, fmt::format("{} {} '{}' is not a number", tag, what, w.text));
        return v;
    }

    bool in_range(const TagWord& w, double v, double lo, double hi, const char* what,
                  const char* unit) {
        if (v >= lo && v <= hi) return true;
        diags_.error(w.loc, fmt::format("{} {} is out of range: it must be from {} to {} {}", what,
                                        w.text, lo, hi, unit));
        return false;
    }

    Diagnostics& diags_;
};

}  // namespace

ParsedScript parse_tokens(const std::vector<Token>& tokens, Diagnostics& diags) {
    ParsedScript out;
    Parser p(diags);
    for (const Token& t : tokens) p.add(t, out);
    return out;
}

ParsedScript parse_script(std::string_view text, const FileLoc& origin, ScriptEncoding encoding,
                          Diagnostics& diags) {
    // Tokens and tags are checked in two passes; their messages are merged in reading order.
    Diagnostics token_diags, tag_diags;
    ParsedScript out = parse_tokens(tokenize(text, origin, encoding, token_diags), tag_diags);
    std::vector<Diagnostic> all = token_diags.items();
    all.insert(all.end(), tag_diags.items().begin(), tag_diags.items().end());
    std::stable_sort(all.begin(), all.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::pair(a.loc.line, a.loc.column) < std::pair(b.loc.line, b.loc.column);
    });
    for (auto& d : all) diags.add(std::move(d));
    return out;
}

}  // namespace yuz

#include "script/tokenizer.h"

#include <fmt/core.h>

#include "script/turkish_numbers.h"
#include "script/utf8.h"

namespace yuz {

namespace {

bool is_space(char32_t c) {
    return c == U' ' || c == U'\t' || c == U'\n' || c == U'\r' || c == 0xA0 || c == U'\f' ||
           c == U'\v';
}
bool is_punctuation(char32_t c) {
    return c == U'!' || c == U',' || c == U'.' || c == U'?';
}
bool is_digit(char32_t c) {
    return c >= U'0' && c <= U'9';
}
bool is_line_end(char32_t c) {
    return c == U'\n' || c == U'\r';
}

constexpr const char* kAsciiRule =
    "the thesis's ASCII encoding takes lowercase letters, with C G I O U S for ç ğ ı ö ü ş";

// Why a character is no letter in `encoding`, and whether the other encoding takes it.
std::string invalid_letter_message(char32_t c, ScriptEncoding encoding) {
    const std::string shown = describe_char(c);
    if (encoding == ScriptEncoding::Ascii) {
        if (auto l = letter_from_char(c, ScriptEncoding::Utf8)) {
            if (c >= 0x80)
                return fmt::format(
                    "{} is not valid in the ASCII encoding (write '{}' for {}); the UTF-8 "
                    "encoding accepts it",
                    shown, letter_ascii(*l), letter_utf8(*l));
            return fmt::format(
                "{} is not a letter in the ASCII encoding ({}); the UTF-8 encoding would read "
                "it as '{}'",
                shown, kAsciiRule, letter_utf8(*l));
        }
    }
    const bool looks_like_letter = (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z') ||
                                   (c >= 0xC0 && c < 0x250 && c != 0xD7 && c != 0xF7);
    const char* other = encoding == ScriptEncoding::Ascii ? "UTF-8" : "ASCII";
    if (looks_like_letter)
        return fmt::format("{} is not a Turkish letter (the {} encoding does not accept it either)",
                           shown, other);
    return fmt::format(
        "{} is not a letter, a punctuation mark (! , . ?), white space or a tag (the {} "
        "encoding does not accept it either)",
        shown, other);
}

class Tokenizer {
  public:
    Tokenizer(std::vector<DecodedChar> chars, ScriptEncoding encoding, Diagnostics& diags)
        : chars_(std::move(chars)), encoding_(encoding), diags_(diags) {}

    std::vector<Token> run() {
        if (!chars_.empty() && chars_[0].valid && chars_[0].code == 0xFEFF) pos_ = 1;  // BOM
        while (pos_ < chars_.size()) step();
        return std::move(out_);
    }

  private:
    const DecodedChar& at(std::size_t k) const { return chars_[k]; }

    void step() {
        const DecodedChar& ch = at(pos_);
        if (!ch.valid) {
            diags_.error(ch.loc, "invalid UTF-8 byte sequence");
            ++pos_;
            return;
        }
        const char32_t c = ch.code;
        if (c == U'\\') return read_tag();
        if (c == U'{' || c == U'}') {
            diags_.error(ch.loc, fmt::format("stray '{}' outside a tag (a tag is \\b{{...}} or "
                                             "\\e{{...}})",
                                             c == U'{' ? '{' : '}'));
            ++pos_;
            return;
        }
        if (is_space(c)) {
            Token t;
            t.kind = TokenKind::Space;
            t.loc = ch.loc;
            out_.push_back(t);
            ++pos_;
            return;
        }
        if (is_punctuation(c)) {
            Token t;
            t.kind = TokenKind::Punctuation;
            t.loc = ch.loc;
            t.punctuation = static_cast<char>(c);
            out_.push_back(t);
            ++pos_;
            return;
        }
        if (is_digit(c)) return read_number();
        if (auto l = letter_from_char(c, encoding_)) {
            maybe_warn_ascii_spelling(ch);
            Token t;
            t.kind = TokenKind::Letter;
            t.loc = ch.loc;
            t.letter = *l;
            out_.push_back(t);
            ++pos_;
            return;
        }
        diags_.error(ch.loc, invalid_letter_message(c, encoding_));
        ++pos_;
    }

    // In UTF-8, "nasIlsIn" reads well (I is ı) but "konuSmak" does not (S is s): an uppercase
    // C G O U S after a lowercase letter hints that the script is in the thesis's ASCII.
    void maybe_warn_ascii_spelling(const DecodedChar& ch) {
        if (encoding_ != ScriptEncoding::Utf8 || warned_ascii_) return;
        const char32_t c = ch.code;
        if (c != U'C' && c != U'G' && c != U'O' && c != U'U' && c != U'S') return;
        if (pos_ == 0 || !at(pos_ - 1).valid) return;
        const char32_t prev = at(pos_ - 1).code;
        if (!(prev >= U'a' && prev <= U'z')) return;
        warned_ascii_ = true;
        diags_.warning(ch.loc,
                       fmt::format("uppercase '{}' inside a word reads as '{}' in UTF-8; "
                                   "if this script uses the thesis's ASCII spelling "
                                   "('{}' = {}), select the ASCII encoding (--ascii or "
                                   "encoding = \"ascii\")",
                                   static_cast<char>(c), static_cast<char>(c - U'A' + U'a'),
                                   static_cast<char>(c),
                                   letter_utf8(*letter_from_char(c, ScriptEncoding::Ascii))));
    }

    void read_number() {
        const std::size_t start = pos_;
        std::string digits;
        while (pos_ < chars_.size() && at(pos_).valid && is_digit(at(pos_).code))
            digits += static_cast<char>(at(pos_++).code);
        const FileLoc loc = at(start).loc;
        auto words = turkish_number_words(digits);
        if (!words) {
            diags_.error(loc, fmt::format("number {} has more than {} digits; write it in words",
                                          digits, kMaxNumberDigits));
            return;
        }
        for (const DecodedChar& w : decode_utf8(*words, loc)) {
            Token t;
            t.loc = loc;
            t.from_digits = true;
            if (w.code == U' ') {
                t.kind = TokenKind::Space;
            } else {
                t.kind = TokenKind::Letter;
                t.letter = *letter_from_char(w.code, ScriptEncoding::Utf8);
            }
            out_.push_back(t);
        }
    }

    // Skips the rest of a broken tag: to its closing brace on this line, else to the line end.
    void skip_broken_tag() {
        while (pos_ < chars_.size()) {
            const DecodedChar& ch = at(pos_);
            if (ch.valid && is_line_end(ch.code)) return;
            ++pos_;
            if (ch.valid && ch.code == U'}') return;
        }
    }

    void read_tag() {
        const FileLoc start = at(pos_).loc;
        ++pos_;
        if (pos_ >= chars_.size()) {
            diags_.error(start, "'\\' at the end of the script: a tag is \\b{...} or \\e{...}");
            return;
        }
        const DecodedChar& v = at(pos_);
        if (!v.valid || (v.code != U'b' && v.code != U'e')) {
            const bool brace = v.valid && v.code == U'{';
            diags_.error(brace ? start : v.loc,
                         brace ? std::string("tag without a verb: write \\b{...} to begin or "
                                             "\\e{...} to end")
                               : fmt::format("unknown tag verb {}: a tag begins with \\b or \\e",
                                             v.valid ? describe_char(v.code) : "(invalid UTF-8)"));
            skip_broken_tag();
            return;
        }
        Token t;
        t.kind = TokenKind::Tag;
        t.loc = start;
        t.verb = static_cast<char>(v.code);
        ++pos_;
        if (pos_ >= chars_.size() || !at(pos_).valid || at(pos_).code != U'{') {
            diags_.error(pos_ < chars_.size() ? at(pos_).loc : v.loc,
                         fmt::format("expected '{{' after \\{}", t.verb));
            skip_broken_tag();
            return;
        }
        ++pos_;
        std::string word;
        FileLoc word_loc;
        auto flush = [&] {
            if (!word.empty()) t.words.push_back({word, word_loc});
            word.clear();
        };
        while (true) {
            if (pos_ >= chars_.size() || (at(pos_).valid && is_line_end(at(pos_).code))) {
                diags_.error(start, "unterminated tag: missing '}'");
                return;
            }
            const DecodedChar& ch = at(pos_);
            if (!ch.valid) {
                diags_.error(ch.loc, "invalid UTF-8 byte sequence");
                skip_broken_tag();
                return;
            }
            if (ch.code == U'}') {
                t.close_loc = ch.loc;
                ++pos_;
                break;
            }
            if (ch.code == U'{' || ch.code == U'\\') {
                diags_.error(ch.loc, fmt::format("{} inside a tag (tags do not nest)",
                                                 describe_char(ch.code)));
                skip_broken_tag();
                return;
            }
            if (ch.code == U' ' || ch.code == U'\t') {
                flush();
            } else {
                if (word.empty()) word_loc = ch.loc;
                word += utf8_encode(ch.code);
            }
            ++pos_;
        }
        flush();
        if (t.words.empty()) {
            diags_.error(start,
                         fmt::format("empty tag \\{}{{}}: name an expression or overlay", t.verb));
            return;
        }
        out_.push_back(std::move(t));
    }

    std::vector<DecodedChar> chars_;
    ScriptEncoding encoding_;
    Diagnostics& diags_;
    std::size_t pos_ = 0;
    bool warned_ascii_ = false;
    std::vector<Token> out_;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text, const FileLoc& origin, ScriptEncoding encoding,
                            Diagnostics& diags) {
    return Tokenizer(decode_utf8(text, origin), encoding, diags).run();
}

}  // namespace yuz

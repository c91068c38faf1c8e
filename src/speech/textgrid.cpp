#include "speech/textgrid.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "script/letters.h"
#include "script/utf8.h"

namespace yuz {

namespace {

// Praat's UTF-16 files (it writes them when a label is not ASCII) become UTF-8 here.
std::string to_utf8(std::string_view bytes, const std::string& file) {
    if (bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF")
        return std::string(bytes.substr(3));
    const bool be = bytes.size() >= 2 && bytes.substr(0, 2) == "\xFE\xFF";
    const bool le = bytes.size() >= 2 && bytes.substr(0, 2) == "\xFF\xFE";
    if (!be && !le) return std::string(bytes);
    std::u32string text;
    for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
        const auto a = static_cast<unsigned char>(bytes[i]),
                   b = static_cast<unsigned char>(bytes[i + 1]);
        char32_t unit = be ? (a << 8 | b) : (b << 8 | a);
        if (unit >= 0xD800 && unit <= 0xDBFF && i + 3 < bytes.size()) {
            const auto c = static_cast<unsigned char>(bytes[i + 2]),
                       d = static_cast<unsigned char>(bytes[i + 3]);
            const char32_t low = be ? (c << 8 | d) : (d << 8 | c);
            if (low < 0xDC00 || low > 0xDFFF)
                throw InputError(FileLoc{file, 0, 0}, "malformed UTF-16");
            unit = 0x10000 + ((unit - 0xD800) << 10) + (low - 0xDC00);
            i += 2;
        } else if (unit >= 0xD800 && unit <= 0xDFFF) {
            throw InputError(FileLoc{file, 0, 0}, "malformed UTF-16");
        }
        text.push_back(unit);
    }
    return utf8_encode(text);
}

enum class TokenKind { Number, String, Flag, End };

struct Token {
    TokenKind kind = TokenKind::End;
    double number = 0;
    std::string text;  // string contents, or the flag ("exists"/"absent")
    FileLoc loc;
};

// Praat's text format is a sequence of numbers, quoted strings and <flags>; the long format's
// `name =` labels, `[n]` indices and `!` comments are skipped, which is how Praat reads it too.
class Tokenizer {
  public:
    Tokenizer(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

    Token next() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '"') return string_token();
            if (c == '<') return flag_token();
            if (c == '!') {
                while (pos_ < text_.size() && text_[pos_] != '\n') advance();
            } else if (c == '[') {
                while (pos_ < text_.size() && text_[pos_] != ']') advance();
            } else if (is_number_start()) {
                return number_token();
            } else if (is_alpha(c)) {
                while (pos_ < text_.size() && (is_alpha(text_[pos_]) || is_digit(text_[pos_])))
                    advance();
            } else {
                advance();
            }
        }
        return Token{TokenKind::End, 0, "", here()};
    }

    FileLoc here() const { return FileLoc{file_, line_, column_}; }

  private:
    static bool is_alpha(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    }
    static bool is_digit(char c) { return c >= '0' && c <= '9'; }

    bool is_number_start() const {
        const char c = text_[pos_];
        if (is_digit(c)) return true;
        if ((c == '-' || c == '+' || c == '.') && pos_ + 1 < text_.size()) {
            const char d = text_[pos_ + 1];
            return is_digit(d) || (d == '.' && c != '.');
        }
        return false;
    }

    void advance() {
        const auto c = static_cast<unsigned char>(text_[pos_]);
        ++pos_;
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((c & 0xC0) != 0x80) {
            // a column is a character: only the first byte of a UTF-8 sequence counts
            ++column_;
        } else {
            return;
        }
    }

    Token number_token() {
        Token t{TokenKind::Number, 0, "", here()};
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '!') advance();
        std::string word(text_.substr(begin, pos_ - begin));
        if (word.front() == '+') word.erase(0, 1);
        double v = 0;
        const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
        if (ec != std::errc() || end != word.data() + word.size()) {
            throw InputError(t.loc, fmt::format("'{}' is not a number", word));
        }
        t.number = v;
        return t;
    }

    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

    Token string_token() {
        Token t{TokenKind::String, 0, "", here()};
        advance();  // opening quote
        while (true) {
            if (pos_ >= text_.size())
                throw InputError(t.loc, "string is never closed (missing '\"')");
            if (text_[pos_] == '"') {
                if (pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {  // "" is a quote inside
                    t.text.push_back('"');
                    advance();
                    advance();
                    continue;
                }
                advance();
                return t;
            }
            t.text.push_back(text_[pos_]);
            advance();
        }
    }

    Token flag_token() {
        Token t{TokenKind::Flag, 0, "", here()};
        advance();
        while (pos_ < text_.size() && text_[pos_] != '>' && text_[pos_] != '\n') {
            t.text.push_back(text_[pos_]);
            advance();
        }
        if (pos_ >= text_.size() || text_[pos_] != '>')
            throw InputError(t.loc, "'<' without a closing '>'");
        advance();
        return t;
    }

    std::string_view text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1, column_ = 1;
};

class Reader {
  public:
    Reader(std::string_view text, const std::string& file) : tokens_(text, file) {}

    Token expect(TokenKind kind, const char* what) {
        Token t = tokens_.next();
        if (t.kind != kind) {
            const char* got = t.kind == TokenKind::End      ? "the end of the file"
                              : t.kind == TokenKind::Number ? "a number"
                              : t.kind == TokenKind::String ? "a string"
                                                            : "a <flag>";
            throw InputError(t.loc, fmt::format("expected {}, found {}", what, got));
        }
        return t;
    }

    std::string string(const char* what) { return expect(TokenKind::String, what).text; }

    std::pair<Ticks, FileLoc> time(const char* what) {
        const Token t = expect(TokenKind::Number, what);
        if (!std::isfinite(t.number))
            throw InputError(t.loc, fmt::format("{} is not finite", what));
        return {ticks_from_seconds(t.number), t.loc};
    }

    std::pair<long, FileLoc> count(const char* what) {
        const Token t = expect(TokenKind::Number, what);
        if (t.number < 0 || t.number != static_cast<double>(static_cast<long>(t.number)) ||
            t.number > 1e8) {
            throw InputError(t.loc, fmt::format("{} must be a whole number >= 0", what));
        }
        return {static_cast<long>(t.number), t.loc};
    }

    Token peek_after_end() { return tokens_.next(); }

  private:
    Tokenizer tokens_;
};

TextGridTier read_tier(Reader& r, const TextGrid& grid) {
    TextGridTier tier;
    const Token cls =
        r.expect(TokenKind::String, "a tier class (\"IntervalTier\" or \"TextTier\")");
    tier.loc = cls.loc;
    if (cls.text == "IntervalTier")
        tier.intervals = true;
    else if (cls.text == "TextTier")
        tier.intervals = false;
    else
        throw InputError(
            cls.loc, fmt::format("unknown tier class \"{}\" (IntervalTier or TextTier)", cls.text));
    tier.name = r.string("the tier's name");
    const auto [start, start_loc] = r.time("the tier's start time");
    const auto [end, end_loc] = r.time("the tier's end time");
    if (end < start) throw InputError(end_loc, "the tier ends before it starts");
    if (start < grid.start || end > grid.end) {
        throw InputError(start_loc, "the tier reaches outside the TextGrid's time range");
    }
    tier.start = start;
    tier.end = end;
    const auto [n, n_loc] =
        r.count(tier.intervals ? "the number of intervals" : "the number of points");
    Ticks previous_end = start;
    for (long i = 0; i < n; ++i) {
        TimedLabel item;
        FileLoc at;
        if (tier.intervals) {
            const auto [a, a_loc] = r.time("an interval's start time");
            const auto [b, b_loc] = r.time("an interval's end time");
            if (b < a) throw InputError(b_loc, "the interval ends before it starts");
            if (a < previous_end)
                throw InputError(a_loc, "the interval starts before the previous one ends");
            if (b > end) throw InputError(b_loc, "the interval ends after its tier");
            item.start = a;
            item.end = b;
            previous_end = b;
        } else {
            const auto [p, p_loc] = r.time("a point's time");
            if (p < previous_end)
                throw InputError(p_loc, "the point comes before the previous one");
            item.start = item.end = previous_end = p;
        }
        const Token label = r.expect(TokenKind::String,
                                     tier.intervals ? "the interval's text" : "the point's mark");
        item.label = label.text;
        item.loc = label.loc;
        tier.items.push_back(std::move(item));
    }
    return tier;
}

void write_string(std::ostream& out, std::string_view s) {
    out << '"';
    for (char c : s) {
        if (c == '"') out << '"';
        out << c;
    }
    out << '"';
}

std::string seconds(Ticks t) {
    return fmt::format("{:.9f}", seconds_from_ticks(t));
}

}  // namespace

TextGrid parse_textgrid(std::string_view bytes, const std::string& file) {
    const std::string text = to_utf8(bytes, file);
    Reader r(text, file);
    const Token type = r.expect(TokenKind::String, "\"ooTextFile\" (the file type)");
    if (type.text != "ooTextFile" && type.text != "ooTextFile short") {
        throw InputError(
            type.loc,
            fmt::format("file type \"{}\" is not a Praat text file (\"ooTextFile\")", type.text));
    }
    const Token cls = r.expect(TokenKind::String, "\"TextGrid\" (the object class)");
    if (cls.text != "TextGrid") {
        throw InputError(cls.loc, fmt::format("object class \"{}\" is not a TextGrid", cls.text));
    }
    TextGrid grid;
    const auto [start, start_loc] = r.time("the TextGrid's start time");
    const auto [end, end_loc] = r.time("the TextGrid's end time");
    if (end < start) throw InputError(end_loc, "the TextGrid ends before it starts");
    grid.start = start;
    grid.end = end;
    const Token tiers = r.expect(TokenKind::Flag, "<exists> or <absent> (whether there are tiers)");
    if (tiers.text == "exists") {
        const auto [n, n_loc] = r.count("the number of tiers");
        for (long i = 0; i < n; ++i) grid.tiers.push_back(read_tier(r, grid));
    } else if (tiers.text != "absent") {
        throw InputError(tiers.loc, fmt::format("<{}> should be <exists> or <absent>", tiers.text));
    }
    const Token rest = r.peek_after_end();
    if (rest.kind != TokenKind::End) throw InputError(rest.loc, "more data after the last tier");
    return grid;
}

TextGrid read_textgrid(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the TextGrid", path.string()));
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parse_textgrid(bytes.str(), path.string());
}

void write_textgrid(const std::filesystem::path& path, const TextGrid& grid) {
    std::ostringstream out;
    out << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n";
    out << "xmin = " << seconds(grid.start) << "\nxmax = " << seconds(grid.end) << "\n";
    out << "tiers? <exists>\nsize = " << grid.tiers.size() << "\nitem []:\n";
    for (std::size_t t = 0; t < grid.tiers.size(); ++t) {
        const auto& tier = grid.tiers[t];
        out << "    item [" << t + 1 << "]:\n";
        out << "        class = \"" << (tier.intervals ? "IntervalTier" : "TextTier") << "\"\n";
        out << "        name = ";
        write_string(out, tier.name);
        out << "\n        xmin = " << seconds(tier.start)
            << "\n        xmax = " << seconds(tier.end) << "\n";
        const char* what = tier.intervals ? "intervals" : "points";
        out << "        " << what << ": size = " << tier.items.size() << "\n";
        for (std::size_t i = 0; i < tier.items.size(); ++i) {
            const auto& item = tier.items[i];
            out << "        " << what << " [" << i + 1 << "]:\n";
            if (tier.intervals) {
                out << "            xmin = " << seconds(item.start)
                    << "\n            xmax = " << seconds(item.end) << "\n            text = ";
            } else {
                out << "            number = " << seconds(item.start) << "\n            mark = ";
            }
            write_string(out, item.label);
            out << "\n";
        }
    }
    const std::string bytes = out.str();
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream file(tmp, std::ios::binary);
        file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!file)
            throw std::runtime_error(fmt::format("{}: cannot write the TextGrid", path.string()));
    });
}

}  // namespace yuz

#include "script/utf8.h"

#include <fmt/core.h>

namespace yuz {

namespace {

// Length of the sequence a lead byte starts, 0 if it cannot start one.
int sequence_length(unsigned char b) {
    if (b < 0x80) return 1;
    if (b >= 0xC2 && b <= 0xDF) return 2;
    if (b >= 0xE0 && b <= 0xEF) return 3;
    if (b >= 0xF0 && b <= 0xF4) return 4;
    return 0;
}

bool is_continuation(unsigned char b) {
    return (b & 0xC0) == 0x80;
}

}  // namespace

std::vector<DecodedChar> decode_utf8(std::string_view text, const FileLoc& origin) {
    std::vector<DecodedChar> out;
    out.reserve(text.size());
    int line = origin.line > 0 ? origin.line : 1;
    int column = origin.column > 0 ? origin.column : 1;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto b0 = static_cast<unsigned char>(text[i]);
        DecodedChar c;
        c.loc = {origin.file, line, column};
        const int len = sequence_length(b0);
        std::size_t used = 1;
        if (len == 0) {
            c.valid = false;
        } else if (len == 1) {
            c.code = b0;
        } else {
            char32_t cp = b0 & (0x7F >> len);
            bool ok = i + len <= text.size();
            for (int k = 1; ok && k < len; ++k) {
                const auto b = static_cast<unsigned char>(text[i + k]);
                if (!is_continuation(b)) {
                    ok = false;
                    used = k;  // resynchronise at the byte that broke the sequence
                    break;
                }
                cp = (cp << 6) | (b & 0x3F);
            }
            if (ok) {
                used = len;
                const bool overlong = (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000);
                const bool surrogate = cp >= 0xD800 && cp <= 0xDFFF;
                if (overlong || surrogate || cp > 0x10FFFF) ok = false;
            } else if (i + len > text.size()) {
                // Truncated at the end: swallow the continuation bytes that are there.
                used = 1;
                while (i + used < text.size() &&
                       is_continuation(static_cast<unsigned char>(text[i + used])))
                    ++used;
            }
            c.valid = ok;
            c.code = ok ? cp : 0xFFFD;
        }
        if (!c.valid) c.code = 0xFFFD;
        out.push_back(c);
        i += used;
        if (c.valid && c.code == U'\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return out;
}

std::string utf8_encode(char32_t c) {
    std::string s;
    if (c < 0x80) {
        s += static_cast<char>(c);
    } else if (c < 0x800) {
        s += static_cast<char>(0xC0 | (c >> 6));
        s += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        s += static_cast<char>(0xE0 | (c >> 12));
        s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        s += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        s += static_cast<char>(0xF0 | (c >> 18));
        s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        s += static_cast<char>(0x80 | (c & 0x3F));
    }
    return s;
}

std::optional<std::u32string> decode_utf8_strict(std::string_view text) {
    std::u32string out;
    for (const DecodedChar& c : decode_utf8(text, FileLoc{})) {
        if (!c.valid) return std::nullopt;
        out.push_back(c.code);
    }
    return out;
}

std::string utf8_encode(std::u32string_view text) {
    std::string s;
    for (char32_t c : text) s += utf8_encode(c);
    return s;
}

std::string describe_char(char32_t c) {
    if (c < 0x20 || c == 0x7F || (c >= 0x80 && c < 0xA0) || c == 0xFFFD)
        return fmt::format("U+{:04X}", static_cast<unsigned>(c));
    return "'" + utf8_encode(c) + "'";
}

}  // namespace yuz

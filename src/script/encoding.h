#pragma once
// The two spellings of a script (thesis 7.2): the thesis's ASCII, where lowercase letters are
// themselves and `C G I O U S` stand for ç ğ ı ö ü ş, or UTF-8 Turkish with Turkish case rules.

namespace yuz {

enum class ScriptEncoding { Utf8, Ascii };

inline const char* encoding_name(ScriptEncoding e) {
    return e == ScriptEncoding::Ascii ? "ascii" : "utf8";
}

}  // namespace yuz

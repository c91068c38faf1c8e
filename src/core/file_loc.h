#pragma once
// Where a token, key or value came from, so every message can name file, line and column.

#include <string>

namespace yuz {

struct FileLoc {
    std::string file;  // as the user gave it (or "<inline>" for text without a file)
    int line = 0;      // 1-based; 0 = the whole file
    int column = 0;    // 1-based, counted in characters (code points), not bytes; 0 = whole line

    // "file:line:column", dropping the parts that are unknown.
    std::string str() const;
};

}  // namespace yuz

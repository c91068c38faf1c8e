#pragma once
// Splits a script into tokens, reporting every malformed character or tag in `diags` and going
// on after each, so `yuz check` can list all of them.

#include <string_view>
#include <vector>

#include "core/error.h"
#include "script/encoding.h"
#include "script/token.h"

namespace yuz {

// `origin` is where the text's first character sits (file, line, column).
std::vector<Token> tokenize(std::string_view text, const FileLoc& origin, ScriptEncoding encoding,
                            Diagnostics& diags);

}  // namespace yuz

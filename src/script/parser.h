#pragma once
// Tokens -> checked events. Every tag's name, verb, parameter count, number syntax and range is
// checked here; each problem goes to `diags` with the line and column of the offending word.

#include <string_view>
#include <vector>

#include "core/error.h"
#include "script/encoding.h"
#include "script/script_events.h"
#include "script/token.h"

namespace yuz {

ParsedScript parse_tokens(const std::vector<Token>& tokens, Diagnostics& diags);

// tokenize + parse_tokens.
ParsedScript parse_script(std::string_view text, const FileLoc& origin, ScriptEncoding encoding,
                          Diagnostics& diags);

}  // namespace yuz

#pragma once
// Shared set-up for the timeline tests: the shipped database and scripts made into utterances.

#include <filesystem>
#include <string_view>

#include "database/database.h"
#include "script/parser.h"
#include "script/utterance.h"

namespace yuz::test {

inline const Database& shipped_database() {
    static const Database db = [] {
        Diagnostics d;
        return *load_database(std::filesystem::path(YUZ_SOURCE_DIR) / "data/database", d);
    }();
    return db;
}

inline Utterance utterance_of(std::string_view text, ScriptEncoding enc = ScriptEncoding::Utf8) {
    Diagnostics d;
    auto u = make_utterance(parse_script(text, {"s.txt", 1, 1}, enc, d), d);
    if (d.has_errors()) throw std::runtime_error(d.items()[0].str());
    return u;
}

inline double muscle(const FaceState& s, const std::string& name) {
    auto it = s.muscles.find(name);
    return it == s.muscles.end() ? 0.0 : it->second;
}

}  // namespace yuz::test

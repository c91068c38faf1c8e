#pragma once
// What every fuzz input must satisfy besides not crashing: each message names a place.

#include <cstdlib>

#include "core/error.h"

namespace yuz::fuzz {

inline void check_diagnostics(const Diagnostics& d) {
    for (const auto& item : d.items()) {
        if (item.message.empty()) std::abort();
        if (item.loc.line < 0 || item.loc.column < 0) std::abort();
        if (item.loc.column > 0 && item.loc.line == 0) std::abort();
        (void)item.str();
    }
}

}  // namespace yuz::fuzz

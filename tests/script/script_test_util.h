#pragma once
// Helpers shared by the script tests.

#include <string>
#include <vector>

#include "core/error.h"

namespace yuz::test {

inline std::vector<std::string> messages(const Diagnostics& d) {
    std::vector<std::string> out;
    for (const auto& item : d.items()) out.push_back(item.str());
    return out;
}

inline std::string joined(const Diagnostics& d) {
    std::string s;
    for (const auto& m : messages(d)) s += m + "\n";
    return s;
}

}  // namespace yuz::test

#pragma once
// Region tags of the mesh vertices and of the actions that move them (thesis 4.3.2, Table 4.1).

#include <cstdint>
#include <optional>
#include <string_view>

namespace yuz {

enum class RegionTag : std::uint8_t { Upper, Lower, Both, None, JawRot, EyeBlink };

// The actions of Table 4.1: a muscle carries one of the first three, the jaw and the blink
// are actions of their own.
enum class ActionTag : std::uint8_t { Upper, Lower, Both, JawRot, EyeBlink };

// Table 4.1: does an action with tag `action` move a vertex tagged `vertex`?
constexpr bool action_moves(ActionTag action, RegionTag vertex) {
    switch (action) {
        case ActionTag::Upper:
            return vertex == RegionTag::Upper || vertex == RegionTag::Both;
        case ActionTag::Lower:
            return vertex == RegionTag::Lower || vertex == RegionTag::Both;
        case ActionTag::Both:
            return vertex == RegionTag::Upper || vertex == RegionTag::Lower ||
                   vertex == RegionTag::Both;
        case ActionTag::JawRot:
            return vertex == RegionTag::Lower || vertex == RegionTag::Both ||
                   vertex == RegionTag::JawRot;
        case ActionTag::EyeBlink:
            return vertex == RegionTag::EyeBlink;
    }
    return false;
}

// "UPPER", "LOWER", "BOTH", "NONE", "JAW_ROT" (or "JAWROT"), "EYEBLINK".
std::optional<RegionTag> parse_region_tag(std::string_view text);
std::string_view region_tag_name(RegionTag tag);

}  // namespace yuz

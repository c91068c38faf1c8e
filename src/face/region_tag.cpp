#include "face/region_tag.h"

namespace yuz {

std::optional<RegionTag> parse_region_tag(std::string_view text) {
    if (text == "UPPER") return RegionTag::Upper;
    if (text == "LOWER") return RegionTag::Lower;
    if (text == "BOTH") return RegionTag::Both;
    if (text == "NONE") return RegionTag::None;
    // The thesis spells it both ways (Table 4.1 and 4.7).
    if (text == "JAW_ROT" || text == "JAWROT") return RegionTag::JawRot;
    if (text == "EYEBLINK") return RegionTag::EyeBlink;
    return std::nullopt;
}

std::string_view region_tag_name(RegionTag tag) {
    switch (tag) {
        case RegionTag::Upper:
            return "UPPER";
        case RegionTag::Lower:
            return "LOWER";
        case RegionTag::Both:
            return "BOTH";
        case RegionTag::None:
            return "NONE";
        case RegionTag::JawRot:
            return "JAW_ROT";
        case RegionTag::EyeBlink:
            return "EYEBLINK";
    }
    return "NONE";
}

}  // namespace yuz

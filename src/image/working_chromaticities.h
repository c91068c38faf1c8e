#pragma once
// Recognises a working space's primaries from what the config does to it, so a studio config
// that calls ACEScg "lin_ap1" or "ACES - ACEScg" still gets the right EXR chromaticities.
// Internal to the image module (includes OpenColorIO).

#include <OpenColorIO/OpenColorIO.h>

#include <optional>
#include <string>

#include "image/color_pipeline.h"

namespace yuz {

// The standard chromaticities of `space` if its transform to the config's aces_interchange
// role equals that of ACEScg, ACES2065-1 or linear Rec.709; empty otherwise (or without the role).
std::optional<Chromaticities> identify_chromaticities(
    const OCIO_NAMESPACE::ConstConfigRcPtr& config, const std::string& space);

}  // namespace yuz

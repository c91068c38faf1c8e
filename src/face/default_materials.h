#pragma once
// Materials a head gets for its parts when head.toml does not describe them (linear values
// after HEAD-NOTES: light skin, redder wet lips, ivory wet teeth, pink wet tongue, sclera,
// brown iris, black pupil).

#include <optional>
#include <string_view>

#include "face/posed_head.h"

namespace yuz {

// The part names yuz knows: skin, lips, nostril, eyebrow, inner_mouth, teeth, tongue,
// eye_sclera, iris, pupil, cornea.
std::optional<MaterialParams> default_material(std::string_view name);

}  // namespace yuz

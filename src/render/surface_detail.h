#pragma once
// Procedural skin detail, drawn in the rest space of the surface so it sticks to the skin as
// it moves: pores and fine relief as a bump on the shading normal, and mottling (uneven
// colour over patches a few millimetres across) as a tint of the albedo. Built from GLM's
// simplex noise; a pure function of the rest position, so every frame draws the same skin.

#include <glm/vec3.hpp>

#include "render/bsdf.h"

namespace yuz::render {

// The bent shading normal (unit, from the unit `ns`) at rest position `pref`.
glm::vec3 pore_normal(const Material& m, const glm::vec3& pref, const glm::vec3& ns);

// The albedo tint at rest position `pref`, each channel in [1 - mottle, 1 + mottle].
Color mottle_tint(const Material& m, const glm::vec3& pref);

// The lips' detail at rest position `pref` (render/bsdf.h's lip_* and mouth_* fields): the
// shading normal `ns` bent across fine furrows that run from the line between the lips to
// their border and fan toward the corners, and the albedo's tint (darker in the furrows,
// darker and redder toward the line between the lips and the corners, each channel in
// [1 - lip_lines - lip_shade, 1]), and the share of the clear coat left (the moisture lies in
// patches a few millimetres across: down to 1 - 2 lip_lines between them). All plain (ns, 1, 1)
// when lip_lines and lip_shade are 0.
struct LipDetail {
    glm::vec3 normal;
    Color tint{1.0f};
    float coat = 1;
};
LipDetail lip_detail(const Material& m, const glm::vec3& pref, const glm::vec3& ns);

// The albedo tint of an iris at `on_disc`: the point's place on the iris disc in units of
// its radius (length 0 at the centre, 1 at the limbus) in the disc's own frame, which turns
// with the gaze. Each channel within [1 - iris_pattern, 1 + iris_pattern].
Color iris_tint(const Material& m, const glm::vec2& on_disc);

// The albedo tint of the white of the eye at `on_disc` (as above, on the eyeball's disc, 1 at
// its equator): pinker away from the cornea, where the lids' corners show it, with fine red
// vessels there. Each channel within [1 - sclera_veins, 1 + sclera_veins].
Color sclera_tint(const Material& m, const glm::vec2& on_disc);

}  // namespace yuz::render

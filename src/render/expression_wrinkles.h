#pragma once
// Expression wrinkles: where the posed skin is squeezed against its rest shape, fine furrows
// run across the direction of the squeeze (raised brows line the forehead, a frown creases
// the brows' meeting), as the strain-driven wrinkle maps of film pipelines do. Drawn on the
// rest surface so the furrows stay on the same skin as they deepen, and a pure function of
// the rest position and the squeeze: none at rest, the same on every thread.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "render/bsdf.h"

namespace yuz::render {

struct WrinkleDetail {
    glm::vec3 normal;  // the bent shading normal (unit)
    Color tint{1.0f};  // the grooves' floors a little darker
};

// The head's furrow guide at a point (face/skin_attributes.h): the furrows follow the level
// sets of `value` (head units), with `weight`, where the skin is squeezed along `gradient`
// (its rest-surface gradient, per unit length).
struct FurrowGuide {
    float value = 0;
    glm::vec3 gradient{0.0f};
    float weight = 0;
};

// At rest position `pref` with compression tensor `compression` (face/skin_strain.h: c d d^T,
// interpolated) and the unit shading normal `ns`; the furrows `spacing_share` times the
// material's `wrinkle_spacing` apart (the head's map: finer where the skin is thin). Where the
// head has no guide, or the squeeze is not along its gradient, the furrows are straight lines
// of the rest space across the squeeze. Plain (ns, 1) when the material has no wrinkles or the
// skin is squeezed by under 2%.
WrinkleDetail wrinkle_detail(const Material& m, const glm::vec3& pref, const glm::mat3& compression,
                             const glm::vec3& ns, float spacing_share = 1.0f,
                             const FurrowGuide& guide = {});

}  // namespace yuz::render

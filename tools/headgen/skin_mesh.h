#pragma once
// The skin as the generator builds it: triangles, a part per triangle, and for every vertex
// where it came from (which the rig layout uses to tag it) and its mirror image.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace yuz::headgen {

// Caruncle: the pink mound in the eye's inner corner, between the lid margins. Ear: the
// auricle, skin of its own so the scalp's hair, which grows on the skin, leaves it bare.
enum class Part : std::uint8_t { Skin, Lips, Eyebrow, Nostril, InnerMouth, Caruncle, Ear };
const char* part_name(Part p);

enum class Origin : std::uint8_t {
    Face,     // outer skin ring around the mouth (ring >= 1) or the back of the head
    LipLine,  // on the line between the lips (duplicated: upper and lower copies)
    Mouth,    // inner mouth: lip inner surfaces, cheeks, palate, floor, throat
    Eye,      // ring around an eye opening (ring 0 is the inner edge of the lid margin)
};

struct VertexInfo {
    Origin origin = Origin::Face;
    int ring = 0;           // ring index within its construction
    double around = 0;      // angle around the mouth or the eye (radians); sin > 0: upper
    double depth = 0;       // Mouth: millimetres behind the lip line
    int eye_side = 0;       // Eye: +1 left, -1 right
    double lid_weight = 0;  // Eye: share of the lid's turn in a blink
};

struct SkinMesh {
    std::vector<glm::dvec3> positions;
    std::vector<VertexInfo> info;
    std::vector<std::uint32_t> mirror;  // index of each vertex's mirror image (x -> -x)
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<Part> parts;
};

}  // namespace yuz::headgen

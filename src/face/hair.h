#pragma once
// Hair grown on the skin: eyebrows and eyelashes as strands whose roots are bound to skin
// triangles, each strand's shape kept in its root triangle's frame. Grown once per head
// (face/groom.h, deterministic), then posed with the skin: a brow raised by Frontalis or a lid
// turned by a blink carries its hairs with it, at their own length.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "face/posed_head.h"

namespace yuz {

// [hair.eyebrows]: strands on the skin triangles of one material, laid along the brow (up at
// the inner end, out along the body, out and down at the tail). Lengths in head units.
struct EyebrowGroom {
    std::string region = "eyebrow";  // the skin material that grows them
    std::string material = "eyebrow_hair";
    int count = 1400;     // strands over both brows
    float length = 7.5f;  // of a strand in the middle of the brow
    float radius = 0.04f;
    std::uint32_t seed = 1;
};

// [hair.eyelashes]: strands along the upper and lower lid margins (the edges of the eye
// openings), curling away from the eye.
struct EyelashGroom {
    std::string material = "eyelash";
    int upper = 150, lower = 60;  // per eye
    float upper_length = 9.5f, lower_length = 5.5f;
    float radius = 0.045f;
    std::uint32_t seed = 2;
};

// [hair.scalp]: short hair over the skin above a hairline (face/groom_scalp.cpp), combed
// away from the crown.
struct ScalpGroom {
    std::string region = "skin";  // the skin material that grows it (above the hairline)
    std::string material = "scalp_hair";
    int count = 60000;
    float front_height = 78.0f;  // the hairline at the forehead, above the eyes' centre
    float length = 12.0f;
    float radius = 0.045f;
    std::uint32_t seed = 3;
};

struct HairGroom {
    std::optional<EyebrowGroom> eyebrows;
    std::optional<EyelashGroom> eyelashes;
    std::optional<ScalpGroom> scalp;
};

// One kind of hair bound to the skin.
struct HairBinding {
    std::string part;  // "eyebrows", "eyelashes"
    std::uint32_t material = 0;
    std::uint32_t points_per_strand = 0;
    std::vector<std::uint32_t> triangle;  // per strand: the skin triangle of its root
    std::vector<glm::vec3> barycentric;   // per strand: the root within that triangle
    // Per control point: its offset from the root along the triangle's frame (first edge,
    // normal x first edge, normal) and its radius.
    std::vector<glm::vec4> local;
};

// The strands at a pose of the skin they were grown on (same triangles, posed positions).
PosedCurves pose_hair(const HairBinding& hair, const std::vector<glm::vec3>& skin,
                      const std::vector<glm::uvec3>& triangles);

// The frame pose_hair places a strand in: unit first edge, normal x edge, unit normal.
struct TriangleFrame {
    glm::vec3 t, b, n;
};
TriangleFrame triangle_frame(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2);

}  // namespace yuz

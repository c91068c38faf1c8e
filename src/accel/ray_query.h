#pragma once
// A ray and what it hit, in the kernel's own terms: geometry IDs are the input's indices
// (meshes first, then sphere sets, then curve sets), so callers never see Embree's IDs.

#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

namespace yuz::accel {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, 1.0f};
    float tnear = 0.0f;
    float tfar = std::numeric_limits<float>::infinity();
    float time = 0.0f;  // 0..1 across the shutter
};

inline constexpr std::uint32_t kNoHit = 0xffffffffu;

enum class HitKind : std::uint8_t { None, Mesh, Sphere, Curve };

struct Hit {
    HitKind kind = HitKind::None;
    std::uint32_t index = kNoHit;  // mesh, sphere-set or curve-set index
    std::uint32_t primitive = 0;   // triangle, sphere or curve segment within it
    float t = 0.0f;
    float u = 0.0f, v = 0.0f;  // triangle barycentrics (of vertices 1 and 2); along a segment
    glm::vec3 ng{0.0f};        // curves only: the tube's geometric normal, not unit length
    bool hit() const { return kind != HitKind::None; }
};

}  // namespace yuz::accel

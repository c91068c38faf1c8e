#pragma once
// Growing a head's hair on its rest skin (the procedural groom): where the roots go, which
// way each strand points and curls, how long it is. Deterministic: the same head and groom
// give the same strands, bit for bit.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "face/hair.h"
#include "face/head.h"

namespace yuz {

// Every kind of hair the head's groom asks for, in head.groom order (eyebrows, eyelashes).
std::vector<HairBinding> grow_hair(const Head& head);

HairBinding grow_eyebrows(const Head& head, const EyebrowGroom& groom);
HairBinding grow_eyelashes(const Head& head, const EyelashGroom& groom);
HairBinding grow_scalp(const Head& head, const ScalpGroom& groom);

// Appends one strand, given in rest head space, rooted at `barycentric` in skin triangle
// `triangle`; points.size() must be the binding's points_per_strand.
void bind_strand(HairBinding& hair, const SkinMesh& skin, std::uint32_t triangle,
                 const glm::vec3& barycentric, const std::vector<glm::vec3>& points,
                 const std::vector<float>& radii);

// A small deterministic generator for the groom's choices (std's distributions differ
// between standard libraries; this does not).
class GroomRandom {
  public:
    explicit GroomRandom(std::uint64_t seed) : state_(seed) {}
    float uniform();  // [0, 1)
    float between(float lo, float hi) { return lo + (hi - lo) * uniform(); }

  private:
    std::uint64_t state_;
};

}  // namespace yuz

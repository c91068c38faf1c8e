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

// An empty binding of hair `part` in the head's material `material` (loaded with the head).
HairBinding new_binding(const Head& head, std::string part, const std::string& material,
                        std::uint32_t points_per_strand);

// Appends one strand, given in rest head space, rooted at `barycentric` in skin triangle
// `triangle`; points.size() must be the binding's points_per_strand.
void bind_strand(HairBinding& hair, const SkinMesh& skin, std::uint32_t triangle,
                 const glm::vec3& barycentric, const std::vector<glm::vec3>& points,
                 const std::vector<float>& radii);

// A root on the skin: its triangle, where in it, and the rest position and smooth normal there.
struct SkinPoint {
    std::uint32_t triangle = 0;
    glm::vec3 barycentric{0.0f}, position{0.0f}, normal{0.0f, 0.0f, 1.0f};
};

class GroomRandom;

// Skin triangles picked in proportion to their area, to scatter roots evenly over a region.
class AreaSampler {
  public:
    void add(const SkinMesh& skin, std::uint32_t triangle);
    bool empty() const { return triangles_.empty(); }
    // A point uniformly distributed over the added triangles; normals: the rest skin's smooth
    // vertex normals.
    SkinPoint sample(const SkinMesh& skin, const std::vector<glm::vec3>& normals,
                     GroomRandom& random) const;

  private:
    std::vector<std::uint32_t> triangles_;
    std::vector<float> cumulative_;  // area up to and including each triangle
};

// A short hair lying along the skin: `points` control points from the root along the unit
// tangent `along`, rising off the skin as length * lift * (u - fall * u^2) (it leaves at an
// angle of about atan(lift) and bends back toward the skin), its radius tapering from
// `radius` by the share `taper` at the tip.
void bind_lying_strand(HairBinding& hair, const SkinMesh& skin, const SkinPoint& root,
                       const glm::vec3& along, float length, float lift, float fall, float radius,
                       float taper, int points);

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

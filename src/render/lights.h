#pragma once
// The lights of a frame: rectangle and sphere area lights (one-sided rectangles), distant
// lights with an angular size (a cone of directions; a delta direction when the size is 0),
// and an environment (uniform colour or an importance-sampled lat-long image). All radiance
// values are linear working-space RGB.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/distribution.h"
#include "render/sampling.h"

namespace yuz::render {

enum class LightKind { Rect, Sphere, Distant, Environment };

// A lat-long image: u = 0.5 + atan2(x, -z) / (2 pi) (the centre column looks down -z),
// v = acos(y) / pi (top row +y), turned about +y by rotation.
class EnvironmentMap {
  public:
    EnvironmentMap(std::vector<float> rgb, int width, int height, float rotation_radians);
    static EnvironmentMap load(const std::filesystem::path& file, float rotation_radians);

    Color eval(const glm::vec3& dir) const;
    // Direction toward the environment with its radiance and solid-angle pdf.
    glm::vec3 sample(glm::vec2 u, float* pdf) const;
    float pdf(const glm::vec3& dir) const;

  private:
    glm::vec2 to_uv(const glm::vec3& dir) const;
    glm::vec3 from_uv(glm::vec2 uv) const;
    std::vector<float> rgb_;
    int width_, height_;
    float rotation_;
    Distribution2D distribution_;
};

struct LightSample {
    glm::vec3 wi{0.0f};  // toward the light
    Color radiance{0.0f};
    float pdf = 0;       // solid angle (1 for delta lights)
    float distance = 0;  // to the sampled point; infinity for distant and environment
    bool delta = false;
};

struct Light {
    LightKind kind = LightKind::Distant;
    std::string name;
    Color radiance{1.0f};  // emitted radiance (distant: per steradian of its cone)
    // rect: corner, edges; sphere: centre, radius
    glm::vec3 corner{0.0f}, edge_u{1, 0, 0}, edge_v{0, 1, 0}, normal{0, 0, 1};
    glm::vec3 center{0.0f};
    float radius = 1;
    glm::vec3 to_light{0, 0, 1};  // distant: unit direction toward the light
    float one_minus_cos = 0;      // distant: 1 - cos of the cone's half angle (0 = delta)
    std::shared_ptr<const EnvironmentMap> map;  // environment image (null = uniform)

    bool infinite() const { return kind == LightKind::Distant || kind == LightKind::Environment; }
    // A single direction (a distant light of no angular size): no ray can find it by chance.
    bool delta() const { return kind == LightKind::Distant && one_minus_cos <= 0; }

    // A direction from p toward the light, u uniform on the unit square. n is the shading
    // normal at p: a uniform environment is sampled over the hemisphere above it, cosine-weighted
    // (the light it sends below the surface is never needed; other lights ignore n).
    LightSample sample(const glm::vec3& p, const glm::vec3& n, glm::vec2 u) const;
    // Area lights: the nearest hit t of the ray (p, d) with the light, or nothing.
    std::optional<float> intersect(const glm::vec3& p, const glm::vec3& d) const;
    // Radiance arriving at p (normal n) along d (d toward the light) and the pdf sample()
    // would give it. For area lights the ray must have hit (see intersect); infinite lights
    // test the direction.
    Color radiance_toward(const glm::vec3& p, const glm::vec3& n, const glm::vec3& d,
                          float* pdf) const;
};

// Builds lights from the scene's descriptions (constructor helpers for callers and tests).
Light make_rect_light(const glm::vec3& center, const glm::vec3& u, const glm::vec3& v, Color L);
Light make_sphere_light(const glm::vec3& center, float radius, Color L);
// irradiance: at normal incidence; angle_degrees: angular diameter (0 = delta direction).
Light make_distant_light(const glm::vec3& travel_direction, float angle_degrees, Color irradiance);
Light make_environment_light(Color radiance, std::shared_ptr<const EnvironmentMap> map);

}  // namespace yuz::render

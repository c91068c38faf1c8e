#include "render/surface.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/glm.hpp>

#include "core/hash.h"
#include "render/expression_wrinkles.h"
#include "render/surface_detail.h"

namespace yuz::render {
namespace {

// Where time falls between motion steps: the lower step and the blend toward the next.
void step_of(float time, int steps, int* i, float* f) {
    if (steps <= 1) {
        *i = 0;
        *f = 0;
        return;
    }
    float x = std::clamp(time, 0.0f, 1.0f) * static_cast<float>(steps - 1);
    *i = std::min(static_cast<int>(x), steps - 2);
    *f = x - static_cast<float>(*i);
}

// Always inlined: six calls per hit, and a still frame returns the first step at once.
template <typename T>
[[gnu::always_inline]] inline T blend(const std::vector<std::vector<T>>& steps, int i, float f,
                                      std::size_t k) {
    const T& a = steps[static_cast<std::size_t>(i)][k];
    if (f == 0 || steps.size() == 1) return a;
    return a + f * (steps[static_cast<std::size_t>(i) + 1][k] - a);
}

float offset_for(const glm::vec3& p) {
    float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return 4e-5f * (1.0f + m);
}

// Hanika's shading point: p moved off each vertex's tangent plane (only when below it), the
// three candidates blended with the barycentrics.
glm::vec3 lift(const glm::vec3& p, const glm::vec3 v[3], const glm::vec3 n[3], const float b[3]) {
    glm::vec3 result = p;
    for (int k = 0; k < 3; ++k) {
        float below = std::min(0.0f, glm::dot(p - v[k], n[k]));
        result -= b[k] * below * n[k];
    }
    return result;
}

// Where p lies on sphere k's disc, in units of the disc's radius, in a frame about its axis
// that keeps the head's up direction up (so the pattern turns with the gaze, not the camera);
// nothing for a sphere without a disc.
std::optional<glm::vec2> on_disc(const FrameScene& scene, std::uint32_t k, int i, float f,
                                 const glm::vec3& p) {
    const glm::vec4 disc = blend(scene.spheres.discs, i, f, k);
    const glm::vec3 axis(disc);
    const float length = glm::length(axis);
    if (length <= 0 || disc.w <= 0) return std::nullopt;
    const glm::vec3 a = axis / length;
    const glm::vec3 centre(blend(scene.spheres.spheres, i, f, k));
    glm::vec3 right = glm::cross(glm::vec3(0, 1, 0), a);
    if (glm::dot(right, right) < 1e-8f) right = glm::vec3(1, 0, 0);
    right = glm::normalize(right);
    const glm::vec3 up = glm::cross(a, right);
    const glm::vec3 q = p - centre;
    return glm::vec2(glm::dot(q, right), glm::dot(q, up)) / disc.w;
}

// The head's furrow guide at barycentric `b` of triangle `tri`: its value and weight
// interpolated, its gradient the triangle's in rest space (the guide is linear across it, so
// the lines' phase is continuous from triangle to triangle).
FurrowGuide furrow_guide_at(const SceneMesh& mesh, const glm::uvec3& tri, const float b[3]) {
    const glm::vec2 g[3] = {mesh.furrow_guide[tri.x], mesh.furrow_guide[tri.y],
                            mesh.furrow_guide[tri.z]};
    FurrowGuide out;
    out.value = b[0] * g[0].x + b[1] * g[1].x + b[2] * g[2].x;
    out.weight = b[0] * g[0].y + b[1] * g[1].y + b[2] * g[2].y;
    const glm::vec3 e1 = mesh.reference[tri.y] - mesh.reference[tri.x];
    const glm::vec3 e2 = mesh.reference[tri.z] - mesh.reference[tri.x];
    const glm::vec3 n = glm::cross(e1, e2);
    const float area2 = glm::dot(n, n);
    // In the triangle's plane, the vector whose dot with each edge is the guide's change along it.
    if (area2 > 1e-12f)
        out.gradient = ((g[1].x - g[0].x) * glm::cross(e2, n) +
                        (g[2].x - g[0].x) * glm::cross(n, e1)) / area2;
    return out;
}

}  // namespace

SurfacePoint surface_point(const FrameScene& scene, const accel::Hit& hit, const accel::Ray& ray,
                           bool with_detail) {
    SurfacePoint sp;
    int i;
    float f;
    step_of(ray.time, scene.time_steps, &i, &f);
    if (hit.kind == accel::HitKind::Sphere) {
        glm::vec4 s = blend(scene.spheres.spheres, i, f, hit.primitive);
        glm::vec3 c(s);
        glm::vec3 q = ray.origin + hit.t * ray.direction;
        glm::vec3 n = glm::normalize(q - c);
        sp.p = c + s.w * n;
        sp.ng = sp.ns = glm::dot(n, ray.direction) > 0 ? -n : n;
        sp.lifted = sp.p;
        sp.material = scene.spheres.material[hit.primitive];
        sp.part = scene.spheres.part[hit.primitive];
        sp.offset = offset_for(sp.p);
        const Material& material = scene.materials[sp.material];
        if (with_detail && (material.iris_pattern > 0 || material.sclera_veins > 0) &&
            !scene.spheres.discs.empty()) {
            if (auto d = on_disc(scene, hit.primitive, i, f, sp.p))
                sp.tint = iris_tint(material, *d) * sclera_tint(material, *d);
        }
        return sp;
    }
    if (hit.kind == accel::HitKind::Curve) {
        // A hair: the tube's own normal from the kernel; the point where the ray met it.
        const SceneCurves& curves = scene.curves[hit.index];
        const std::uint32_t first = curves.segments[hit.primitive];
        const float r0 = blend(curves.points, i, f, first).w;
        const float r1 = blend(curves.points, i, f, first + 1).w;
        const float radius = r0 + hit.u * (r1 - r0);
        sp.p = ray.origin + hit.t * ray.direction;
        float len = glm::length(hit.ng);
        glm::vec3 n = len > 0 ? hit.ng / len : -ray.direction;
        sp.ng = sp.ns = glm::dot(n, ray.direction) > 0 ? -n : n;
        sp.lifted = sp.p;
        sp.material = curves.material;
        sp.part = curves.part;
        // A strand is a few hundredths of a millimetre thick: keep spawned rays off it by a
        // share of its radius, never by more than would put them through it.
        sp.offset = std::max(offset_for(sp.p), 0.05f * radius);
        // No two hairs are quite the same colour: each strand's pigment varies by up to 30%
        // either way and a little toward red, a function of the strand alone.
        const std::uint64_t h = hash_values(curves.part, first / curves.points_per_strand);
        const float shade = 0.7f + 0.6f * static_cast<float>(h >> 40) * 0x1.0p-24f;
        const float warm = 0.1f * static_cast<float>((h >> 16) & 0xffffu) / 65535.0f;
        sp.tint = Color(shade * (1.0f + warm), shade, shade * (1.0f - warm));
        return sp;
    }
    const SceneMesh& mesh = scene.meshes[hit.index];
    const glm::uvec3& tri = mesh.triangles[hit.primitive];
    int pi = mesh.rigid ? 0 : i;
    float pf = mesh.rigid ? 0.0f : f;
    glm::vec3 v[3], n[3] = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};  // n: smooth only
    bool smooth = !mesh.normals[0].empty();
    for (int k = 0; k < 3; ++k) {
        v[k] = blend(mesh.positions, pi, pf, tri[k]);
        if (smooth) n[k] = blend(mesh.normals, pi, pf, tri[k]);
    }
    if (mesh.rigid) {
        const glm::mat4& a = mesh.transforms[static_cast<std::size_t>(i)];
        // Embree blends instance matrices linearly between steps; do the same.
        glm::mat4 m = mesh.transforms.size() > 1 && f > 0
                          ? a + f * (mesh.transforms[static_cast<std::size_t>(i) + 1] - a)
                          : a;
        glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m)));
        for (int k = 0; k < 3; ++k) {
            v[k] = glm::vec3(m * glm::vec4(v[k], 1.0f));
            if (smooth) n[k] = normal_matrix * n[k];
        }
    }
    const float b[3] = {1.0f - hit.u - hit.v, hit.u, hit.v};
    sp.p = b[0] * v[0] + b[1] * v[1] + b[2] * v[2];
    glm::vec3 ng = glm::cross(v[1] - v[0], v[2] - v[0]);
    float len = glm::length(ng);
    ng = len > 0 ? ng / len : -ray.direction;
    bool back = glm::dot(ng, ray.direction) > 0;
    sp.ng = back ? -ng : ng;
    sp.back = back;
    if (smooth) {
        for (glm::vec3& nk : n) nk = glm::normalize(nk) * (back ? -1.0f : 1.0f);
        glm::vec3 ns = b[0] * n[0] + b[1] * n[1] + b[2] * n[2];
        float ls = glm::length(ns);
        sp.ns = ls > 0 ? ns / ls : sp.ng;
        if (glm::dot(sp.ns, sp.ng) <= 0) sp.ns = sp.ng;
        sp.lifted = lift(sp.p, v, n, b);
    } else {
        sp.ns = sp.ng;
        sp.lifted = sp.p;
    }
    sp.material = mesh.triangle_material[hit.primitive];
    sp.part = mesh.part;
    sp.offset = offset_for(sp.p);
    const Material& material = scene.materials[sp.material];
    // The complexion: smooth across the triangle, under the mottle's small-scale irregularity.
    // Only the albedo is scaled (the Bsdf keeps it at most 1), never the specular.
    if (with_detail && !mesh.tint.empty()) {
        sp.tint = b[0] * mesh.tint[tri.x] + b[1] * mesh.tint[tri.y] + b[2] * mesh.tint[tri.z];
    }
    const bool lips = material.lip_lines > 0 || material.lip_shade > 0;
    const bool wrinkles = material.wrinkles > 0 && !mesh.compression.empty();
    if (with_detail && !mesh.reference.empty() &&
        (material.pores > 0 || material.mottle > 0 || lips || wrinkles)) {
        const glm::vec3 pref = b[0] * mesh.reference[tri.x] + b[1] * mesh.reference[tri.y] +
                               b[2] * mesh.reference[tri.z];
        sp.tint *= mottle_tint(material, pref);
        glm::vec3 bent = smooth ? pore_normal(material, pref, sp.ns) : sp.ns;
        if (wrinkles && smooth) {
            const glm::mat3 squeeze = b[0] * blend(mesh.compression, pi, pf, tri.x) +
                                      b[1] * blend(mesh.compression, pi, pf, tri.y) +
                                      b[2] * blend(mesh.compression, pi, pf, tri.z);
            const float spacing = mesh.wrinkle_spacing.empty()
                                      ? 1.0f
                                      : b[0] * mesh.wrinkle_spacing[tri.x] +
                                            b[1] * mesh.wrinkle_spacing[tri.y] +
                                            b[2] * mesh.wrinkle_spacing[tri.z];
            const WrinkleDetail wrinkle = wrinkle_detail(
                material, pref, squeeze, bent, spacing,
                mesh.furrow_guide.empty() ? FurrowGuide{} : furrow_guide_at(mesh, tri, b));
            sp.tint *= wrinkle.tint;
            bent = wrinkle.normal;
        }
        if (lips) {
            const LipDetail lip = lip_detail(material, pref, bent);
            sp.tint *= lip.tint;
            sp.coat = lip.coat;
            bent = lip.normal;
        }
        // Never bent past the true surface: the lift and the side tests rely on it.
        if (smooth && glm::dot(bent, sp.ng) > 0.05f) sp.ns = bent;
    }
    return sp;
}

accel::Ray spawn_ray(const SurfacePoint& sp, const glm::vec3& dir, float time) {
    accel::Ray r;
    bool front = glm::dot(dir, sp.ng) > 0;
    r.origin = front ? sp.lifted + sp.offset * sp.ng : sp.p - sp.offset * sp.ng;
    r.direction = dir;
    r.time = time;
    return r;
}

accel::Ray spawn_shadow_ray(const SurfacePoint& sp, const glm::vec3& dir, float distance,
                            float time) {
    accel::Ray r = spawn_ray(sp, dir, time);
    if (std::isfinite(distance)) {
        glm::vec3 target = sp.lifted + distance * dir;
        r.tfar = std::max(0.0f, glm::distance(r.origin, target) * (1.0f - 1e-4f) - sp.offset);
    }
    return r;
}

}  // namespace yuz::render

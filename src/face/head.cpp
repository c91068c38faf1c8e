#include "face/head.h"

#include <fmt/core.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "face/groom.h"

namespace yuz {

std::optional<std::uint32_t> Head::material_index(const std::string& wanted) const {
    for (std::size_t i = 0; i < materials.size(); ++i)
        if (materials[i].name == wanted) return static_cast<std::uint32_t>(i);
    return std::nullopt;
}

std::optional<std::size_t> Head::muscle_index(const std::string& wanted) const {
    for (std::size_t i = 0; i < muscles.size(); ++i)
        if (muscles[i].name == wanted) return i;
    return std::nullopt;
}

namespace {

// How far over an eyeball's surface skin that is held off it lies at rest (head units, for
// heads in mm: the lids are a few millimetres thick, and a margin may rest on the cornea's
// bulge): fully held up to kEyeShellHeld, less and less to kEyeShellDepth, so the hold ends
// without a step (ended at once, it drew a line under a raised lower lid).
constexpr float kEyeShellHeld = 2.0f, kEyeShellDepth = 6.0f;

float eye_shell_hold(float over_the_eyeball) {
    return 1.0f - glm::smoothstep(kEyeShellHeld, kEyeShellDepth, over_the_eyeball);
}

}  // namespace

void prepare_head(Head& head) {
    const SkinMesh& skin = head.skin;
    const std::size_t n = skin.positions.size();
    if (skin.tags.size() != n || skin.jaw_weights.size() != n || skin.lid.size() != n ||
        skin.lid_weights.size() != n || skin.triangle_material.size() != skin.triangles.size() ||
        (!skin.complexion.empty() && skin.complexion.size() != n))
        throw std::logic_error("prepare_head: skin attributes do not match the mesh");
    for (const auto& t : skin.triangles)
        for (int k = 0; k < 3; ++k)
            if (t[k] >= n) throw std::logic_error("prepare_head: triangle index out of range");

    // Each muscle's nodes: those its tag may move (Table 4.1) that it does move at rest.
    head.influences.assign(head.muscles.size(), {});
    for (std::size_t m = 0; m < head.muscles.size(); ++m) {
        const Muscle& muscle = head.muscles[m];
        auto& influence = head.influences[m];
        for (std::size_t v = 0; v < n; ++v) {
            if (!action_moves(muscle.tag, skin.tags[v])) continue;
            const glm::vec3 d = muscle_displacement(muscle, skin.positions[v]);
            if (d == glm::vec3(0.0f)) continue;
            influence.vertices.push_back(static_cast<std::uint32_t>(v));
            influence.displacements.push_back(d);
        }
    }
    head.jaw_vertices.clear();
    head.lid_vertices.clear();
    for (std::size_t v = 0; v < n; ++v) {
        if (head.jaw && skin.jaw_weights[v] > 0 && action_moves(ActionTag::JawRot, skin.tags[v]))
            head.jaw_vertices.push_back(static_cast<std::uint32_t>(v));
        if (skin.lid[v] >= 0 && skin.lid_weights[v] > 0 &&
            action_moves(ActionTag::EyeBlink, skin.tags[v]))
            head.lid_vertices.push_back(static_cast<std::uint32_t>(v));
    }
    std::vector<bool> moved(n, false);
    for (const auto& influence : head.influences)
        for (std::uint32_t v : influence.vertices) moved[v] = true;
    head.eye_shell.clear();
    for (std::size_t e = 0; e < head.eyes.size(); ++e) {
        const Eye& eye = head.eyes[e];
        for (std::size_t v = 0; v < n; ++v) {
            const float r = glm::length(skin.positions[v] - eye.center);
            if (moved[v] && r >= eye.eyeball_radius && r <= eye.eyeball_radius + kEyeShellDepth)
                head.eye_shell.push_back({static_cast<std::uint32_t>(v),
                                          static_cast<std::uint32_t>(e), r,
                                          eye_shell_hold(r - eye.eyeball_radius)});
        }
    }
    head.rest_teeth = head.teeth ? build_teeth(*head.teeth) : TeethMeshes{};
    head.hair = grow_hair(head);
}

}  // namespace yuz

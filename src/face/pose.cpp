#include "face/pose.h"

#include <algorithm>

#include <fmt/core.h>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "face/eye_spheres.h"
#include "face/mesh_normals.h"
#include "face/skin_strain.h"
#include "face/tongue.h"

namespace yuz {

namespace {

glm::mat4 rotation_about(const glm::vec3& pivot, const glm::vec3& axis, float degrees) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), pivot);
    m = glm::rotate(m, glm::radians(degrees), axis);
    return glm::translate(m, -pivot);
}

// p turned about the line (pivot, unit axis) by `radians` (Rodrigues).
glm::vec3 turn(const glm::vec3& p, const glm::vec3& pivot, const glm::vec3& axis, float radians) {
    const glm::vec3 r = p - pivot;
    const float c = std::cos(radians), s = std::sin(radians);
    return pivot + r * c + glm::cross(axis, r) * s + axis * glm::dot(axis, r) * (1 - c);
}

std::uint32_t material_or_zero(const Head& head, const char* name) {
    return head.material_index(name).value_or(0);
}

// Values per skin vertex (float or glm::vec2) carried to the posed face's vertices: refined
// with it when the face is subdivided (the refiner takes vec3s, so they travel packed in one).
template <typename Value>
std::vector<Value> on_face(const std::vector<Value>& values, const HeadRefinement* refinement) {
    if (!refinement || !refinement->face) return values;
    std::vector<glm::vec3> packed(values.size());
    for (std::size_t v = 0; v < values.size(); ++v) {
        if constexpr (std::is_same_v<Value, float>)
            packed[v] = glm::vec3(values[v], 0.0f, 0.0f);
        else
            packed[v] = glm::vec3(values[v], 0.0f);
    }
    packed = refinement->face->refine(packed);
    std::vector<Value> out(packed.size());
    for (std::size_t v = 0; v < packed.size(); ++v) {
        if constexpr (std::is_same_v<Value, float>)
            out[v] = packed[v].x;
        else
            out[v] = Value(packed[v]);
    }
    return out;
}

TongueMesh tongue_in_head(const TongueRig& rig, const TongueShape& shape) {
    TongueMesh mesh = build_tongue(shape);
    for (auto& p : mesh.positions) p = rig.origin + rig.scale * p;
    return mesh;
}

}  // namespace

HeadRefinement make_refinement(const Head& head, int levels) {
    HeadRefinement r;
    r.levels = levels;
    if (levels <= 0) return r;
    r.face = std::make_unique<LoopRefiner>(head.skin.positions.size(), head.skin.triangles,
                                           head.skin.triangle_material, levels);
    if (head.tongue) {
        const TongueMesh t = build_tongue(head.tongue->rest);
        r.tongue = std::make_unique<LoopRefiner>(t.positions.size(), t.triangles,
                                                 std::vector<std::uint32_t>(), levels);
    }
    return r;
}

std::vector<std::string> unknown_muscles(const Head& head, const FaceState& state) {
    std::vector<std::string> unknown;
    for (const auto& [name, value] : state.muscles)
        if (!head.muscle_index(name)) unknown.push_back(name);
    return unknown;
}

std::vector<float> resolve_contractions(const Head& head, const FaceState& state,
                                        bool lenient_muscles) {
    std::vector<float> k(head.muscles.size(), 0.0f);
    for (const auto& [name, value] : state.muscles) {
        const auto i = head.muscle_index(name);
        if (!i) {
            if (lenient_muscles) continue;
            throw InputError(fmt::format("head `{}` has no muscle `{}`", head.name, name));
        }
        const Muscle& muscle = head.muscles[*i];
        k[*i] = std::clamp(static_cast<float>(value), -muscle.clamp, muscle.clamp);
        if (muscle.yields_to_blink) {
            const double blink =
                *muscle.yields_to_blink == Side::Left ? state.blink_left : state.blink_right;
            k[*i] *= 1.0f - static_cast<float>(std::clamp(blink, 0.0, 1.0));
        }
    }
    return k;
}

float applied_jaw_degrees(const Head& head, const FaceState& state) {
    if (!head.jaw) return 0;
    return std::clamp(static_cast<float>(state.jaw_degrees), 0.0f, head.jaw->max_degrees);
}

PosedHead pose(const Head& head, const FaceState& state, const PoseOptions& options) {
    PosedHead out;
    out.materials = head.materials;
    const std::vector<float> k = resolve_contractions(head, state, options.lenient_muscles);

    HeadRefinement local;
    const HeadRefinement* refinement = options.refinement;
    if (options.refine > 0 && (!refinement || refinement->levels != options.refine)) {
        local = make_refinement(head, options.refine);
        refinement = &local;
    }
    if (options.refine <= 0) refinement = nullptr;

    // The skin: muscles, then the jaw, then the lids.
    std::vector<glm::vec3> skin = head.skin.positions;
    for (std::size_t m = 0; m < head.muscles.size(); ++m) {
        if (k[m] == 0) continue;
        const auto& influence = head.influences[m];
        for (std::size_t i = 0; i < influence.vertices.size(); ++i)
            skin[influence.vertices[i]] += k[m] * influence.displacements[i];
    }
    // The lids ride on the eyeball: a muscle's pull slides them over it, never into it (skin
    // resting farther off it is held less, Head::eye_shell).
    for (const Head::EyeShellVertex& s : head.eye_shell) {
        const Eye& eye = head.eyes[s.eye];
        const glm::vec3 d = skin[s.vertex] - eye.center;
        const float r = glm::length(d);
        if (!(r < s.rest_distance && r > 0)) continue;
        const float held = std::max(r + s.hold * (s.rest_distance - r), eye.eyeball_radius);
        skin[s.vertex] = eye.center + d * (held / r);
    }
    const float jaw = applied_jaw_degrees(head, state);
    if (jaw != 0) {
        const float radians = glm::radians(jaw);
        for (std::uint32_t v : head.jaw_vertices)
            skin[v] =
                turn(skin[v], head.jaw->pivot, head.jaw->axis, radians * head.skin.jaw_weights[v]);
    }
    std::vector<float> lid_radians(head.eyelids.size());
    for (std::size_t l = 0; l < head.eyelids.size(); ++l) {
        const Eyelid& lid = head.eyelids[l];
        const double blink = lid.side == Side::Left ? state.blink_left : state.blink_right;
        lid_radians[l] =
            glm::radians(lid.closed_degrees * static_cast<float>(std::clamp(blink, 0.0, 1.0)));
    }
    for (std::uint32_t v : head.lid_vertices) {
        const auto l = static_cast<std::size_t>(head.skin.lid[v]);
        if (lid_radians[l] == 0) continue;
        // About the eye's centre: the lid slides over the eyeball at its own distance from it.
        skin[v] = turn(skin[v], head.eyelids[l].pivot, head.eyelids[l].axis,
                       lid_radians[l] * head.skin.lid_weights[v]);
    }

    // Hair rides on the skin it grows on (the control mesh, before any refinement).
    for (const HairBinding& hair : head.hair)
        out.curves.push_back(pose_hair(hair, skin, head.skin.triangles));

    PosedMesh face;
    face.part = "face";
    if (refinement && refinement->face) {
        face.positions = refinement->face->refine(skin);
        face.reference = refinement->face->refine(head.skin.positions);
        // The stencils' weights are positive and sum to 1: the refined tint stays as smooth
        // and within the same range as the control mesh's.
        if (!head.skin.complexion.empty())
            face.tint = refinement->face->refine(head.skin.complexion);
        face.triangles = refinement->face->triangles();
        face.triangle_material = refinement->face->triangle_material();
    } else {
        face.reference = head.skin.positions;
        face.tint = head.skin.complexion;
        face.positions = std::move(skin);
        face.triangles = head.skin.triangles;
        face.triangle_material = head.skin.triangle_material;
    }
    face.normals = smooth_normals(face.positions, face.triangles);
    // The squeeze only draws expression wrinkles, so a head whose materials draw none (the
    // classic face, most test heads) is not measured: it was most of their posing time.
    const bool wrinkles = std::any_of(head.materials.begin(), head.materials.end(),
                                      [](const MaterialParams& m) { return m.wrinkles > 0; });
    if (wrinkles)
        face.compression = compression_tensors(face.reference, face.positions, face.triangles);
    // The head's wrinkle map scales the squeeze that draws furrows: where skin bunches without
    // creasing (the cheeks in a smile, the jaw's sides as the mouth opens) it draws none.
    if (wrinkles && !head.skin.wrinkle.empty()) {
        const std::vector<float> map = on_face(head.skin.wrinkle, refinement);
        for (std::size_t v = 0; v < face.compression.size(); ++v) face.compression[v] *= map[v];
    }
    if (wrinkles && !head.skin.wrinkle_spacing.empty())
        face.wrinkle_spacing = on_face(head.skin.wrinkle_spacing, refinement);
    if (wrinkles && !head.skin.furrow_guide.empty())
        face.furrow_guide = on_face(head.skin.furrow_guide, refinement);
    out.meshes.push_back(std::move(face));

    const glm::mat4 jaw_transform =
        head.jaw ? rotation_about(head.jaw->pivot, head.jaw->axis, jaw) : glm::mat4(1.0f);
    if (head.teeth) {
        const std::uint32_t teeth_material = material_or_zero(head, "teeth");
        // The gums are drawn with the head's `gums` material, else its inner mouth's.
        const std::uint32_t gum_material = head.material_index("gums").value_or(
            head.material_index("inner_mouth").value_or(teeth_material));
        const auto add_row = [&](const char* part, const TeethRow& row, const TeethRow& gum,
                                 bool lower) {
            PosedMesh mesh;
            mesh.part = part;
            mesh.positions = row.positions;
            mesh.triangles = row.triangles;
            mesh.triangle_material.assign(mesh.triangles.size(), teeth_material);
            // A row's gum is part of its mesh, so it moves with it.
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            mesh.positions.insert(mesh.positions.end(), gum.positions.begin(), gum.positions.end());
            for (const auto& t : gum.triangles) mesh.triangles.push_back(t + glm::uvec3(base));
            mesh.triangle_material.resize(mesh.triangles.size(), gum_material);
            mesh.normals = smooth_normals(mesh.positions, mesh.triangles);
            mesh.rigid = true;
            mesh.transform = lower ? jaw_transform : glm::mat4(1.0f);
            out.meshes.push_back(std::move(mesh));
        };
        add_row("teeth_upper", head.rest_teeth.upper, head.rest_teeth.upper_gum, false);
        add_row("teeth_lower", head.rest_teeth.lower, head.rest_teeth.lower_gum, true);
    }
    if (head.tongue) {
        const TongueMesh tongue =
            tongue_in_head(*head.tongue, state.tongue.value_or(head.tongue->rest));
        PosedMesh mesh;
        mesh.part = "tongue";
        if (refinement && refinement->tongue) {
            mesh.positions = refinement->tongue->refine(tongue.positions);
            mesh.triangles = refinement->tongue->triangles();
        } else {
            mesh.positions = tongue.positions;
            mesh.triangles = tongue.triangles;
        }
        mesh.normals = smooth_normals(mesh.positions, mesh.triangles);
        mesh.triangle_material.assign(mesh.triangles.size(), material_or_zero(head, "tongue"));
        mesh.transform = jaw_transform;  // the tongue rides on the lower jaw
        out.meshes.push_back(std::move(mesh));
    }

    for (const Eye& eye : head.eyes) {
        const float yaw =
            std::clamp(static_cast<float>(state.gaze_yaw_degrees), -eye.yaw_limit, eye.yaw_limit);
        const float pitch =
            std::clamp(static_cast<float>(state.gaze_pitch_degrees), -eye.down_limit, eye.up_limit);
        const float iris = state.iris_diameter_mm
                               ? static_cast<float>(*state.iris_diameter_mm) * head.units_per_mm
                               : eye.iris_diameter;
        const float pupil = state.pupil_diameter_mm
                                ? static_cast<float>(*state.pupil_diameter_mm) * head.units_per_mm
                                : eye.pupil_diameter;
        // The iris faces along the optical axis, turned temporally from the line of sight by
        // angle kappa (+x is the left eye's temporal side).
        const float kappa = eye.side == Side::Left ? eye.kappa_degrees : -eye.kappa_degrees;
        const EyeSpheres s = eye_spheres(eye.center, eye.eyeball_radius, iris, pupil,
                                         gaze_direction(yaw + kappa, pitch));
        const std::string side = eye.side == Side::Left ? "eye_left_" : "eye_right_";
        out.spheres.push_back({side + "eyeball", s.eyeball.center, s.eyeball.radius,
                               material_or_zero(head, "eye_sclera"), s.gaze, s.eyeball.radius});
        out.spheres.push_back({side + "iris", s.iris.center, s.iris.radius,
                               material_or_zero(head, "iris"), s.gaze, 0.5f * iris});
        out.spheres.push_back(
            {side + "pupil", s.pupil.center, s.pupil.radius, material_or_zero(head, "pupil")});
    }
    return out;
}

}  // namespace yuz

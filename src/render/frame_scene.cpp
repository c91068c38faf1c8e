#include "render/frame_scene.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <glm/glm.hpp>

#include "core/error.h"

namespace yuz::render {
namespace {

glm::vec3 to_vec(const Vec3d& v) {
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

std::uint32_t part_index(std::vector<std::string>& parts, const std::string& name) {
    auto it = std::find(parts.begin(), parts.end(), name);
    if (it != parts.end()) return static_cast<std::uint32_t>(it - parts.begin());
    parts.push_back(name);
    return static_cast<std::uint32_t>(parts.size() - 1);
}

Material to_material(const MaterialParams& p) {
    Material m;
    m.name = p.name;
    m.albedo = p.albedo;
    m.specular = p.specular;
    m.roughness = p.roughness;
    m.clearcoat = p.clearcoat;
    m.clearcoat_roughness = p.clearcoat_roughness;
    m.wrap = p.wrap;
    m.pores = p.pores;
    m.pore_size = p.pore_size;
    m.mottle = p.mottle;
    m.wrinkles = p.wrinkles;
    m.wrinkle_spacing = p.wrinkle_spacing;
    m.lip_lines = p.lip_lines;
    m.lip_line_spacing = p.lip_line_spacing;
    m.lip_shade = p.lip_shade;
    m.mouth_centre = p.mouth_centre;
    m.mouth_half_width = p.mouth_half_width;
    m.iris_pattern = p.iris_pattern;
    m.sclera_veins = p.sclera_veins;
    m.subsurface = p.subsurface_radius;
    return m;
}

void check_same_topology(const PosedHead& a, const PosedHead& b) {
    bool same = a.meshes.size() == b.meshes.size() && a.spheres.size() == b.spheres.size() &&
                a.materials.size() == b.materials.size();
    for (std::size_t i = 0; same && i < a.meshes.size(); ++i) {
        same = a.meshes[i].positions.size() == b.meshes[i].positions.size() &&
               a.meshes[i].triangles.size() == b.meshes[i].triangles.size() &&
               a.meshes[i].rigid == b.meshes[i].rigid;
    }
    same = same && a.curves.size() == b.curves.size();
    for (std::size_t i = 0; same && i < a.curves.size(); ++i) {
        same = a.curves[i].points.size() == b.curves[i].points.size() &&
               a.curves[i].points_per_strand == b.curves[i].points_per_strand;
    }
    if (!same) throw std::invalid_argument("render: motion-step poses differ in topology");
}

void apply_overrides(FrameScene& scene, const std::vector<MaterialOverride>& overrides) {
    for (const MaterialOverride& o : overrides) {
        // A material name, or else a part name (then every material that part uses).
        std::set<std::uint32_t> targets;
        for (std::size_t i = 0; i < scene.materials.size(); ++i) {
            if (scene.materials[i].name == o.part) targets.insert(static_cast<std::uint32_t>(i));
        }
        if (targets.empty()) {
            for (const SceneMesh& m : scene.meshes) {
                if (scene.parts[m.part] != o.part) continue;
                targets.insert(m.triangle_material.begin(), m.triangle_material.end());
            }
            for (std::size_t s = 0; s < scene.spheres.part.size(); ++s) {
                if (scene.parts[scene.spheres.part[s]] == o.part) {
                    targets.insert(scene.spheres.material[s]);
                }
            }
            for (const SceneCurves& c : scene.curves) {
                if (scene.parts[c.part] == o.part) targets.insert(c.material);
            }
        }
        if (targets.empty()) {
            throw InputError(o.loc, fmt::format("no head part or material named '{}'", o.part));
        }
        for (std::uint32_t t : targets) {
            Material& m = scene.materials[t];
            if (o.albedo) m.albedo = to_vec(*o.albedo);
            if (o.roughness) m.roughness = static_cast<float>(*o.roughness);
            if (o.specular) m.specular = static_cast<float>(*o.specular);
        }
    }
}

// The strands of curve set c at every step, cut into segments that join within a strand.
SceneCurves scene_curves(std::span<const PosedHead> poses, std::size_t c, const FrameScene& scene) {
    const PosedCurves& src = poses[0].curves[c];
    const std::uint32_t n = src.points_per_strand;
    if (n < 2 || src.points.size() % n != 0) {
        throw std::invalid_argument("render: hair '" + src.part + "' has broken strands");
    }
    if (src.material >= scene.materials.size()) {
        throw std::invalid_argument("render: hair '" + src.part + "' names a missing material");
    }
    SceneCurves curves;
    curves.material = src.material;
    curves.points_per_strand = n;
    for (const PosedHead& pose : poses) curves.points.push_back(pose.curves[c].points);
    const auto strands = static_cast<std::uint32_t>(src.points.size() / n);
    for (std::uint32_t s = 0; s < strands; ++s) {
        for (std::uint32_t k = 0; k + 1 < n; ++k) {
            curves.segments.push_back(s * n + k);
            std::uint8_t flags = 0;
            if (k > 0) flags |= 1u;      // RTC_CURVE_FLAG_NEIGHBOR_LEFT
            if (k + 2 < n) flags |= 2u;  // RTC_CURVE_FLAG_NEIGHBOR_RIGHT
            curves.flags.push_back(flags);
        }
    }
    return curves;
}

}  // namespace

std::shared_ptr<const EnvironmentMap> EnvironmentCache::get(const std::filesystem::path& file,
                                                            float rotation_radians) {
    auto key = std::make_pair(file.string(), rotation_radians);
    auto it = maps_.find(key);
    if (it != maps_.end()) return it->second;
    auto map = std::make_shared<const EnvironmentMap>(EnvironmentMap::load(file, rotation_radians));
    maps_.emplace(key, map);
    return map;
}

std::vector<Light> make_lights(const std::vector<LightDesc>& descs,
                               EnvironmentCache& environments) {
    std::vector<Light> lights;
    for (const LightDesc& d : descs) {
        Color L = to_vec(d.color) * static_cast<float>(d.intensity);
        auto make = [&]() -> Light {
            switch (d.type) {
                case LightType::Rect:
                    return make_rect_light(to_vec(d.position), to_vec(d.u), to_vec(d.v), L);
                case LightType::Sphere:
                    return make_sphere_light(to_vec(d.position), static_cast<float>(d.radius), L);
                case LightType::Distant:
                    return make_distant_light(to_vec(d.direction),
                                              static_cast<float>(d.angle_degrees), L);
                case LightType::Environment:
                    break;
            }
            float rotation = static_cast<float>(d.rotation_degrees) * kPi / 180.0f;
            return make_environment_light(
                L, d.image.empty() ? nullptr : environments.get(d.image, rotation));
        };
        Light l = make();
        l.name = d.name;
        lights.push_back(std::move(l));
    }
    return lights;
}

FrameScene make_frame_scene(std::span<const PosedHead> poses, const SceneDesc& desc,
                            EnvironmentCache& environments) {
    if (poses.empty()) throw std::invalid_argument("render: no pose for the frame");
    for (const PosedHead& p : poses) check_same_topology(poses[0], p);
    FrameScene scene;
    scene.time_steps = static_cast<int>(poses.size());
    const PosedHead& first = poses[0];
    for (const MaterialParams& m : first.materials) scene.materials.push_back(to_material(m));

    for (std::size_t i = 0; i < first.meshes.size(); ++i) {
        const PosedMesh& src = first.meshes[i];
        SceneMesh mesh;
        mesh.part = part_index(scene.parts, src.part);
        mesh.rigid = src.rigid;
        mesh.triangles = src.triangles;
        mesh.triangle_material = src.triangle_material;
        if (mesh.triangle_material.size() != mesh.triangles.size()) {
            throw std::invalid_argument("render: mesh '" + src.part +
                                        "' has no material for every triangle");
        }
        for (std::uint32_t m : mesh.triangle_material) {
            if (m >= scene.materials.size()) {
                throw std::invalid_argument("render: mesh '" + src.part +
                                            "' names a missing material");
            }
        }
        for (const PosedHead& pose : poses) {
            const PosedMesh& step = pose.meshes[i];
            if (src.rigid) {
                mesh.transforms.push_back(step.transform);
            } else {
                // Deforming meshes are traced in head space: bake the transform in.
                std::vector<glm::vec3> p(step.positions.size()), n(step.normals.size());
                glm::mat3 linear(step.transform);
                glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
                glm::vec3 offset(step.transform[3]);
                for (std::size_t v = 0; v < p.size(); ++v)
                    p[v] = linear * step.positions[v] + offset;
                for (std::size_t v = 0; v < n.size(); ++v) {
                    n[v] = glm::normalize(normal_matrix * step.normals[v]);
                }
                mesh.positions.push_back(std::move(p));
                mesh.normals.push_back(std::move(n));
            }
        }
        if (src.rigid) {
            mesh.positions.push_back(src.positions);
            mesh.normals.push_back(src.normals);
        }
        if (!src.reference.empty()) {
            if (src.reference.size() != src.positions.size()) {
                throw std::invalid_argument("render: mesh '" + src.part +
                                            "' has no rest position for every vertex");
            }
            mesh.reference = src.reference;
        }
        if (!src.compression.empty()) {
            for (const PosedHead& pose : poses) {
                if (pose.meshes[i].compression.size() != src.positions.size()) {
                    throw std::invalid_argument("render: mesh '" + src.part +
                                                "' has no compression for every vertex");
                }
                mesh.compression.push_back(pose.meshes[i].compression);
            }
        }
        if (!src.wrinkle_spacing.empty()) {
            if (src.wrinkle_spacing.size() != src.positions.size()) {
                throw std::invalid_argument("render: mesh '" + src.part +
                                            "' has no wrinkle spacing for every vertex");
            }
            mesh.wrinkle_spacing = src.wrinkle_spacing;
        }
        if (!src.furrow_guide.empty()) {
            if (src.furrow_guide.size() != src.positions.size()) {
                throw std::invalid_argument("render: mesh '" + src.part +
                                            "' has no furrow guide for every vertex");
            }
            mesh.furrow_guide = src.furrow_guide;
        }
        if (!src.tint.empty()) {
            if (src.tint.size() != src.positions.size()) {
                throw std::invalid_argument("render: mesh '" + src.part +
                                            "' has no tint for every vertex");
            }
            mesh.tint = src.tint;
        }
        scene.meshes.push_back(std::move(mesh));
    }

    scene.spheres.spheres.resize(poses.size());
    scene.spheres.discs.resize(poses.size());
    for (std::size_t s = 0; s < first.spheres.size(); ++s) {
        if (first.spheres[s].material >= scene.materials.size()) {
            throw std::invalid_argument("render: sphere '" + first.spheres[s].part +
                                        "' names a missing material");
        }
        scene.spheres.material.push_back(first.spheres[s].material);
        scene.spheres.part.push_back(part_index(scene.parts, first.spheres[s].part));
        for (std::size_t step = 0; step < poses.size(); ++step) {
            const PosedSphere& sphere = poses[step].spheres[s];
            scene.spheres.spheres[step].emplace_back(sphere.center, sphere.radius);
            scene.spheres.discs[step].emplace_back(sphere.axis, sphere.disc_radius);
        }
    }
    for (std::size_t c = 0; c < first.curves.size(); ++c) {
        scene.curves.push_back(scene_curves(poses, c, scene));
        scene.curves.back().part = part_index(scene.parts, first.curves[c].part);
    }
    apply_overrides(scene, desc.materials);
    scene.lights = make_lights(desc.lights, environments);
    return scene;
}

std::vector<double> motion_times(const RenderDesc& render, double frame_time, int fps) {
    if (render.shutter_degrees <= 0 || render.motion_steps <= 1) return {frame_time};
    double open = render.shutter_degrees / 360.0 / fps;
    std::vector<double> times;
    for (int i = 0; i < render.motion_steps; ++i) {
        double f = static_cast<double>(i) / (render.motion_steps - 1);
        times.push_back(frame_time + (f - 0.5) * open);
    }
    return times;
}

accel::GeometryInput geometry_input(const FrameScene& scene) {
    accel::GeometryInput in;
    in.time_steps = scene.time_steps;
    for (const SceneMesh& m : scene.meshes) {
        accel::TriangleMeshInput mesh;
        for (const auto& p : m.positions) mesh.positions.emplace_back(p);
        mesh.triangles = m.triangles;
        mesh.rigid = m.rigid;
        mesh.transforms = m.transforms;
        in.meshes.push_back(std::move(mesh));
    }
    if (!scene.spheres.material.empty()) {
        accel::SphereSetInput set;
        for (const auto& s : scene.spheres.spheres) set.spheres.emplace_back(s);
        in.sphere_sets.push_back(std::move(set));
    }
    for (const SceneCurves& c : scene.curves) {
        accel::CurveSetInput set;
        for (const auto& p : c.points) set.points.emplace_back(p);
        set.segments = c.segments;
        set.flags = c.flags;
        in.curve_sets.push_back(std::move(set));
    }
    return in;
}

}  // namespace yuz::render

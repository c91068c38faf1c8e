#pragma once
// Small scenes for the renderer's tests, built as a face rig would build a PosedHead.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "face/posed_head.h"
#include "render/bsdf.h"
#include "scene/scene_desc.h"

namespace yuz::test {

inline MaterialParams white_lambert(std::string name = "white") {
    MaterialParams m;
    m.name = std::move(name);
    m.albedo = glm::vec3(1.0f);
    m.specular = 0;
    m.roughness = 1;
    return m;
}

// A square in the plane y = height, facing +y, of half size `half`, split into n x n cells.
inline PosedMesh make_floor(float half, float height, int n, std::string part = "floor") {
    PosedMesh mesh;
    mesh.part = std::move(part);
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            float x = -half + 2 * half * static_cast<float>(i) / n;
            float z = -half + 2 * half * static_cast<float>(j) / n;
            mesh.positions.emplace_back(x, height, z);
            mesh.normals.emplace_back(0, 1, 0);
        }
    }
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            unsigned a = static_cast<unsigned>(j * (n + 1) + i);
            unsigned b = a + 1, c = a + static_cast<unsigned>(n + 1), d = c + 1;
            mesh.triangles.emplace_back(a, c, b);
            mesh.triangles.emplace_back(b, c, d);
        }
    }
    mesh.triangle_material.assign(mesh.triangles.size(), 0);
    return mesh;
}

// An open box (floor and four walls, no lid) of half size 1 about the origin, flat-shaded: a
// concave shape where light bounces many times.
inline PosedMesh make_open_box(std::string part = "box") {
    PosedMesh mesh;
    mesh.part = std::move(part);
    auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        unsigned base = static_cast<unsigned>(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), {a, b, c, d});
        mesh.triangles.emplace_back(base, base + 1, base + 2);
        mesh.triangles.emplace_back(base, base + 2, base + 3);
    };
    quad({-1, -1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, -1, -1});
    quad({-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1});
    quad({-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1});
    quad({-1, -1, -1}, {-1, 1, -1}, {-1, 1, 1}, {-1, -1, 1});
    quad({1, -1, -1}, {1, -1, 1}, {1, 1, 1}, {1, 1, -1});
    mesh.triangle_material.assign(mesh.triangles.size(), 0);
    return mesh;
}

inline LightDesc uniform_environment(double radiance) {
    LightDesc l;
    l.type = LightType::Environment;
    l.name = "sky";
    l.intensity = radiance;
    return l;
}

inline SceneDesc looking_down(double height, double fov, int size, int spp, int depth) {
    SceneDesc s;
    s.camera.position = {0, height, 0};
    s.camera.look_at = {0, 0, 0};
    s.camera.up = {0, 0, -1};
    s.camera.fov_degrees = fov;
    s.render.width = s.render.height = size;
    s.render.spp = spp;
    s.render.max_depth = depth;
    s.render.filter = PixelFilter::Box;
    s.render.filter_radius = 0.5;
    s.render.shutter_degrees = 0;
    return s;
}

}  // namespace yuz::test

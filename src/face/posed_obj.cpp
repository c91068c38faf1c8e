#include "face/posed_obj.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fmt/core.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/atomic_file.h"

namespace yuz {

namespace {

struct ObjWriter {
    std::FILE* f;
    std::size_t vertices = 0;  // written so far (OBJ indices are global and 1-based)

    void group(const std::string& name) { fmt::print(f, "g {}\n", name); }
    void mesh(const std::vector<glm::vec3>& p, const std::vector<glm::vec3>& n,
              const std::vector<glm::uvec3>& triangles) {
        for (const auto& v : p) fmt::print(f, "v {:.6g} {:.6g} {:.6g}\n", v.x, v.y, v.z);
        for (const auto& v : n) fmt::print(f, "vn {:.6g} {:.6g} {:.6g}\n", v.x, v.y, v.z);
        for (const auto& t : triangles) {
            const std::size_t a = vertices + t.x + 1, b = vertices + t.y + 1,
                              c = vertices + t.z + 1;
            fmt::print(f, "f {}//{} {}//{} {}//{}\n", a, a, b, b, c, c);
        }
        vertices += p.size();
    }
};

}  // namespace

void write_posed_obj(const PosedHead& head, const std::filesystem::path& path, int sphere_rings) {
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        std::FILE* f = std::fopen(tmp.string().c_str(), "wb");
        if (!f) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
        ObjWriter w{f};
        fmt::print(f, "# yuz posed head\n");
        for (const PosedMesh& m : head.meshes) {
            const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m.transform)));
            std::vector<glm::vec3> p(m.positions.size()), n(m.normals.size());
            for (std::size_t i = 0; i < p.size(); ++i)
                p[i] = glm::vec3(m.transform * glm::vec4(m.positions[i], 1.0f));
            for (std::size_t i = 0; i < n.size(); ++i)
                n[i] = glm::normalize(normal_matrix * m.normals[i]);
            w.group(m.part);
            std::uint32_t current = ~0u;
            // One run of faces per material, so other tools see the material groups.
            std::vector<glm::uvec3> run;
            const auto flush = [&] {
                if (run.empty()) return;
                fmt::print(f, "usemtl {}\n", head.materials.at(current).name);
                for (const auto& t : run) {
                    const std::size_t a = w.vertices + t.x + 1, b = w.vertices + t.y + 1,
                                      c = w.vertices + t.z + 1;
                    fmt::print(f, "f {}//{} {}//{} {}//{}\n", a, a, b, b, c, c);
                }
                run.clear();
            };
            for (const auto& v : p) fmt::print(f, "v {:.6g} {:.6g} {:.6g}\n", v.x, v.y, v.z);
            for (const auto& v : n) fmt::print(f, "vn {:.6g} {:.6g} {:.6g}\n", v.x, v.y, v.z);
            for (std::size_t t = 0; t < m.triangles.size(); ++t) {
                const std::uint32_t mat =
                    t < m.triangle_material.size() ? m.triangle_material[t] : 0;
                if (mat != current) {
                    flush();
                    current = mat;
                }
                run.push_back(m.triangles[t]);
            }
            flush();
            w.vertices += p.size();
        }
        constexpr float kPi = 3.14159265358979f;
        for (const PosedSphere& s : head.spheres) {
            std::vector<glm::vec3> p, n;
            std::vector<glm::uvec3> t;
            const int rings = sphere_rings, segments = 2 * sphere_rings;
            for (int i = 0; i <= rings; ++i) {
                const float theta = kPi * i / rings;
                for (int j = 0; j <= segments; ++j) {
                    const float phi = 2 * kPi * j / segments;
                    const glm::vec3 d(std::sin(theta) * std::sin(phi), std::cos(theta),
                                      std::sin(theta) * std::cos(phi));
                    p.push_back(s.center + s.radius * d);
                    n.push_back(d);
                }
            }
            for (int i = 0; i < rings; ++i)
                for (int j = 0; j < segments; ++j) {
                    const auto at = [&](int a, int b) {
                        return static_cast<std::uint32_t>(a * (segments + 1) + b);
                    };
                    if (i > 0) t.emplace_back(at(i, j), at(i + 1, j), at(i, j + 1));
                    if (i + 1 < rings) t.emplace_back(at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
                }
            w.group(s.part);
            fmt::print(f, "usemtl {}\n", head.materials.at(s.material).name);
            w.mesh(p, n, t);
        }
        const bool ok = std::fflush(f) == 0 && !std::ferror(f);
        std::fclose(f);
        if (!ok) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
    });
}

}  // namespace yuz

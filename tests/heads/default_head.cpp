#include "heads/default_head.h"

#include <stdexcept>

#include <glm/vec4.hpp>

#include "face/head_loader.h"
#include "heads/head_files.h"

namespace yuz::test {

const Head& default_head() {
    static const Head head = load_head(default_head_dir());
    return head;
}

const Database& default_database() {
    static const Database db = [] {
        Diagnostics diags;
        auto loaded = load_database(default_head_dir() / ".." / ".." / "database", diags);
        if (!loaded) throw std::runtime_error("the shipped database does not load");
        return *loaded;
    }();
    return db;
}

PartSurface part_surface(const PosedHead& posed, const std::string& part,
                         const std::string& material) {
    PartSurface s;
    for (const PosedMesh& m : posed.meshes) {
        if (m.part != part) continue;
        const auto first = static_cast<std::uint32_t>(s.positions.size());
        for (const auto& p : m.positions) s.positions.emplace_back(m.transform * glm::vec4(p, 1.0f));
        for (std::size_t t = 0; t < m.triangles.size(); ++t)
            if (material.empty() || posed.materials[m.triangle_material[t]].name == material)
                s.triangles.push_back(
                    {first + m.triangles[t].x, first + m.triangles[t].y, first + m.triangles[t].z});
    }
    return s;
}

const PosedMesh& posed_mesh(const PosedHead& posed, const std::string& part) {
    for (const PosedMesh& m : posed.meshes)
        if (m.part == part) return m;
    throw std::runtime_error("the posed head has no " + part);
}

}  // namespace yuz::test

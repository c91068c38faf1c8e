#pragma once
// The default head as the renderer loads it (through the face module) and the shipped database,
// each loaded once per test binary: the checks that pose the head share them.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "database/database.h"
#include "face/head.h"
#include "face/posed_head.h"

namespace yuz::test {

const Head& default_head();
const Database& default_database();

// A posed part's surface in head space: all of its triangles, or those of one material.
struct PartSurface {
    std::vector<glm::dvec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};
PartSurface part_surface(const PosedHead& posed, const std::string& part,
                         const std::string& material = "");
// The posed mesh of a part ("face", "tongue", ...), with its rest positions, squeeze and
// other per-vertex data; throws if the head has none.
const PosedMesh& posed_mesh(const PosedHead& posed, const std::string& part);

}  // namespace yuz::test

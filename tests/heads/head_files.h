#pragma once
// Reads the default head's files as plainly as possible, independently of the face module,
// so the checks on the asset do not depend on the loader they are meant to feed.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace yuz::test {

struct ObjSkin {
    std::vector<glm::dvec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::string> materials;  // per triangle
};
ObjSkin read_obj_skin(const std::filesystem::path& obj);

struct AttrLine {
    std::string tag;
    double jaw = 0;
    char lid = '-';
    double lid_weight = 0;
};
std::vector<AttrLine> read_attributes(const std::filesystem::path& attr);

std::filesystem::path default_head_dir();

// Whole-file bytes.
std::string read_bytes(const std::filesystem::path& path);

}  // namespace yuz::test

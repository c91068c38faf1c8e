#pragma once
// The skin as an OBJ file (read with tinyobjloader): vertices and faces (polygons are fanned
// into triangles), each face in the material group of the `usemtl` line before it ("skin" if
// none). Normals and texture coordinates in the file are ignored: the rig recomputes normals
// after every deformation.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/file_loc.h"

namespace yuz {

struct ObjSkin {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    std::vector<std::uint32_t> triangle_group;  // index into groups
    std::vector<std::string> groups;            // material group names, first use first
    std::vector<FileLoc> group_locs;            // the first `usemtl` line of each group
};

ObjSkin load_obj_skin(const std::filesystem::path& path);

}  // namespace yuz

#pragma once
// A posed head as an OBJ file, for checking a pose and using it in other tools: one group per
// part (face, teeth_upper, teeth_lower, tongue, eye_left_eyeball, ...), meshes in head space
// with their normals, spheres tessellated. Written atomically.

#include <filesystem>

#include "face/posed_head.h"

namespace yuz {

// Spheres become UV spheres of `sphere_rings` rings (and twice as many segments).
void write_posed_obj(const PosedHead& head, const std::filesystem::path& path,
                     int sphere_rings = 24);

}  // namespace yuz

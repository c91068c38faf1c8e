#pragma once
// Honest look at the generated head before the real renderer exists: a z-buffered rasterizer
// with smoothly shaded normals, written as PNG. Not used for committed images.

#include <filesystem>
#include <string>

#include <vector>
#include "skin_mesh.h"

namespace yuz::headgen {

struct PreviewView {
    std::string name;
    double yaw_degrees = 0;    // turn of the head about +y (positive shows its left side)
    double pitch_degrees = 0;  // positive looks from above
    double zoom = 1;           // 1 frames the whole head
    glm::dvec3 target{0, -40, 40};
};

// What the preview draws: triangles with a colour each.
struct PreviewMesh {
    std::vector<glm::dvec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<glm::dvec3> colours;
};

// The skin plus both eyeballs (sclera, iris, pupil) looking straight ahead.
PreviewMesh preview_mesh(const SkinMesh& skin, const glm::dvec3& left_eye_center,
                         double eyeball_radius);

void write_preview(const PreviewMesh& mesh, const PreviewView& view,
                   const std::filesystem::path& png, int width = 900, int height = 1100);

}  // namespace yuz::headgen

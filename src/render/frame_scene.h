#pragma once
// One frame frozen for rendering: the posed head at each motion step across the shutter, its
// materials (with the scene's overrides), the parts that name Cryptomatte IDs and light
// layers, and the lights. Built from PosedHeads and a SceneDesc, dropped after the frame.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "accel/accel_input.h"
#include "face/posed_head.h"
#include "render/bsdf.h"
#include "render/lights.h"
#include "scene/scene_desc.h"

namespace yuz::render {

struct SceneMesh {
    std::uint32_t part = 0;  // index into FrameScene::parts
    bool rigid = false;
    // Per motion step. Rigid meshes keep one step of object-space positions and normals and
    // one transform per step; deforming meshes are in head space.
    std::vector<std::vector<glm::vec3>> positions, normals;
    std::vector<glm::mat4> transforms;
    std::vector<glm::vec3> reference;  // rest positions for surface detail, or empty
    // Per motion step, per vertex: how the skin is squeezed (PosedMesh::compression), or empty.
    std::vector<std::vector<glm::mat3>> compression;
    std::vector<float> wrinkle_spacing;  // per vertex, the share of the material's, or empty
    std::vector<glm::vec2> furrow_guide;  // per vertex, the guide's value and weight, or empty
    std::vector<glm::vec3> tint;       // per-vertex albedo multiplier (complexion), or empty
    std::vector<glm::uvec3> triangles;
    std::vector<std::uint32_t> triangle_material;
};

struct SceneSpheres {
    std::vector<std::vector<glm::vec4>> spheres;  // per step: centre, radius
    std::vector<std::vector<glm::vec4>> discs;    // per step: a cap's axis, its disc's radius
    std::vector<std::uint32_t> material, part;    // per sphere
};

// Hair strands of one part, traced as round linear curves.
struct SceneCurves {
    std::uint32_t part = 0, material = 0;
    std::uint32_t points_per_strand = 0;
    std::vector<std::vector<glm::vec4>> points;  // per step: xyz, radius
    std::vector<std::uint32_t> segments;         // first control point of each segment
    std::vector<std::uint8_t> flags;             // per segment: neighbours before / after
};

struct FrameScene {
    int time_steps = 1;
    std::vector<SceneMesh> meshes;
    SceneSpheres spheres;
    std::vector<SceneCurves> curves;
    std::vector<Material> materials;
    std::vector<std::string> parts;
    std::vector<Light> lights;
};

// Environment images by path, loaded once and shared by the frames that use them.
class EnvironmentCache {
  public:
    std::shared_ptr<const EnvironmentMap> get(const std::filesystem::path& file,
                                              float rotation_radians);

  private:
    std::map<std::pair<std::string, float>, std::shared_ptr<const EnvironmentMap>> maps_;
};

// poses: the head at time steps spread evenly across the shutter (one pose = no blur); every
// pose must have the same topology. Throws InputError for material overrides that name no
// part or material, and for unreadable environment images.
FrameScene make_frame_scene(std::span<const PosedHead> poses, const SceneDesc& scene,
                            EnvironmentCache& environments);

std::vector<Light> make_lights(const std::vector<LightDesc>& lights,
                               EnvironmentCache& environments);

// The times (seconds) at which to pose the head for a frame at frame_time: the shutter,
// centred on the frame, sampled at render.motion_steps instants (one when there is no blur).
std::vector<double> motion_times(const RenderDesc& render, double frame_time, int fps);

// The arrays the ray-tracing kernel needs (views into the scene: keep it alive meanwhile).
accel::GeometryInput geometry_input(const FrameScene& scene);

}  // namespace yuz::render

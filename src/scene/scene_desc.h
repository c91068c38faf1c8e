#pragma once
// The editable scene: what a scene TOML file says, resolved (paths absolute, defaults filled,
// every value checked). Later stages freeze it per frame; nothing here knows Embree or OCIO.
// The file format is documented in scenes/README.md; every field here has a key there.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/file_loc.h"
#include "script/encoding.h"
#include "timeline/animation_desc.h"

namespace yuz {

using Vec3d = std::array<double, 3>;

struct ScriptDesc {
    std::string text;  // the tagged script
    FileLoc origin;    // where text starts (the file, or the scene's `text` key)
    ScriptEncoding encoding = ScriptEncoding::Utf8;
};

enum class CameraType { Pinhole, ThinLens };

struct CameraDesc {
    CameraType type = CameraType::Pinhole;
    Vec3d position{0, 0, 600};
    Vec3d look_at{0, 0, 0};
    Vec3d up{0, 1, 0};
    // Either a vertical field of view, or a focal length over a film back (mm).
    std::optional<double> fov_degrees;
    double focal_length_mm = 85;
    double film_back_mm = 24;              // vertical size of the film back
    double fstop = 0;                      // thin lens: aperture as an f-number (0 = pinhole)
    std::optional<double> focus_distance;  // thin lens: empty = distance to look_at
};

enum class LightType { Rect, Sphere, Distant, Environment };

struct LightDesc {
    LightType type = LightType::Distant;
    std::string name;
    Vec3d color{1, 1, 1};  // linear, in the working space
    double intensity = 1;  // radiance scale (area, env) or irradiance (distant)
    // rect: centre, edge vectors u and v (the emitting side faces u x v)
    Vec3d position{0, 0, 0};
    Vec3d u{1, 0, 0}, v{0, 1, 0};
    double radius = 1;            // sphere
    Vec3d direction{0, 0, -1};    // distant: direction the light travels
    double angle_degrees = 0.5;   // distant: angular diameter
    std::filesystem::path image;  // environment: lat-long HDR image (empty = uniform colour)
    double rotation_degrees = 0;  // environment: turn about +y
    FileLoc loc;
};

// Overrides of a head part's material (the head's own materials come from head.toml).
struct MaterialOverride {
    std::string part;  // face, lips, teeth, tongue, eye_sclera, iris, pupil, ...
    std::optional<Vec3d> albedo;
    std::optional<double> roughness;
    std::optional<double> specular;
    FileLoc loc;
};

enum class PixelFilter { Box, Gaussian, BlackmanHarris };

struct RenderDesc {
    int width = 640, height = 480;
    int spp = 16;
    int max_depth = 6;
    PixelFilter filter = PixelFilter::BlackmanHarris;
    double filter_radius = 1.5;    // pixels
    double shutter_degrees = 180;  // 0 = no motion blur
    int motion_steps = 3;          // Embree time steps across the shutter
    int refine = 0;                // render-time subdivision level of the skin
    std::uint64_t seed = 0;
};

struct CdlDesc {
    Vec3d slope{1, 1, 1}, offset{0, 0, 0}, power{1, 1, 1};
    double saturation = 1;
    std::filesystem::path file;  // a .cdl/.cc file instead of the numbers
};

// OCIO primary grading in its scene-linear style, applied in the working space after the CDL.
struct PrimaryGradeDesc {
    double exposure = 0;  // stops
    double contrast = 1;  // about `pivot`
    double pivot = 0.18;  // scene-linear grey the contrast turns about
    double saturation = 1;
    Vec3d offset{0, 0, 0};  // added per channel
};

struct ColorDesc {
    std::filesystem::path config;  // $OCIO wins if set; empty: yuz's data/color/config.ocio
    std::string working_space = "ACEScg";
    std::string display = "sRGB";
    std::string view = "";       // empty: the display's default view
    std::string look;            // an OCIO look name, applied before the view
    std::optional<CdlDesc> cdl;  // an ASC CDL grade
    std::string grading_space;   // CDL space: empty = the config's color_timing role (ACEScct)
    std::optional<PrimaryGradeDesc> primary;  // OCIO primary grading
    bool graded_exr = false;                  // also write a graded EXR beside the scene-linear one
};

enum class ExrPixelType { Half, Float };

// The names `output.aovs` may hold.
inline const std::vector<std::string> kAovNames{"albedo", "N", "P", "Z", "diffuse", "specular"};

struct OutputDesc {
    std::filesystem::path directory = "renders";
    std::string pattern = "frame.####.exr";  // #### = zero-padded frame number
    ExrPixelType pixel_type = ExrPixelType::Half;
    std::string compression = "zip";  // zip, piz, dwaa, dwab (beauty only), none
    // Layers beside the beauty: albedo, N, P, Z, and the per-part light layers "diffuse"
    // (diffuse_<part>) and "specular" (specular_<part>). See kAovNames.
    std::vector<std::string> aovs{"albedo", "N", "P", "Z", "diffuse", "specular"};
    bool cryptomatte = true;
    bool multipart = false;
    bool png_previews = false;
    bool movie = true;  // H.264 MP4 of the previews (ffmpeg)
};

struct SceneDesc {
    std::filesystem::path file;  // the scene file itself (empty for a bare script)
    std::filesystem::path dir;   // the folder relative paths were resolved against
    ScriptDesc script;
    std::filesystem::path head;      // folder holding head.toml
    std::filesystem::path database;  // folder holding letters/expressions/overlays/muscles.toml
    AnimationDesc animation;
    CameraDesc camera;
    std::vector<LightDesc> lights;
    std::vector<MaterialOverride> materials;
    RenderDesc render;
    ColorDesc color;
    OutputDesc output;
};

}  // namespace yuz

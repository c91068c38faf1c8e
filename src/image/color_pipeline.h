#pragma once
// The colour pipeline of a clip, built once from the scene's ColorDesc and shared by every frame:
//   scene-linear working space -> look -> ASC CDL -> primary grade -> display/view.
// Processors are created up front and only read afterwards, so any number of threads may call
// the const methods at once. OpenColorIO stays inside the .cpp: callers see plain floats.

#include <array>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "scene/scene_desc.h"

namespace yuz {

// OpenEXR's chromaticities attribute: x, y of red, green, blue, then white.
using Chromaticities = std::array<float, 8>;

// The config yuz uses: $OCIO if set, else `scene_config` if not empty, else the shipped
// data/color/config.ocio.
std::filesystem::path resolve_color_config(const std::filesystem::path& scene_config);

class ColorPipeline {
  public:
    // Throws InputError naming the setting when the config cannot be read or names a colour
    // space, display, view, look or CDL file it does not have.
    explicit ColorPipeline(const ColorDesc& desc);
    ~ColorPipeline();
    ColorPipeline(const ColorPipeline&) = delete;
    ColorPipeline& operator=(const ColorPipeline&) = delete;

    const std::filesystem::path& config_path() const;
    const std::string& working_space() const;
    const std::string& display() const;
    const std::string& view() const;  // the resolved view (the display's default if none asked)
    // Primaries and white of the working space when they are a known standard (ACEScg,
    // ACES2065-1, linear Rec.709), recognised by the config's transform, not by its name.
    const std::optional<Chromaticities>& working_chromaticities() const;
    bool has_grade() const;  // a look, a CDL or a primary grade is set

    // Premultiplied working-space RGBA -> graded display-encoded RGB (0..1), `pixels` pixels.
    // Premultiplied colour is the image over black, which is what a preview shows.
    void to_display(const float* rgba, std::size_t pixels, float* rgb_out) const;

    // Grades premultiplied working-space RGBA in place, staying scene-linear (the graded EXR).
    // Colour is unpremultiplied around the grade so edges grade like their interiors.
    void grade_scene_linear(float* rgba, std::size_t pixels) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace yuz

#include "image/color_pipeline.h"

#include <OpenColorIO/OpenColorIO.h>
#include <fmt/core.h>

#include <cstdlib>
#include <vector>

#include "core/data_paths.h"
#include "core/error.h"
#include "image/ocio_names.h"
#include "image/working_chromaticities.h"

namespace yuz {

namespace OCIO = OCIO_NAMESPACE;

std::filesystem::path resolve_color_config(const std::filesystem::path& scene_config) {
    if (const char* env = std::getenv("OCIO"); env && *env) return env;
    if (!scene_config.empty()) return scene_config;
    return data_dir() / "color" / "config.ocio";
}

namespace {

OCIO::ConstConfigRcPtr load_config(const std::filesystem::path& path) {
    if (!std::filesystem::exists(path))
        throw InputError(FileLoc{path.string()}, "colour config not found");
    try {
        auto config = OCIO::Config::CreateFromFile(path.string().c_str());
        config->validate();
        return config;
    } catch (const OCIO::Exception& e) {
        throw InputError(FileLoc{path.string()}, fmt::format("bad colour config: {}", e.what()));
    }
}

OCIO::TransformRcPtr convert(const std::string& from, const std::string& to) {
    auto t = OCIO::ColorSpaceTransform::Create();
    t->setSrc(from.c_str());
    t->setDst(to.c_str());
    return t;
}

OCIO::TransformRcPtr make_cdl(const CdlDesc& desc) {
    OCIO::CDLTransformRcPtr cdl;
    if (!desc.file.empty()) {
        if (!std::filesystem::exists(desc.file))
            throw InputError(FileLoc{desc.file.string()}, "CDL file not found");
        try {
            // An empty id takes the file's first correction (.cc holds one, .cdl/.ccc many).
            cdl = OCIO::CDLTransform::CreateFromFile(desc.file.string().c_str(), "");
        } catch (const OCIO::Exception& e) {
            throw InputError(FileLoc{desc.file.string()},
                             fmt::format("bad CDL file: {}", e.what()));
        }
    } else {
        cdl = OCIO::CDLTransform::Create();
        const double slope[3] = {desc.slope[0], desc.slope[1], desc.slope[2]};
        const double offset[3] = {desc.offset[0], desc.offset[1], desc.offset[2]};
        const double power[3] = {desc.power[0], desc.power[1], desc.power[2]};
        cdl->setSlope(slope);
        cdl->setOffset(offset);
        cdl->setPower(power);
        cdl->setSat(desc.saturation);
    }
    // The ASC v1.2 formula, clamps included, as a colourist's grading software applies it.
    cdl->setStyle(OCIO::CDL_ASC);
    return cdl;
}

OCIO::TransformRcPtr make_primary(const PrimaryGradeDesc& desc) {
    OCIO::GradingPrimary values(OCIO::GRADING_LIN);
    values.m_exposure.m_master = desc.exposure;
    values.m_contrast.m_master = desc.contrast;
    values.m_pivot = desc.pivot;
    values.m_saturation = desc.saturation;
    values.m_offset = OCIO::GradingRGBM(desc.offset[0], desc.offset[1], desc.offset[2], 0.0);
    auto t = OCIO::GradingPrimaryTransform::Create(OCIO::GRADING_LIN);
    t->setValue(values);
    return t;
}

}  // namespace

struct ColorPipeline::Impl {
    std::filesystem::path config_path;
    OCIO::ConstConfigRcPtr config;
    std::string working, display, view;
    std::optional<Chromaticities> chromaticities;
    bool graded = false;
    OCIO::ConstCPUProcessorRcPtr to_display;  // grade + display/view
    OCIO::ConstCPUProcessorRcPtr grade;       // working -> graded working
};

ColorPipeline::ColorPipeline(const ColorDesc& desc) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.config_path = resolve_color_config(desc.config);
    m.config = load_config(m.config_path);
    m.working = ocio_names::color_space(m.config, desc.working_space, "color.working_space");
    m.display = ocio_names::display(m.config, desc.display);
    m.view = ocio_names::view(m.config, m.display, desc.view);
    m.chromaticities = identify_chromaticities(m.config, m.working);

    auto grade = OCIO::GroupTransform::Create();
    if (!desc.look.empty()) {
        ocio_names::look(m.config, desc.look);
        auto look = OCIO::LookTransform::Create();
        look->setSrc(m.working.c_str());
        look->setDst(m.working.c_str());
        look->setLooks(desc.look.c_str());
        grade->appendTransform(look);
    }
    if (desc.cdl) {
        // CDLs are graded in a log space (ACEScct on ACES shows) so that slope acts like
        // exposure and the ASC clamp to [0,1] does not clip scene-linear highlights.
        std::string space = desc.grading_space;
        if (space.empty())
            space =
                m.config->hasRole(OCIO::ROLE_COLOR_TIMING) ? OCIO::ROLE_COLOR_TIMING : m.working;
        space = ocio_names::color_space(m.config, space, "color.grading_space");
        grade->appendTransform(convert(m.working, space));
        grade->appendTransform(make_cdl(*desc.cdl));
        grade->appendTransform(convert(space, m.working));
    }
    if (desc.primary) grade->appendTransform(make_primary(*desc.primary));
    m.graded = grade->getNumTransforms() > 0;

    auto display_view = OCIO::DisplayViewTransform::Create();
    display_view->setSrc(m.working.c_str());
    display_view->setDisplay(m.display.c_str());
    display_view->setView(m.view.c_str());
    auto to_display = OCIO::GroupTransform::Create();
    to_display->appendTransform(grade->createEditableCopy());
    to_display->appendTransform(display_view);
    try {
        m.grade = m.config->getProcessor(grade)->getDefaultCPUProcessor();
        m.to_display = m.config->getProcessor(to_display)->getDefaultCPUProcessor();
    } catch (const OCIO::Exception& e) {
        throw InputError(FileLoc{m.config_path.string()},
                         fmt::format("cannot build the colour pipeline: {}", e.what()));
    }
}

ColorPipeline::~ColorPipeline() = default;

const std::filesystem::path& ColorPipeline::config_path() const {
    return impl_->config_path;
}
const std::string& ColorPipeline::working_space() const {
    return impl_->working;
}
const std::string& ColorPipeline::display() const {
    return impl_->display;
}
const std::string& ColorPipeline::view() const {
    return impl_->view;
}
const std::optional<Chromaticities>& ColorPipeline::working_chromaticities() const {
    return impl_->chromaticities;
}
bool ColorPipeline::has_grade() const {
    return impl_->graded;
}

void ColorPipeline::to_display(const float* rgba, std::size_t pixels, float* rgb_out) const {
    for (std::size_t i = 0; i < pixels; ++i)
        for (int c = 0; c < 3; ++c) rgb_out[i * 3 + c] = rgba[i * 4 + c];
    OCIO::PackedImageDesc image(rgb_out, static_cast<long>(pixels), 1, 3);
    impl_->to_display->apply(image);
    // Display encodings are 0..1; out-of-gamut and over-white values are clipped here.
    for (std::size_t i = 0; i < pixels * 3; ++i)
        rgb_out[i] = rgb_out[i] < 0 ? 0 : (rgb_out[i] > 1 ? 1 : rgb_out[i]);
}

void ColorPipeline::grade_scene_linear(float* rgba, std::size_t pixels) const {
    if (!impl_->graded) return;
    std::vector<float> rgb(pixels * 3);
    for (std::size_t i = 0; i < pixels; ++i) {
        const float a = rgba[i * 4 + 3];
        // Pure emission (alpha 0, e.g. a visible light) has nothing to unpremultiply by.
        const float k = a > 0 ? 1 / a : 1;
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = rgba[i * 4 + c] * k;
    }
    OCIO::PackedImageDesc image(rgb.data(), static_cast<long>(pixels), 1, 3);
    impl_->grade->apply(image);
    for (std::size_t i = 0; i < pixels; ++i) {
        const float a = rgba[i * 4 + 3];
        const float k = a > 0 ? a : 1;
        for (int c = 0; c < 3; ++c) rgba[i * 4 + c] = rgb[i * 3 + c] * k;
    }
}

}  // namespace yuz

#include "image/working_chromaticities.h"

#include <array>
#include <cmath>

namespace yuz {

namespace OCIO = OCIO_NAMESPACE;

namespace {

using Matrix3 = std::array<float, 9>;  // column j = image of the j-th unit primary

// The matrix a processor applies, or empty if it is not linear on the probes.
std::optional<Matrix3> linear_matrix(const OCIO::ConstCPUProcessorRcPtr& cpu) {
    Matrix3 m{};
    for (int j = 0; j < 3; ++j) {
        float unit[3] = {0, 0, 0}, twice[3] = {0, 0, 0};
        unit[j] = 1;
        twice[j] = 2;
        cpu->applyRGB(unit);
        cpu->applyRGB(twice);
        for (int i = 0; i < 3; ++i) {
            if (std::abs(twice[i] - 2 * unit[i]) > 1e-4f) return std::nullopt;
            m[i * 3 + j] = unit[i];
        }
    }
    return m;
}

struct KnownSpace {
    Chromaticities xy;
    OCIO::ConstTransformRcPtr to_aces;  // to ACES2065-1, from built-in transforms only
};

OCIO::ConstTransformRcPtr builtin(const char* style, bool inverse = false) {
    auto t = OCIO::BuiltinTransform::Create();
    t->setStyle(style);
    if (inverse) t->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
    return t;
}

std::array<KnownSpace, 3> known_spaces() {
    auto rec709 = OCIO::GroupTransform::Create();
    rec709->appendTransform(
        builtin("UTILITY - ACES-AP1_to_LINEAR-REC709_BFD", true)->createEditableCopy());
    rec709->appendTransform(builtin("ACEScg_to_ACES2065-1")->createEditableCopy());
    return {{
        {{0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f},
         builtin("ACEScg_to_ACES2065-1")},
        {{0.7347f, 0.2653f, 0.0f, 1.0f, 0.0001f, -0.077f, 0.32168f, 0.33767f}, builtin("IDENTITY")},
        {{0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f}, rec709},
    }};
}

}  // namespace

std::optional<Chromaticities> identify_chromaticities(const OCIO::ConstConfigRcPtr& config,
                                                      const std::string& space) {
    if (!config->hasRole(OCIO::ROLE_INTERCHANGE_SCENE)) return std::nullopt;
    // Data spaces convert to nothing (identity), which must not pass for ACES2065-1.
    if (auto cs = config->getColorSpace(space.c_str()); !cs || cs->isData()) return std::nullopt;
    std::optional<Matrix3> m;
    try {
        m = linear_matrix(config->getProcessor(space.c_str(), OCIO::ROLE_INTERCHANGE_SCENE)
                              ->getDefaultCPUProcessor());
    } catch (const OCIO::Exception&) {
        return std::nullopt;
    }
    if (!m) return std::nullopt;
    const auto raw = OCIO::Config::CreateRaw();
    for (const auto& known : known_spaces()) {
        const auto ref = linear_matrix(raw->getProcessor(known.to_aces)->getDefaultCPUProcessor());
        bool same = ref.has_value();
        for (int k = 0; same && k < 9; ++k) same = std::abs((*ref)[k] - (*m)[k]) < 1e-4f;
        if (same) return known.xy;
    }
    return std::nullopt;
}

}  // namespace yuz

#include "image/ocio_names.h"

#include <fmt/core.h>

#include "core/error.h"

namespace yuz::ocio_names {

namespace {

template <typename Count, typename Name>
std::string list_of(Count count, Name name) {
    std::string out;
    for (int i = 0; i < count; ++i) {
        if (i) out += ", ";
        out += "'" + std::string(name(i)) + "'";
    }
    return out.empty() ? "none" : out;
}

}  // namespace

std::string color_space(const OCIO::ConstConfigRcPtr& config, const std::string& name,
                        const std::string& setting) {
    // Roles ("scene_linear", "color_timing") are accepted wherever a colour space is.
    if (auto cs = config->getColorSpace(name.c_str())) return cs->getName();
    const auto all = OCIO::SEARCH_REFERENCE_SPACE_ALL;
    const auto visible = OCIO::COLORSPACE_ALL;
    throw InputError(fmt::format(
        "{}: the colour config has no colour space '{}' (it has {})", setting, name,
        list_of(config->getNumColorSpaces(all, visible),
                [&](int i) { return config->getColorSpaceNameByIndex(all, visible, i); })));
}

std::string display(const OCIO::ConstConfigRcPtr& config, const std::string& name) {
    for (int i = 0; i < config->getNumDisplaysAll(); ++i)
        if (name == config->getDisplayAll(i)) return name;
    throw InputError(fmt::format(
        "color.display: the colour config has no display '{}' (it has {})", name,
        list_of(config->getNumDisplaysAll(), [&](int i) { return config->getDisplayAll(i); })));
}

std::string view(const OCIO::ConstConfigRcPtr& config, const std::string& display,
                 const std::string& name) {
    if (name.empty()) return config->getDefaultView(display.c_str());
    const int n = config->getNumViews(display.c_str());
    for (int i = 0; i < n; ++i)
        if (name == config->getView(display.c_str(), i)) return name;
    throw InputError(
        fmt::format("color.view: display '{}' has no view '{}' (it has {})", display, name,
                    list_of(n, [&](int i) { return config->getView(display.c_str(), i); })));
}

void look(const OCIO::ConstConfigRcPtr& config, const std::string& name) {
    if (config->getLook(name.c_str())) return;
    throw InputError(fmt::format(
        "color.look: the colour config has no look '{}' (it has {})", name,
        list_of(config->getNumLooks(), [&](int i) { return config->getLookNameByIndex(i); })));
}

}  // namespace yuz::ocio_names

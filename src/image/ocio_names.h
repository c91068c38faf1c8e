#pragma once
// Checks that names from a scene exist in an OpenColorIO config, with messages that list what
// the config does offer. Internal to the image module (includes OpenColorIO).

#include <OpenColorIO/OpenColorIO.h>

#include <string>

namespace yuz::ocio_names {

namespace OCIO = OCIO_NAMESPACE;

// Each returns the canonical name (aliases resolved) or throws InputError "<setting>: ...".
std::string color_space(const OCIO::ConstConfigRcPtr& config, const std::string& name,
                        const std::string& setting);
std::string display(const OCIO::ConstConfigRcPtr& config, const std::string& name);
std::string view(const OCIO::ConstConfigRcPtr& config, const std::string& display,
                 const std::string& name);
void look(const OCIO::ConstConfigRcPtr& config, const std::string& name);

}  // namespace yuz::ocio_names

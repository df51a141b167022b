// The configurator's page (apps/grlc/web), built into the executable by embed.cmake.
#pragma once

#include <string>

namespace grlc {

// The contents of index.html, grlc.js or grlc.css; nullptr for other names.
const char* web_asset(const std::string& name);

}  // namespace grlc

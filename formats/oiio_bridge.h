#pragma once
// Loads the OpenImageIO plugin on first use. Looked for in $PROBEBAKE_PLUGIN_DIR, beside the
// executable (the build tree), then in <prefix>/<libdir>/probebake (the install tree, from bin/ or
// from libexec/probebake/).
#include "probebake/formats/oiio_plugin_api.h"

namespace probebake {

// Throws (naming `forPath` and what was searched) when the plugin cannot be loaded.
const OiioPluginApi& OiioPlugin(const std::string& forPath);

}  // namespace probebake

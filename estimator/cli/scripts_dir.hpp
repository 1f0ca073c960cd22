// Where the `malt` tool finds the helper scripts it runs (plot_validation.py).
#pragma once
#include <string>

namespace malt::cli {

/// Installed, the scripts sit in <prefix>/share/malt/scripts beside
/// <prefix>/bin/malt (packaging/); a program run from the build tree uses
/// the source tree's scripts/. The installed place wins when it holds them.
std::string scripts_dir();

}  // namespace malt::cli

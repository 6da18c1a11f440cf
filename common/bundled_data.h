#pragma once
/// Where forkbench finds its bundled data (data/vehicles, data/tests, data/calibration,
/// data/diagnosis) when a path it is given does not exist where it was given.
///
/// In the repository the bundled paths (`data/vehicles/traigo80/vehicle.json`, ...) are
/// relative to the working directory, the repository root. An installed forkbench has no
/// source tree: `cmake --install` puts the same `data/` folder under
/// `<prefix>/share/forkbench/`. The installation is found from the executable's own location
/// (/proc/self/exe), never from a path compiled in, so a prefix that is moved or unpacked
/// elsewhere still finds its data (docs/interface.md, "Bundled data").
#include <string>

namespace forkbench {

/// The installation's data root `<exe dir>/../share/forkbench` (the relative part fixed by the
/// install layout at configure time), or "" when the executable has none: a build tree, or
/// /proc not mounted.
std::string installedDataRoot();

/// The lookup order for an input path:
/// 1. an absolute path, or a relative path that exists relative to the working directory,
///    is returned as given (as before installs existed);
/// 2. else, when `dataRoot` is not empty and `dataRoot/path` exists, that path;
/// 3. else the path as given, so the reader's error names what the user typed.
std::string resolveBundledPath(const std::string& path, const std::string& dataRoot);

/// resolveBundledPath against installedDataRoot().
std::string resolveBundledPath(const std::string& path);

}  // namespace forkbench

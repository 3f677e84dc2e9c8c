#pragma once
// The three.js files the viewer page inlines, from Debian's libjs-three package (r111): the
// library, its orbit controls and its screen-space-width lines, with their licence notice.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ompl_kino_ro::cli {

/// Where Debian's libjs-three installs three.js.
inline const std::filesystem::path kDefaultThreeJsDir = "/usr/share/javascript/three";

struct ThreeJs {
  std::string notice;                ///< the licence notice (MIT / Expat) to keep with the code
  std::vector<std::string> scripts;  ///< in load order
};

/// The scripts under `dir` (three.min.js, examples/js/controls/OrbitControls.js, examples/js/lines/*),
/// or nullopt with `missing` naming the first file that is not there.
std::optional<ThreeJs> loadThreeJs(const std::filesystem::path& dir, std::string& missing);

}  // namespace ompl_kino_ro::cli

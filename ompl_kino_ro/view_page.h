#pragma once
// The `ompl_kino_ro view` page: one self-contained HTML file (no network: a Content-Security-
// Policy forbids every request). Tab "3-D": three.js (inlined, with its licence notice) draws the
// obstacles, the trajectory coloured by speed, the tree, start and goal, and the vehicle along its
// flight with a time slider. Tab "2-D views": the top and side views as SVG. Below: the metrics.

#include <optional>
#include <string>

#include "three_js.h"
#include "view_inputs.h"

namespace ompl_kino_ro::cli {

/// The page. Without `three` (libjs-three not installed) the page has only the 2-D views and
/// says why (`three_missing` names the missing file).
std::string viewerPage(const ViewInputs& in, const std::optional<ThreeJs>& three, const std::string& three_missing);

}  // namespace ompl_kino_ro::cli

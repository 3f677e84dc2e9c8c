#pragma once
// `--plot FILE.png` of `plan` and `fly`: after the command has written its output, its picture is
// drawn by scripts/plot_result.py (matplotlib; /usr/bin/python3, or $OKR_PYTHON). plan: the scene's
// top and side views with the front-end and refined trajectories coloured by speed, and |v|, |a|, |j|
// over time against their limits; fly: the reference and the flown path and the tracking error over
// time. Without Python, the script or matplotlib the command still succeeds and says on stderr why
// no picture was written; a failing script is exit status 1.

#include <functional>

#include "command.h"

namespace ompl_kino_ro::cli {

enum class PlotKind { kPlan, kFlight };

/// The `--plot FILE.png` option of `kind`'s command.
Option plotOption(PlotKind kind);

/// `run`, then, when --plot is given and `run` returned 0, the picture of its output folder (--out).
/// A --plot name that does not end in .png is a UsageError before `run` starts.
std::function<int(const Args&)> withPlot(std::function<int(const Args&)> run, PlotKind kind);

}  // namespace ompl_kino_ro::cli

#pragma once
// Where the tool finds its Python helpers (scripts/plot_result.py, scripts/bench_report.py): in the
// source tree it was built from, or in an installed share/ompl_kino_ro next to its bin/ folder.

#include <filesystem>
#include <string>

namespace ompl_kino_ro::cli {

/// The script `file_name` (e.g. "plot_result.py"): `explicit_path` if not empty, else an installed
/// tool's <prefix>/share/ompl_kino_ro/<file_name> (<prefix>/bin holds the executable), else
/// <sources>/scripts/<file_name> of the sources it was built from (found from the build tree's
/// CMakeCache.txt next to the executable's bin/ folder, or from __FILE__). Empty if none exists.
std::filesystem::path findScript(const std::string& file_name, const std::string& explicit_path = "");

/// `s` quoted for a POSIX shell command line.
std::string shellQuote(const std::string& s);

/// Runs a shell command line; returns its exit status (128 + signal if killed, -1 if it could not start).
int runShell(const std::string& command);

}  // namespace ompl_kino_ro::cli

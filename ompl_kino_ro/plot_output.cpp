#include "plot_output.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ompl_kino_ro/scenes/scene_io.h"
#include "script_locator.h"
#include "view_inputs.h"

namespace ompl_kino_ro::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultPython = "/usr/bin/python3";  // Debian's, with python3-matplotlib
constexpr int kScriptToolMissing = 3;                       // plot_result.py: matplotlib is missing

const char* commandName(PlotKind kind) { return kind == PlotKind::kPlan ? "plan" : "fly"; }

/// A scene file the script can read: --scene itself if it is scene JSON, else the loaded (or
/// generated) scene written to `scratch`. Empty without --scene.
std::string sceneJsonFor(const Args& a, const fs::path& scratch) {
  if (!a.has("scene")) return "";
  const std::string scene = a.get("scene", "");
  if (fs::path(scene).extension() == ".json") return scene;
  const long seed = a.getInt("seed", 1);
  scenes::saveSceneJson(scenes::loadOrGenerateScene(scene, static_cast<unsigned long>(seed)), scratch.string());
  return scratch.string();
}

int drawPicture(const Args& a, PlotKind kind, const fs::path& picture) {
  const std::string who = std::string("ompl_kino_ro ") + commandName(kind) + ": --plot: ";
  const char* env = std::getenv("OKR_PYTHON");
  const std::string python = env && *env ? env : kDefaultPython;
  if (access(python.c_str(), X_OK) != 0) {
    std::cerr << who << python << " not found (Debian's python3 with python3-matplotlib draws the picture; "
              << "OKR_PYTHON=PATH overrides): no picture written\n";
    return 0;
  }
  const fs::path script = findScript("plot_result.py");
  if (script.empty()) {
    std::cerr << who << "scripts/plot_result.py not found (neither next to the sources nor in share/ompl_kino_ro): "
              << "no picture written\n";
    return 0;
  }
  const fs::path out = a.require("out");
  const fs::path scratch = out / ".plot_scene.json";
  std::string command = shellQuote(python) + " " + shellQuote(script.string());
  const std::string scene = sceneJsonFor(a, scratch);
  if (!scene.empty()) command += " --scene " + shellQuote(scene);
  if (kind == PlotKind::kPlan) {
    command += " --result " + shellQuote((out / "result.json").string());
  } else {
    const nlohmann::json summary = readJsonFile(out / "summary.json");
    command += " --result " + shellQuote(summary.value("trajectory", "")) + " --flight " +
               shellQuote((out / "flight_log.csv").string());
  }
  command += " --out " + shellQuote(picture.string()) + " >/dev/null";
  const int code = runShell(command);
  std::error_code ec;
  fs::remove(scratch, ec);
  if (code == kScriptToolMissing) {
    std::cerr << who << "no picture written (see the message above)\n";
    return 0;
  }
  if (code != 0) {
    std::cerr << who << script.string() << " failed (exit " << code << "): no picture written\n";
    return 1;
  }
  std::printf("  wrote %s\n", picture.string().c_str());
  return 0;
}

}  // namespace

Option plotOption(PlotKind kind) {
  return {"plot", "FILE.png",
          kind == PlotKind::kPlan
              ? "also draw the plan: top and side views coloured by speed, |v| |a| |j| against the limits"
              : "also draw the flight: reference and flown path, tracking error over time"};
}

std::function<int(const Args&)> withPlot(std::function<int(const Args&)> run, PlotKind kind) {
  return [run = std::move(run), kind](const Args& a) {
    if (!a.has("plot")) return run(a);
    const fs::path picture = a.get("plot", "");
    if (picture.extension() != ".png") throw UsageError("--plot expects a FILE.png, got '" + picture.string() + "'");
    std::error_code ec;  // the picture's folder, made before the command runs so that a bad one fails first
    if (!picture.parent_path().empty()) fs::create_directories(picture.parent_path(), ec);
    if (ec || (!picture.parent_path().empty() && !fs::is_directory(picture.parent_path())))
      throw UsageError("--plot " + picture.string() + ": cannot create its folder " + picture.parent_path().string() +
                       (ec ? " (" + ec.message() + ")" : ""));
    const int status = run(a);
    return status != 0 ? status : drawPicture(a, kind, picture);
  };
}

}  // namespace ompl_kino_ro::cli

// `ompl_kino_ro view RESULT_DIR`: writes RESULT_DIR/view.html, one self-contained page (no network)
// with a 3-D view (three.js) and the 2-D top and side views of a plan, refine or fly result
// (view_page.h). Finds its inputs as docs/cli.md says:
// - the result: RESULT_DIR/result.json, else RESULT_DIR/plan/result.json (a `fly` folder that planned);
// - the scene: --scene NAME|FILE, else RESULT_DIR/scene.json (a NAME is generated with --seed,
//   default the result's seed);
// - the flight: --flight DIR, else RESULT_DIR/flight/ or RESULT_DIR itself, when it holds
//   flight_log.csv (summary.json beside it is shown too).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "command.h"
#include "ompl_kino_ro/scenes/scene_io.h"
#include "three_js.h"
#include "view_inputs.h"
#include "view_page.h"

namespace ompl_kino_ro::cli {
namespace {

namespace fs = std::filesystem;

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

fs::path findResult(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError(dir.string() + ": " + (fs::exists(dir, ec) ? "not a folder" : "no such folder") +
                     " (give the --out DIR of plan, refine or fly)");
  if (isFile(dir / "result.json")) return dir / "result.json";
  if (isFile(dir / "plan" / "result.json")) return dir / "plan" / "result.json";
  if (fs::exists(dir / "result.json", ec)) return dir / "result.json";  // a folder or unreadable: say so
  throw UsageError((dir / "result.json").string() +
                   ": no such file (give the --out DIR of plan, refine or fly; a fly folder that planned "
                   "first holds plan/result.json)");
}

void loadScene(const Args& a, const fs::path& dir, ViewInputs& in) {
  if (a.has("scene")) {
    const std::string name = a.get("scene", "");
    const long seed = a.getInt("seed", in.result.value("seed", 1L));
    if (seed < 0) throw UsageError("--seed must be >= 0");
    try {
      in.scene = scenes::loadOrGenerateScene(name, static_cast<unsigned long>(seed));
    } catch (const std::exception& e) {
      throw UsageError(std::string("--scene: ") + e.what());
    }
    in.scene_source = "--scene " + name;
    return;
  }
  if (a.has("seed")) throw UsageError("--seed applies only to a built-in --scene NAME");
  const fs::path p = dir / "scene.json";
  if (!isFile(p)) return;
  try {
    in.scene = scenes::loadSceneJson(p.string());
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  in.scene_source = p.string();
}

void loadFlight(const Args& a, const fs::path& dir, ViewInputs& in) {
  std::vector<fs::path> folders;
  if (a.has("flight"))
    folders = {a.get("flight", "")};
  else
    folders = {dir / "flight", dir};
  for (const fs::path& f : folders) {
    if (!isFile(f / "flight_log.csv")) continue;
    in.flight_log_path = f / "flight_log.csv";
    in.flight = readFlightLog(in.flight_log_path);
    if (isFile(f / "summary.json")) in.flight_summary = readJsonFile(f / "summary.json");
    return;
  }
  if (a.has("flight"))
    throw UsageError("--flight: " + (folders.front() / "flight_log.csv").string() + ": no such file");
}

int runView(const Args& a) {
  if (a.positionals().size() != 1) throw UsageError("expects one RESULT_DIR (see ompl_kino_ro view --help)");
  const fs::path dir = a.positionals()[0];
  ViewInputs in;
  in.result_path = findResult(dir);
  in.result = readJsonFile(in.result_path);
  if (!in.result.is_object()) throw UsageError(in.result_path.string() + ": expected a JSON object (a result.json)");
  in.trajectory = resultTrajectory(in.result, "trajectory", in.result_path);
  for (const auto& [key, label] : {std::pair{"front_end_trajectory", "front-end"}, {"input_trajectory", "input"}}) {
    in.second = resultTrajectory(in.result, key, in.result_path);
    in.second_label = label;
    if (!in.second.empty()) break;
  }
  in.tree_edges = resultTree(in.result, in.result_path);
  loadScene(a, dir, in);
  loadFlight(a, dir, in);

  const fs::path three_dir = a.has("three-js") ? fs::path(a.get("three-js", "")) : kDefaultThreeJsDir;
  std::string missing;
  const std::optional<ThreeJs> three = loadThreeJs(three_dir, missing);
  if (!three)
    std::cerr << "ompl_kino_ro view: " << missing
              << " not found: the page has only the 2-D views (install Debian's libjs-three, or give --three-js DIR)\n";

  const fs::path out_path = dir / "view.html";
  std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
  if (!out) throw UsageError(out_path.string() + ": cannot write (is the folder writable?)");
  out << viewerPage(in, three, missing);
  out.close();
  if (!out) throw UsageError(out_path.string() + ": write failed (disk full?)");
  std::cout << "wrote " << out_path.string() << "\n";
  return 0;
}

const Registrar kRegistrar{
    {"view",
     "write RESULT_DIR/view.html: a self-contained 3-D and 2-D page of a plan, refine or fly result",
     "RESULT_DIR [--scene NAME|FILE [--seed N]] [--flight DIR] [--three-js DIR]",
     {{"scene", "NAME|FILE",
       "the scene: a built-in name (generated with --seed) or a .json/.bt/.ot/.pcd file (default: "
       "RESULT_DIR/scene.json, if present)"},
      {"seed", "N", "seed of a built-in --scene NAME (default: the result's seed)"},
      {"flight", "DIR", "folder of a fly run's flight_log.csv (default: RESULT_DIR/flight, else RESULT_DIR)"},
      {"three-js", "DIR", "where three.js is installed (default /usr/share/javascript/three, Debian's libjs-three)"}},
     runView,
     "The result is RESULT_DIR/result.json, else RESULT_DIR/plan/result.json (a fly folder that planned first). "
     "The page needs no network: three.js is inlined."}};

}  // namespace
}  // namespace ompl_kino_ro::cli

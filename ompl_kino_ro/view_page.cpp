#include "view_page.h"

#include <algorithm>
#include <sstream>

#include "html_script_text.h"
#include "view_colors.h"
#include "view_scene_data.h"
#include "view_svg.h"
#include "viewer_assets.h"

namespace ompl_kino_ro::cli {
namespace {

using nlohmann::json;

// Inline scripts and styles only; images only from data: URIs; nothing from the network.
constexpr const char* kContentSecurityPolicy =
    "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:";

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\'':
        out += "&#39;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// JSON text safe inside <script type="application/json">: "</" never appears ("<\/" is the
/// same JSON string).
std::string scriptSafeJson(const json& j) {
  std::string s = j.dump();
  for (std::size_t i = s.find("</"); i != std::string::npos; i = s.find("</", i + 3)) s.replace(i, 2, "<\\/");
  return s;
}

std::string metricsTable(const json& obj, const std::string& title) {
  std::ostringstream o;
  o << "<div><h3>" << escapeHtml(title) << "</h3><table>";
  for (const auto& [k, v] : obj.items())
    o << "<tr><td>" << escapeHtml(k) << "</td><td>" << escapeHtml(v.dump()) << "</td></tr>";
  o << "</table></div>";
  return o.str();
}

std::string number(double v) {
  std::ostringstream o;
  o.precision(3);
  o << v;
  return o.str();
}

std::string legend(const ViewInputs& in, const json& data) {
  std::ostringstream o;
  o << "<div class='okr-legend'>";
  o << "<div><i style='background:" << speedGradientCss() << "'></i>trajectory (" << in.trajectory.size()
    << " samples)</div>";
  if (!in.second.empty())
    o << "<div><i style='background:#8a8f96'></i>" << escapeHtml(in.second_label) << " trajectory</div>";
  if (!in.tree_edges.empty())
    o << "<div><i style='background:#9aa5b1'></i>tree (" << in.tree_edges.size() << " edges)</div>";
  if (!in.flight.empty()) o << "<div><i style='background:#202020;height:2px'></i>flown path (so far)</div>";
  o << "<div><i style='background:#22aa22;height:8px;width:8px;border-radius:4px'></i>start "
    << "<i style='background:#dd2222;height:8px;width:8px;border-radius:4px;margin-left:8px'></i>goal</div>";
  if (data.contains("obstacles") && data["obstacles"].value("hidden_above", 0) > 0)
    o << "<div>" << data["obstacles"]["hidden_above"].get<long>()
      << " obstacle(s) above the bounds (ceiling) not drawn</div>";
  if (!in.scene) o << "<div>no scene: obstacles not drawn</div>";
  o << "</div>";
  return o.str();
}

}  // namespace

std::string viewerPage(const ViewInputs& in, const std::optional<ThreeJs>& three, const std::string& three_missing) {
  const json& r = in.result;
  double vmax = 0.0;
  for (const auto& s : in.trajectory) vmax = std::max(vmax, s.speed_mps);
  const std::string planner = r.value("planner", std::string("planner")), status = r.value("status", std::string("?"));
  const std::string scene_name = in.scene ? in.scene->name : r.value("scene", std::string("(no scene)"));

  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'>"
       << "<meta http-equiv='Content-Security-Policy' content=\"" << kContentSecurityPolicy << "\">"
       << "<title>ompl_kino_ro: " << escapeHtml(planner) << " in " << escapeHtml(scene_name) << "</title><style>"
       << assets::kViewerCss << "</style></head><body>\n";
  html << "<pre id='okr-errors' hidden></pre><script>" << assets::kCaptureErrorsJs << "</script>\n";
  html << "<div class='okr-head'><b>" << escapeHtml(planner) << "</b> &mdash; status " << escapeHtml(status)
       << " &middot; scene " << escapeHtml(scene_name);
  if (in.scene) html << " (seed " << in.scene->seed << ", " << in.scene->obstacles.size() << " obstacles)";
  html << " &middot; " << escapeHtml(in.result_path.string()) << "</div>\n";
  html << "<nav class='okr-tabs'><button id='okr-tab-3d'" << (three ? " class='on'" : " disabled")
       << ">3-D</button><button id='okr-tab-2d'" << (three ? "" : " class='on'") << ">2-D views</button></nav>\n";

  // Tab 3-D.
  const json data = viewerData(in, vmax);
  html << "<section class='okr-tab' id='okr-3d'" << (three ? "" : " hidden") << ">";
  if (three) {
    html << "<div id='okr-stage'><div class='okr-colorbar'>speed [m/s]<div class='bar' style='background:"
         << speedGradientCss() << "'></div><div class='ends'><span>0</span><span>" << number(vmax / 2)
         << "</span><span>" << number(vmax) << "</span></div></div>" << legend(in, data) << "</div>"
         << "<div class='okr-player'><button id='okr-play'>play</button><input type='range' id='okr-time' min='0' "
            "value='0'><span id='okr-time-label'></span></div><p id='okr-stats'></p>";
  }
  html << "</section>\n";

  // Tab 2-D. Behind the 3-D tab its markup (two SVG drawings of every obstacle: about 10 000
  // elements for a forest) waits as inert text that viewer.js turns into elements when the tab is
  // first shown, so that parsing it does not delay the 3-D view's first frame.
  std::ostringstream views;
  if (!three)
    views << "<p class='okr-note'>3-D view left out: " << escapeHtml(three_missing)
          << " not found (install Debian's libjs-three, or give view --three-js DIR).</p>";
  if (in.scene) {
    auto point = [&](const char* key) {
      const json& p = data[key];
      return Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    };
    const Eigen::Vector3d s = data.contains("start") ? point("start") : Eigen::Vector3d::Zero();
    const Eigen::Vector3d g = data.contains("goal") ? point("goal") : Eigen::Vector3d::Zero();
    const Eigen::Vector3d* start = data.contains("start") ? &s : nullptr;
    const Eigen::Vector3d* goal = data.contains("goal") ? &g : nullptr;
    views << "<p>Scene " << escapeHtml(in.scene->name) << " (seed " << in.scene->seed << ", from "
          << escapeHtml(in.scene_source) << "). Trajectory coloured by speed: blue at rest, red " << number(vmax)
          << " m/s.</p><div class='okr-views'>" << svgView(*in.scene, in.trajectory, start, goal, true, vmax)
          << svgView(*in.scene, in.trajectory, start, goal, false, vmax) << "</div>";
  } else {
    views << "<p>No scene.json next to result.json (give --scene NAME|FILE): obstacles not drawn.</p>";
  }
  const std::string markup = views.str();
  const bool deferred = three && !closesScriptElement(markup);
  html << "<section class='okr-tab' id='okr-2d'" << (three ? " hidden" : "") << ">" << (deferred ? "" : markup)
       << "</section>\n";
  if (deferred) html << "<script type='text/html' id='okr-2d-markup'>" << markup << "</script>\n";
  html << "<div class='okr-tables'>";
  if (r.contains("metrics") && r["metrics"].is_object()) html << metricsTable(r["metrics"], "Metrics");
  if (in.flight_summary && in.flight_summary->is_object()) html << metricsTable(*in.flight_summary, "Flight");
  html << "</div>\n";

  if (three) {
    html << "<script type='application/json' id='okr-data'>" << scriptSafeJson(data) << "</script>\n"
         << "<script type='application/json' id='okr-probe'>{}</script>\n";
    // The vendor scripts, the licence notice at their head.
    html << "<script data-vendor='three.js'>/*!\n" << three->notice << "\n*/\n";
    for (const auto& s : three->scripts) html << s << "\n;\n";
    html << "</script>\n<script>" << assets::kVoxelMapJs << "</script>\n<script>" << assets::kViewerJs << "</script>\n";
    html << "<details class='okr-tables'><summary>Licence of the inlined three.js</summary><pre>"
         << escapeHtml(three->notice) << "</pre></details>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace ompl_kino_ro::cli

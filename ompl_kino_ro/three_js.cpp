#include "three_js.h"

#include <fstream>
#include <sstream>

#include "command.h"
#include "html_script_text.h"

namespace ompl_kino_ro::cli {
namespace {

// Dependencies first: the line classes build on each other in this order.
const char* const kScripts[] = {
    "three.min.js",
    "examples/js/controls/OrbitControls.js",
    "examples/js/lines/LineSegmentsGeometry.js",
    "examples/js/lines/LineGeometry.js",
    "examples/js/lines/LineMaterial.js",
    "examples/js/lines/LineSegments2.js",
    "examples/js/lines/Line2.js",
};

// The upstream licence of three.js (as Debian's libjs-three copyright file states it for all
// files of the package): the MIT licence, whose notice must travel with every copy.
constexpr const char* kNotice = R"(three.js r111 (Debian package libjs-three), including its example
modules OrbitControls, LineSegmentsGeometry, LineGeometry, LineMaterial, LineSegments2, Line2.
Copyright (c) 2010-2017 three.js authors

Permission is hereby granted, free of charge, to any person obtaining a copy of this software and
associated documentation files (the "Software"), to deal in the Software without restriction,
including without limitation the rights to use, copy, modify, merge, publish, distribute,
sublicense, and/or sell copies of the Software, and to permit persons to whom the Software is
furnished to do so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in all copies or
substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT
NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND
NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES
OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN
CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.)";

}  // namespace

std::optional<ThreeJs> loadThreeJs(const std::filesystem::path& dir, std::string& missing) {
  ThreeJs out;
  out.notice = kNotice;
  for (const char* name : kScripts) {
    const std::filesystem::path p = dir / name;
    std::ifstream in(p, std::ios::binary);
    if (!in) {
      missing = p.string();
      return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (closesScriptElement(text.str()))
      throw UsageError(p.string() + ": contains '</script', cannot be inlined into the page");
    out.scripts.push_back(text.str());
  }
  return out;
}

}  // namespace ompl_kino_ro::cli

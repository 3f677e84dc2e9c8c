#pragma once
// Text inlined into a <script> element ends at the first "</script" (any case), so the view page
// checks every text it inlines.

#include <algorithm>
#include <cctype>
#include <string>

namespace ompl_kino_ro::cli {

/// True if `text` contains "</script" in any letter case: inlined, it would close the element early.
inline bool closesScriptElement(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("</script") != std::string::npos;
}

}  // namespace ompl_kino_ro::cli

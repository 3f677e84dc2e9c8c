// Range parsing and value formatting of planners::ParameterTable.
#include "ompl_kino_ro/planners/parameter_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace ompl_kino_ro::planners::detail {

bool rangeBounds(const std::string& range, double& lo, double& hi) {
  const std::size_t a = range.find(':');
  if (a == std::string::npos) return false;
  const std::size_t b = range.find(':', a + 1);
  const std::string hi_text = b == std::string::npos ? range.substr(a + 1) : range.substr(b + 1);
  return parseValue(range.substr(0, a), lo) && parseValue(hi_text, hi);
}

bool parseValue(const std::string& text, bool& out) {
  if (text == "1" || text == "true") {
    out = true;
    return true;
  }
  if (text == "0" || text == "false") {
    out = false;
    return true;
  }
  return false;
}

bool parseValue(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parseValue(const std::string& text, int& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || v < -2147483647L || v > 2147483647L) return false;
  out = static_cast<int>(v);
  return true;
}

bool parseValue(const std::string& text, unsigned long& out) {
  if (text.empty() || text[0] == '-') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size()) return false;
  out = v;
  return true;
}

bool parseValue(const std::string& text, std::string& out) {
  if (text.empty()) return false;
  out = text;
  return true;
}

bool inList(const std::string& range, const std::string& value) {
  if (range.empty()) return true;
  std::size_t begin = 0;
  while (begin <= range.size()) {
    const std::size_t end = std::min(range.find(',', begin), range.size());
    if (range.compare(begin, end - begin, value) == 0 && end - begin == value.size()) return true;
    begin = end + 1;
  }
  return false;
}

std::string formatValue(bool v) { return v ? "1" : "0"; }
std::string formatValue(int v) { return std::to_string(v); }
std::string formatValue(unsigned long v) { return std::to_string(v); }
std::string formatValue(const std::string& v) { return v; }
std::string formatValue(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace ompl_kino_ro::planners::detail

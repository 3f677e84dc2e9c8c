#pragma once
// Command-line pieces the planner-study programs share: comma lists and repeatable
// `--set name=value` planner parameters.
#include <ompl/base/Planner.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace okr_eval {

using NameValues = std::vector<std::pair<std::string, std::string>>;

/// "a,b,,c" -> {"a", "b", "c"}.
inline std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

/// Appends `kv` ("name=value") to `out`; false (and nothing appended) without an '='.
inline bool addNameValue(const std::string& kv, NameValues& out) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos) return false;
  out.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  return true;
}

/// Sets every `--set` parameter on the planner; an unknown name or a bad value ends the program
/// with exit status 2 and says which.
inline void applyPlannerParams(ompl::base::Planner& planner, const NameValues& params) {
  for (const auto& [k, v] : params)
    if (!planner.params().setParam(k, v)) {
      std::fprintf(stderr, "unknown planner parameter or bad value: %s=%s\n", k.c_str(), v.c_str());
      std::exit(2);
    }
}

}  // namespace okr_eval

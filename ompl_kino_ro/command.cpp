#include "command.h"

#include <cmath>
#include <sstream>

namespace ompl_kino_ro::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

Args::Args(int argc, char** argv, const std::vector<std::string>& boolean_flags) {
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string key = a.substr(2);
      const auto eq = key.find('=');
      if (eq != std::string::npos) {
        values_[key.substr(0, eq)] = key.substr(eq + 1);
        all_values_[key.substr(0, eq)].push_back(key.substr(eq + 1));
        continue;
      }
      bool isBool = false;
      for (const auto& b : boolean_flags) isBool = isBool || b == key;
      if (isBool) {
        values_[key] = "1";
      } else {
        if (i + 1 >= argc) throw UsageError("--" + key + " needs a value");
        values_[key] = argv[++i];
        all_values_[key].push_back(values_[key]);
      }
    } else {
      positionals_.push_back(a);
    }
  }
}

std::string Args::get(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

std::string Args::require(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw UsageError("missing --" + key);
  return it->second;
}

std::vector<std::string> Args::getAll(const std::string& key) const {
  const auto it = all_values_.find(key);
  return it == all_values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::getDouble(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const std::string s = get(key, "");
  try {
    std::size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw UsageError("--" + key + " expects a finite number, got '" + s + "'");
  }
}

long Args::getInt(const std::string& key, long fallback) const {
  if (!has(key)) return fallback;
  const std::string s = get(key, "");
  try {
    std::size_t pos = 0;
    const long v = std::stol(s, &pos);
    if (pos != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw UsageError("--" + key + " expects an integer, got '" + s + "'");
  }
}

std::vector<double> Args::getTriple(const std::string& key) const {
  const std::string s = require(key);
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t pos = 0;
      const double v = std::stod(item, &pos);
      if (pos != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw UsageError("--" + key + " expects x,y,z with finite numbers, got '" + s + "'");
    }
  }
  if (out.size() != 3) throw UsageError("--" + key + " expects three numbers x,y,z, got '" + s + "'");
  return out;
}

void Args::rejectUnknown(const std::vector<std::string>& known) const {
  for (const auto& [k, v] : values_) {
    bool ok = false;
    for (const auto& n : known) ok = ok || n == k;
    if (!ok) throw UsageError("unknown option --" + k);
  }
}

}  // namespace ompl_kino_ro::cli

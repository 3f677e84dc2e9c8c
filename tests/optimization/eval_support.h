#pragma once
// Small helpers shared by the optimization evaluation programs (benchmarks/eval/optimization_*.cpp):
// summary statistics and `--key value` argument parsing.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace okr_test {

struct Summary {
  std::size_t n = 0;
  double mean = 0, median = 0, p90 = 0, min = 0, max = 0;
};

inline Summary summarize(std::vector<double> v) {
  Summary s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  auto q = [&](double p) {
    const double x = p * double(v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(x));
    const double f = x - double(i);
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
  };
  s.median = q(0.5);
  s.p90 = q(0.9);
  s.min = v.front();
  s.max = v.back();
  return s;
}

/// `--key value` and `--flag` arguments; unknown keys are an error (the message lists the known ones).
class Args {
 public:
  Args(int argc, char** argv, std::map<std::string, std::string> defaults) : values_(std::move(defaults)) {
    for (int i = 1; i < argc; ++i) {
      std::string k = argv[i];
      if (k == "--help" || k == "-h") throw std::invalid_argument(usage());
      if (k.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + k + "'\n" + usage());
      k = k.substr(2);
      if (!values_.count(k)) throw std::invalid_argument("unknown option --" + k + "\n" + usage());
      if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
        values_[k] = argv[++i];
      else
        values_[k] = "1";
    }
  }
  std::string str(const std::string& k) const { return values_.at(k); }
  double num(const std::string& k) const { return std::stod(values_.at(k)); }
  long integer(const std::string& k) const { return std::stol(values_.at(k)); }
  std::vector<std::string> list(const std::string& k) const {
    std::vector<std::string> out;
    std::stringstream ss(values_.at(k));
    for (std::string item; std::getline(ss, item, ',');)
      if (!item.empty()) out.push_back(item);
    return out;
  }
  std::string usage() const {
    std::string u = "options (default):";
    for (const auto& [k, v] : values_) u += "\n  --" + k + " (" + v + ")";
    return u;
  }

 private:
  std::map<std::string, std::string> values_;
};

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace okr_test

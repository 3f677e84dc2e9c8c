#include "script_locator.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace ompl_kino_ro::cli {

namespace fs = std::filesystem;

fs::path findScript(const std::string& file_name, const std::string& explicit_path) {
  if (!explicit_path.empty()) return explicit_path;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path prefix = exe.parent_path().parent_path();              // <install prefix> or <build>
    candidates.push_back(prefix / "share" / "ompl_kino_ro" / file_name);  // an installed tool's own copy
    std::ifstream cache(prefix / "CMakeCache.txt");
    const std::string key = "ompl_kino_ro_SOURCE_DIR:STATIC=";
    for (std::string line; std::getline(cache, line);)
      if (line.compare(0, key.size(), key) == 0)
        candidates.push_back(fs::path(line.substr(key.size())) / "scripts" / file_name);
  }
  const fs::path here(__FILE__);  // absolute in CMake builds: <sources>/ompl_kino_ro/script_locator.cpp
  if (here.is_absolute()) candidates.push_back(here.parent_path().parent_path() / "scripts" / file_name);
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return c;
  return {};
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int runShell(const std::string& command) {
  std::fflush(stdout);
  std::fflush(stderr);
  const int st = std::system(command.c_str());
  if (st == -1) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

}  // namespace ompl_kino_ro::cli

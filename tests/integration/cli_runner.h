#pragma once
// Runs the command-line tool as a user would (a child process, stdout + stderr captured) and
// gives each test a fresh scratch folder under the build tree.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace okr_test {

struct CliRun {
  int status;          ///< exit status (128 + signal if killed)
  std::string output;  ///< stdout + stderr
};

/// Runs a shell command line; stdout and stderr together in `output`.
inline CliRun shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  CliRun r{-1, ""};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

/// Runs the ompl_kino_ro tool with `args`.
inline CliRun run(const std::string& args) { return shell(std::string(OKR_CLI) + " " + args); }

inline std::filesystem::path tempDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(OKR_BINARY_DIR) / "integration_tmp" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace okr_test

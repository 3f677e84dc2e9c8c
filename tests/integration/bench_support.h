#pragma once
// Helpers of the bench and campaign tests: one value of an SQL query on a benchmark database, a file's text.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace okr_test {

/// One value (first row, first column) of an SQL query on the database, via the sqlite3 CLI.
inline std::string query(const std::filesystem::path& db, const std::string& sql) {
  const CliRun r = shell("sqlite3 '" + db.string() + "' \"" + sql + "\"");
  std::string out = r.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace okr_test

#pragma once
// The `ompl_kino_ro` command-line tool: one file per subcommand, each registering itself here.
// Names and behaviour are a stable interface, documented in docs/cli.md. Exit status 0 when the command
// ran; 2 with a one-line message on stderr for a usage error or an invalid input.

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_kino_ro::cli {

/// A usage error or an invalid input: main() prints "ompl_kino_ro <cmd>: <what>" and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parsed `--key value` / `--flag` arguments plus positionals.
class Args {
 public:
  Args(int argc, char** argv, const std::vector<std::string>& boolean_flags);
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback) const;
  std::string require(const std::string& key) const;
  /// Every value given for a repeatable `--key value`, in command-line order (get() gives the last).
  std::vector<std::string> getAll(const std::string& key) const;
  double getDouble(const std::string& key, double fallback) const;
  long getInt(const std::string& key, long fallback) const;
  /// "x,y,z" -> three finite numbers.
  std::vector<double> getTriple(const std::string& key) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// Throws UsageError naming any key not in `known`.
  void rejectUnknown(const std::vector<std::string>& known) const;

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> all_values_;
  std::vector<std::string> positionals_;
};

struct Command {
  std::string name;
  std::string summary;
  std::vector<std::string> boolean_flags;
  std::function<int(const Args&)> run;
};

std::map<std::string, Command>& registry();

/// `--margin M` (plan, fly): the planning safety margin in metres, default 0; a UsageError unless
/// M is a finite number in [0, adapters::SetupOptions::kMaxSafetyMarginM]. Defined in cmd_plan.cpp.
double marginArg(const Args& a);

/// Registers a subcommand at static-initialisation time: `static Registrar r{{...}};`.
struct Registrar {
  explicit Registrar(Command c) { registry()[c.name] = std::move(c); }
};

}  // namespace ompl_kino_ro::cli

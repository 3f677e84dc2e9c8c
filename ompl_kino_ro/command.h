#pragma once
// The `ompl_kino_ro` command-line tool: one file per subcommand, each registering itself here
// with its options declared once. The declaration drives both the parser (which options exist,
// which take a value) and `--help`. Names and behaviour are a stable interface, documented in
// docs/cli.md. Exit status 0 when the command ran (also for `--help` and `--version`); 2 with a
// one-line message on stderr for a usage error or an invalid input.

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ompl_kino_ro::cli {

/// A usage error or an invalid input: main() prints "ompl_kino_ro <cmd>: <what>" and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One `--name [VALUE]` option of a subcommand.
struct Option {
  std::string name;   ///< without the leading "--"
  std::string value;  ///< placeholder of its value in the usage ("N", "x,y,z"); empty: a flag
  std::string help;   ///< what it does, with its unit and default
};

/// Parsed `--key value` / `--key=value` / `--flag` arguments plus positionals. Only declared
/// options are accepted; an option given twice keeps its last value (all() has every one).
class Args {
 public:
  /// Throws UsageError for an undeclared option (naming the valid ones) or a missing value.
  Args(int argc, char** argv, const std::vector<Option>& options);
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback) const;
  std::string require(const std::string& key) const;
  /// Every value given for `key`, in order (empty if none).
  std::vector<std::string> all(const std::string& key) const;
  double getDouble(const std::string& key, double fallback) const;
  long getInt(const std::string& key, long fallback) const;
  /// "x,y,z" -> three finite numbers.
  std::vector<double> getTriple(const std::string& key) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positionals_;
};

struct Command {
  std::string name;
  std::string summary;   ///< one line, listed by `ompl_kino_ro --help`
  std::string synopsis;  ///< what follows the command name in the usage line(s); '\n' between forms
  std::vector<Option> options;
  std::function<int(const Args&)> run;
  std::string details;  ///< optional paragraph printed after the options by `--help`
};

std::map<std::string, Command>& registry();

/// The `--help` text of a subcommand: usage line(s), summary, options, details.
std::string usage(const Command& c);
/// The `ompl_kino_ro --help` text: every subcommand with its summary.
std::string toolUsage();
/// The whole tool: `ompl_kino_ro [--help|--version] | <command> [options]`; returns the exit status.
int dispatch(int argc, char** argv);

// Options several subcommands declare, once (shared_options.cpp).
/// `v` as printf's "%g" (defaults and ranges in help texts).
std::string numberText(double v);
/// `--scene NAME|FILE`: a built-in scene or a scene file; `extra` is appended to the help.
Option sceneOption(const std::string& extra = "");
/// `--margin M|auto`, M in [0, adapters::SetupOptions::kMaxSafetyMarginM] m, default 0; `what` it does.
Option marginOption(const std::string& what);
/// `--rho R`, > 0, default dynamics::kDefaultRho; `what` it weighs.
Option rhoOption(const std::string& what);
/// The value of `--margin M|auto` (plan, refine, fly; `fallback` without the option). M: a hard safety margin in metres
/// (the obstacles inflated by M), a UsageError unless M is a finite number in [0,
/// adapters::SetupOptions::kMaxSafetyMarginM]. auto: no hard margin; the refiner's clearance step pursues up to
/// optimization::ClearanceOptions::kAutoMarginCapM wherever the free space allows it.
struct Margin {
  double hard_m = 0.0;       ///< the obstacles are inflated by this (m)
  double soft_target_m = 0;  ///< the clearance step's target (m); 0 = off
  bool automatic() const { return soft_target_m > 0.0; }
};
Margin marginArg(const Args& a, const std::string& fallback = "0");

/// `--KEY name=value[,name=value...]` (plan --set, bench --kastar-set): planner parameters in the
/// given order; a UsageError for an item without '=' or a name. Empty if the option is absent.
std::vector<std::pair<std::string, std::string>> assignmentsArg(const Args& a, const std::string& key);

/// Sets each assignment through `set(name, value)` (a planner's setParameter); its
/// std::invalid_argument (unknown name, bad value, out of range) becomes a UsageError naming `--KEY`.
template <class Setter>
void applyAssignments(const std::vector<std::pair<std::string, std::string>>& assignments, const std::string& key,
                      Setter set) {
  for (const auto& [name, value] : assignments) {
    try {
      set(name, value);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--" + key + ": " + e.what());
    }
  }
}

/// Registers a subcommand at static-initialisation time: `static Registrar r{{...}};`.
struct Registrar {
  explicit Registrar(Command c) { registry()[c.name] = std::move(c); }
};

}  // namespace ompl_kino_ro::cli

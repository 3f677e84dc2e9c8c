// `--help` and `--version` of the command-line tool: every subcommand prints its usage on stdout
// and exits 0, and the options its help lists are exactly those its parser accepts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

using okr_test::CliRun;
using okr_test::run;
using okr_test::shell;

/// stdout only (stderr dropped), and the exit status.
CliRun runStdout(const std::string& args) { return shell(std::string(OKR_CLI) + " " + args + " 2>/dev/null"); }

/// The subcommands `ompl_kino_ro --help` lists (the indented first words under "commands:").
std::vector<std::string> listedCommands() {
  const CliRun r = runStdout("--help");
  std::vector<std::string> names;
  std::istringstream lines(r.output.substr(r.output.find("commands:")));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && !line.empty()) {
    if (line.rfind("  ", 0) != 0 || line[2] == ' ') continue;  // a wrapped summary line
    std::istringstream words(line);
    std::string name;
    words >> name;
    names.push_back(name);
  }
  return names;
}

/// The "--name" options an option list ("  --seed N   help" lines of --help, or the "valid: --a, --b"
/// of a parse error) names, without --help.
std::set<std::string> optionsIn(const std::string& text, bool help_lines) {
  std::set<std::string> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (help_lines && line.rfind("  --", 0) != 0) continue;
    for (std::size_t i = line.find("--"); i != std::string::npos; i = line.find("--", i + 2)) {
      std::size_t end = i + 2;
      while (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])) || line[end] == '-')) ++end;
      const std::string name = line.substr(i + 2, end - i - 2);
      if (!name.empty() && name != "help") out.insert(name);
      if (help_lines) break;  // the option cell is the first on its line
    }
  }
  return out;
}

TEST(CliHelp, ToolHelpListsEverySubcommandAndExitsZero) {
  for (const char* flag : {"--help", "-h", "help"}) {
    const CliRun r = runStdout(flag);
    EXPECT_EQ(r.status, 0) << flag;
    EXPECT_EQ(r.output.rfind("usage: ompl_kino_ro <command>", 0), 0u) << r.output;
  }
  const auto names = listedCommands();
  for (const char* required : {"scene", "plan", "refine", "fly", "bench", "view", "steer", "params"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required << " missing from --help";
}

TEST(CliHelp, EverySubcommandAnswersHelpOnStdoutWithExitZero) {
  const auto names = listedCommands();
  ASSERT_GE(names.size(), 6u);
  for (const auto& name : names) {
    for (const std::string& form : {name + " --help", name + " -h", "help " + name, name + " --scene forest --help"}) {
      const CliRun r = runStdout(form);
      EXPECT_EQ(r.status, 0) << form << ": " << r.output;
      EXPECT_EQ(r.output.rfind("usage: ompl_kino_ro " + name, 0), 0u) << form << ": " << r.output;
      EXPECT_NE(r.output.find("\noptions:\n"), std::string::npos) << form;
      EXPECT_NE(r.output.find("  --help"), std::string::npos) << form;
    }
    // Nothing on stderr.
    EXPECT_EQ(shell(std::string(OKR_CLI) + " " + name + " --help 2>&1 >/dev/null").output, "") << name;
  }
}

// The declaration that drives --help also drives the parser: the options an unknown option's
// error lists are exactly those of --help.
TEST(CliHelp, HelpListsExactlyTheOptionsTheParserAccepts) {
  for (const auto& name : listedCommands()) {
    const std::set<std::string> documented = optionsIn(runStdout(name + " --help").output, true);
    const CliRun bad = run(name + " --no-such-option 1");
    EXPECT_EQ(bad.status, 2) << name;
    const std::size_t valid = bad.output.find("(valid: ");
    ASSERT_NE(valid, std::string::npos) << name << ": " << bad.output;
    EXPECT_EQ(optionsIn(bad.output.substr(valid), false), documented) << name;
    EXPECT_FALSE(documented.empty()) << name;
  }
}

TEST(CliHelp, MisspelledOptionsAndCommandsGetASuggestion) {
  const CliRun opt = run("plan --scene forest --seeed 3 --out /tmp/x");
  EXPECT_EQ(opt.status, 2);
  EXPECT_NE(opt.output.find("unknown option --seeed; did you mean --seed?"), std::string::npos) << opt.output;
  const CliRun cmd = run("plna");
  EXPECT_EQ(cmd.status, 2);
  EXPECT_NE(cmd.output.find("did you mean plan?"), std::string::npos) << cmd.output;
  EXPECT_NE(cmd.output.find("commands: bench, fly, params, plan"), std::string::npos) << cmd.output;
  const CliRun flag = run("plan --refine=yes --scene forest --out /tmp/x");
  EXPECT_EQ(flag.status, 2);
  EXPECT_NE(flag.output.find("--refine is a flag and takes no value"), std::string::npos) << flag.output;
  const CliRun last = run("plan --scene");
  EXPECT_EQ(last.status, 2);
  EXPECT_NE(last.output.find("--scene needs a value (NAME|FILE)"), std::string::npos) << last.output;
}

TEST(CliHelp, VersionPrintsTheProjectVersion) {
  const CliRun r = runStdout("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, std::string("ompl_kino_ro ") + OKR_VERSION + "\n");
}

}  // namespace

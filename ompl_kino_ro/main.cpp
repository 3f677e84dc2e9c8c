// ompl_kino_ro: the command-line tool. Thin: every subcommand calls the library.
#include <exception>
#include <iostream>

#include "command.h"

int main(int argc, char** argv) {
  using namespace ompl_kino_ro::cli;
  auto& cmds = registry();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << "usage: ompl_kino_ro <command> [options]\n\ncommands:\n";
    for (const auto& [name, c] : cmds) std::cout << "  " << name << "  " << c.summary << "\n";
    std::cout << "\nSee docs/cli.md for every option and output format.\n";
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const auto it = cmds.find(name);
  if (it == cmds.end()) {
    std::cerr << "ompl_kino_ro: unknown command '" << name << "' (try --help)\n";
    return 2;
  }
  try {
    const Args args(argc - 2, argv + 2, it->second.boolean_flags);
    return it->second.run(args);
  } catch (const UsageError& e) {
    std::cerr << "ompl_kino_ro " << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ompl_kino_ro " << name << ": " << e.what() << "\n";
    return 2;
  }
}

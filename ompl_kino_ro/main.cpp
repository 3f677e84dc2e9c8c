// ompl_kino_ro: the command-line tool. Thin: every subcommand calls the library; the framework
// (command.h) parses the options each subcommand declares and answers --help and --version.
#include "command.h"

int main(int argc, char** argv) { return ompl_kino_ro::cli::dispatch(argc, argv); }

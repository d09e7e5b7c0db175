/// \file CommandLineChecks.cpp
#include "app/CommandLineChecks.hpp"

#include <iostream>
#include <string>

#include "rotorsweep/BuildInfo.hpp"

namespace rotorsweep::app {

void add_version_flag(CLI::App& cli) {
  cli.set_version_flag("--version", std::string("rotorsweep ") + build::kVersion);
}

int refuse_unknown_command(const CLI::App& cli, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return -1;
  const std::string name = argv[1];
  std::string names;
  for (const CLI::App* sub : cli.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == name) return -1;
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  std::cerr << "rotorsweep: unknown command \"" << name << "\" (commands: " << names
            << "; rotorsweep --help)\n";
  return 2;
}

}  // namespace rotorsweep::app

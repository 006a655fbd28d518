// The eomc command: a thin main over run_cli (inside MPI when launched by mpirun).
#include <iostream>

#include "commands/cli.hpp"
#include "analysis/ranks.hpp"

int main(int argc, char** argv) {
  eomc::Ranks::start(&argc, &argv);
  int code = eomc::run_cli(argc, argv, std::cout, std::cerr);
  eomc::Ranks::finish();
  return code;
}

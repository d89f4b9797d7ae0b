// `hipbot solve`.
#include "experiments/cli/commands.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "experiments/solve_json.h"

namespace hipbot::cli {

Command add_solve_command(CLI::App& app) {
  struct Options {
    std::string file = "-";
    int repeat = 1;
  };
  auto o = std::make_shared<Options>();
  auto* solve = app.add_subcommand("solve", "Solve one OT problem given as JSON (README.md)");
  solve->add_option("file", o->file, "problem file, or - for standard input");
  solve->add_option("--repeat", o->repeat, "solve N times; time_s is the fastest")->check(CLI::Range(1, 1000000));
  return {solve, [o] {
            if (o->file == "-") return experiments::run_solve(std::cin, std::cout, std::cerr, o->repeat);
            std::ifstream in(o->file);
            if (!in) {
              std::cerr << "file: cannot open '" << o->file << "'\n";
              return 2;
            }
            return experiments::run_solve(in, std::cout, std::cerr, o->repeat);
          }};
}
}  // namespace hipbot::cli

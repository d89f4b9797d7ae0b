// `hipbot agree`: recorded OT problems solved by every solver, compared (experiments/agreement.h).
#include "experiments/cli/commands.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "experiments/agreement.h"

namespace hipbot::cli {

Command add_agree_command(CLI::App& app) {
  struct Options {
    std::string file;
    std::vector<std::string> solvers;
  };
  auto o = std::make_shared<Options>();
  auto* agree = app.add_subcommand("agree", "Solve recorded OT problems with every solver; compare");
  agree->add_option("file", o->file, "JSON lines from hipbot run --record-costs (or -)")->required();
  agree->add_option("--solvers", o->solvers, "only these solvers (default: all available)")->delimiter(',');
  return {agree, [o] {
            try {
              std::ifstream file(o->file);
              if (o->file != "-" && !file) {
                std::cerr << "file: cannot open '" << o->file << "'\n";
                return 2;
              }
              const auto problems = experiments::read_problem_lines(o->file == "-" ? std::cin : file);
              experiments::print_agreement(experiments::agree(problems, o->solvers), std::cout);
              return 0;
            } catch (const experiments::InputError& error) {
              std::cerr << error.what() << '\n';
              return 2;
            }
          }};
}

}  // namespace hipbot::cli

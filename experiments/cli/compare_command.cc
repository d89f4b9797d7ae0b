// `hipbot compare`.
#include "experiments/cli/commands.h"

#include <cstdint>
#include <iostream>
#include <memory>

#include "experiments/solver_comparison.h"

namespace hipbot::cli {

Command add_compare_command(CLI::App& app) {
  struct Options {
    std::uint64_t seed = 7;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* compare = app.add_subcommand("compare", "Every solver on a fixed set of seeded problems");
  compare->add_option("--seed", o->seed, "seed of the random problems");
  compare->add_flag("--json", o->json, "one JSON array of rows instead of the table");
  return {compare, [o] {
            const auto rows = experiments::run_comparison(experiments::default_comparison_cases(o->seed));
            if (o->json) {
              std::cout << experiments::comparison_json(rows).dump() << '\n';
            } else {
              experiments::print_comparison(rows, std::cout);
            }
            return 0;
          }};
}
}  // namespace hipbot::cli

// `hipbot compare`.
#include "experiments/cli/commands.h"

#include <cstdint>
#include <iostream>
#include <memory>

#include "experiments/solver_comparison.h"

namespace hipbot::cli {

Command add_compare_command(CLI::App& app) {
  auto seed = std::make_shared<std::uint64_t>(7);
  auto* compare = app.add_subcommand("compare", "Every solver on a fixed set of seeded problems");
  compare->add_option("--seed", *seed, "seed of the random problems");
  return {compare, [seed] {
            experiments::print_comparison(experiments::run_comparison(experiments::default_comparison_cases(*seed)),
                                          std::cout);
            return 0;
          }};
}
}  // namespace hipbot::cli

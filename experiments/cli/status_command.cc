// `hipbot status`: how far a sweep is (experiments/slurm.h).
#include "experiments/cli/commands.h"

#include <iostream>
#include <memory>
#include <string>

#include "experiments/slurm.h"

namespace hipbot::cli {

Command add_status_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* status = app.add_subcommand("status", "Episodes done per shard and the Slurm jobs of a sweep folder");
  status->add_option("dir", *dir, "a results folder or a --slurm sweep's folder")->required();
  return {status, [dir] {
            try {
              return experiments::print_sweep_status(*dir, std::cout);
            } catch (const experiments::ConfigError& error) {
              std::cerr << error.what() << '\n';
              return 2;
            }
          }};
}

}  // namespace hipbot::cli

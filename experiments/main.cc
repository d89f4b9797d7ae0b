// hipbot: the command-line tool. Each subcommand is one file in experiments/cli/.
#include <CLI/CLI.hpp>

#include <vector>

#include "experiments/build_info.h"
#include "experiments/cli/commands.h"

int main(int argc, char** argv) {
  using namespace hipbot::cli;
  CLI::App app{"hipbot: hierarchical policy blending as optimal transport"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hipbot " + hipbot::experiments::build_version() + " (commit " +
                                        hipbot::experiments::build_commit() + ")");
  const std::vector<Command> commands{
      add_solve_command(app),      add_solvers_command(app), add_compare_command(app),
      add_run_command(app),        add_worlds_command(app),  add_blenders_command(app),
      add_config_command(app),     add_experiment_command(app), add_agree_command(app),
      add_report_command(app),     add_merge_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // Help and version exit 0; every usage error is invalid input: exit code 2.
    return app.exit(error) == 0 ? 0 : 2;
  }
  for (const auto& [subcommand, action] : commands) {
    if (*subcommand) return action();
  }
  return 2;  // unreachable: require_subcommand(1)
}

// `hipbot report`: the tables of a results folder (experiments/sweep.h).
#include "experiments/cli/commands.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "experiments/sweep.h"

namespace hipbot::cli {

Command add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* report = app.add_subcommand("report", "Tables of an experiment folder (writes DIR/report.md)");
  report->add_option("dir", *dir, "experiment output folder")->required();
  return {report, [dir] {
            try {
              const std::string table = experiments::report_markdown(experiments::read_results(*dir + "/results.jsonl"));
              std::ofstream(*dir + "/report.md") << table;
              std::cout << table;
              return 0;
            } catch (const experiments::ConfigError& error) {
              std::cerr << error.what() << '\n';
              return 2;
            }
          }};
}

}  // namespace hipbot::cli

// `hipbot report`: the tables of a results folder (experiments/results_folder.h).
#include "experiments/cli/commands.h"

#include <iostream>
#include <memory>
#include <string>

#include "experiments/output_files.h"
#include "experiments/results_folder.h"

namespace hipbot::cli {

Command add_report_command(CLI::App& app) {
  struct Options {
    std::string dir;
    bool json = false, csv = false;
  };
  auto o = std::make_shared<Options>();
  auto* report = app.add_subcommand("report", "Tables of an experiment folder (writes DIR/report.md)");
  report->add_option("dir", o->dir, "experiment output folder")->required();
  auto* as_json = report->add_flag("--json", o->json, "print the report as one JSON object instead");
  report->add_flag("--csv", o->csv, "print the table as CSV instead")->excludes(as_json);
  return {report, [o] {
            try {
              const experiments::FolderContents folder = experiments::read_folder(o->dir, "dir");
              if (folder.rows.rows.empty()) {
                std::cerr << "dir: '" << o->dir << "' holds no rows yet\n";
                return 2;
              }
              const std::string document = experiments::report_document(folder);
              experiments::write_file_atomically(o->dir + "/report.md", document, "report");
              if (o->json) {
                std::cout << experiments::report_json(folder).dump() << '\n';
              } else if (o->csv) {
                std::cout << experiments::report_csv(folder);
              } else {
                std::cout << document;
              }
              return 0;
            } catch (const experiments::ConfigError& error) {
              std::cerr << error.what() << '\n';
              return 2;
            }
          }};
}

}  // namespace hipbot::cli

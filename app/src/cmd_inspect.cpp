// speechface inspect DIR [--json]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "capture/take.h"
#include "commands.h"
#include "take_report.h"

namespace speechface::app {
namespace {

struct InspectArgs {
  std::string dir;
  bool json = false;
};

void run_inspect(const InspectArgs& a) {
  const capture::TakeSummary s = capture::TakeReader(a.dir).summarize();
  if (a.json) {
    std::printf("%s\n", take_summary_json(s).dump(2).c_str());
  } else {
    print_take_summary(stdout, s);
  }
}

}  // namespace

void register_inspect(CLI::App& app) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* c = app.add_subcommand(
      "inspect",
      "What a take holds: frames per camera, pairs, missing frames with reasons, audio, drift.\n"
      "Example: speechface inspect takes/t1 --json");
  c->add_option("dir", args->dir, "Take directory")->required();
  c->add_flag("--json", args->json, "Print JSON instead of text");
  c->callback([args] { run_inspect(*args); });
}

}  // namespace speechface::app

// speechface: speech-driven facial animation, from capture to live lip-sync
// (Kakumanu et al., "Speech Driven Facial Animation", PUI 2001).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands.h"
#include "memory_policy.h"

int main(int argc, char** argv) {
  speechface::app::keep_freed_memory_for_reuse();
  CLI::App app{
      "speechface: speech-driven facial animation (Kakumanu et al., PUI 2001).\n"
      "Run `speechface CMD --help` for the options of a command.",
      "speechface"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "speechface 0.1.0");
  speechface::app::register_start(app);
  speechface::app::register_features(app);
  speechface::app::register_train(app);
  speechface::app::register_evaluate(app);
  speechface::app::register_predict(app);
  speechface::app::register_demo_corpus(app);
  speechface::app::register_import_mocha(app);
  speechface::app::register_record(app);
  speechface::app::register_inspect(app);
  speechface::app::register_export(app);
  speechface::app::register_devices(app);
  speechface::app::register_calibrate(app);
  speechface::app::register_track(app);
  speechface::app::register_render(app);
  speechface::app::register_panel(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speechface: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

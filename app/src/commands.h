// The subcommands of `speechface`. Each register_* adds one subcommand with
// its options and callback to the application; the callbacks throw on error
// with a message that says what to do, and main() reports it.
#pragma once

namespace CLI {
class App;
}

namespace speechface::app {

void register_features(CLI::App& app);
void register_train(CLI::App& app);
void register_evaluate(CLI::App& app);
void register_predict(CLI::App& app);
void register_demo_corpus(CLI::App& app);
void register_import_mocha(CLI::App& app);
void register_start(CLI::App& app);
void register_record(CLI::App& app);
void register_inspect(CLI::App& app);
void register_export(CLI::App& app);
void register_devices(CLI::App& app);
void register_track(CLI::App& app);
void register_calibrate(CLI::App& app);
void register_render(CLI::App& app);
void register_panel(CLI::App& app);

}  // namespace speechface::app

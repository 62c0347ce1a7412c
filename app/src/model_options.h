// Command-line options that set ModelSettings, shared by train and evaluate.
#pragma once

#include <string>

#include "audio/model.h"

namespace CLI {
class App;
}

namespace speechface::app {

struct ModelOptions {
  std::string features = "pcbf";
  int context = 5;
  int step = 5;
  bool causal = false;
  std::string f0_window = "trailing";
  int k = 1;
  double smooth_ms = 50.0;
  std::string index = "auto";
  int checks = 1024;

  // Adds --features, --context, --step, --causal, --f0-window, --k, --smooth-ms, --index, --checks.
  void add_to(CLI::App& command);
  // Checked settings; throws with the option's name on a bad value.
  audio::ModelSettings settings() const;
};

}  // namespace speechface::app

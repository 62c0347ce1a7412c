// speechface predict MODEL IN.wav --out TRAJ.csv
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "audio/features.h"
#include "audio/model_file.h"
#include "audio/sound_file.h"
#include "audio/trajectory.h"
#include "commands.h"

namespace speechface::app {
namespace {

struct PredictArgs {
  std::string model;
  std::string input;
  std::string out;
};

void run_predict(const PredictArgs& a) {
  const audio::Predictor predictor(audio::load_model(a.model));
  const audio::ModelSettings& s = predictor.model().settings;
  audio::FeatureExtractor extractor(s.features);
  const audio::Waveform wave = audio::read_speech(a.input, s.features.sample_rate_hz);
  const audio::Matrix features = extractor.compute(wave.samples).values;
  if (features.rows == 0) {
    throw std::runtime_error(a.input + ": shorter than one 1/60 s block; nothing to predict");
  }
  const audio::Matrix v = predictor.predict(features);
  std::vector<double> t(v.rows);
  for (size_t k = 0; k < t.size(); ++k) t[k] = extractor.grid().center_s(static_cast<int64_t>(k));
  audio::write_trajectory_csv(a.out, predictor.model().param_names, t, v);
  std::printf("%s: %zu frames predicted with %s -> %s\n", a.input.c_str(), v.rows,
              s.describe().c_str(), a.out.c_str());
}

}  // namespace

void register_predict(CLI::App& app) {
  auto args = std::make_shared<PredictArgs>();
  CLI::App* c =
      app.add_subcommand("predict",
                         "Predict lip trajectories from speech with a trained model.\n"
                         "Example: speechface predict speaker.model new.wav --out new_lips.csv");
  c->add_option("model", args->model, "Model file from `speechface train`")->required();
  c->add_option("input", args->input, "Sound file")->required()->check(CLI::ExistingFile);
  c->add_option("--out", args->out, "Trajectory CSV to write (t_s,<parameters>)")->required();
  c->callback([args] { run_predict(*args); });
}

}  // namespace speechface::app

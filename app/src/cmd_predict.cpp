// speechface predict MODEL IN.wav --out TRAJ.csv
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "audio/features.h"
#include "audio/model_file.h"
#include "audio/sound_file.h"
#include "audio/trajectory.h"
#include "commands.h"
#include "render/face_model.h"
#include "render/fap_file.h"
#include "render/lip_faps.h"

namespace speechface::app {
namespace {

struct PredictArgs {
  std::string model;
  std::string input;
  std::string out;
  std::string fap;
};

// v1..v4 by name (a missing one is 0: MOCHA has no lip width) to FAPs in the
// built-in face's FAP units; the lower lip rides the jaw one to one, the
// convention for files meant for any MPEG-4 player (render/lip_faps.h).
void write_fap(const std::string& path, const std::vector<std::string>& names,
               const audio::Matrix& v, double fps) {
  const render::FaceModel face = render::make_default_face();
  render::FapSequence seq;
  seq.name = "speechface";
  seq.fps = fps;
  int col[4] = {-1, -1, -1, -1};
  for (size_t c = 0; c < names.size(); ++c) {
    for (int p = 0; p < 4; ++p) {
      if (names[c] == "v" + std::to_string(p + 1)) col[p] = static_cast<int>(c);
    }
  }
  if (col[1] < 0 && col[2] < 0 && col[3] < 0) {
    throw std::runtime_error("--fap needs parameters named v1..v4; this model predicts other ones");
  }
  for (size_t k = 0; k < v.rows; ++k) {
    std::array<double, 4> lips{};
    for (int p = 0; p < 4; ++p)
      lips[static_cast<size_t>(p)] = col[p] >= 0 ? v.at(k, static_cast<size_t>(col[p])) : 0.0;
    seq.frames.push_back(render::lips_to_faps(lips, face.fapu, static_cast<int>(k)));
  }
  render::write_fap_file(path, seq);
}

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
  if (!a.out.empty()) audio::write_trajectory_csv(a.out, predictor.model().param_names, t, v);
  if (!a.fap.empty()) write_fap(a.fap, predictor.model().param_names, v, s.features.blocks_per_s);
  std::printf("%s: %zu frames predicted with %s -> %s%s%s\n", a.input.c_str(), v.rows,
              s.describe().c_str(), a.out.c_str(), a.out.empty() || a.fap.empty() ? "" : " and ",
              a.fap.c_str());
}

}  // namespace

void register_predict(CLI::App& app) {
  auto args = std::make_shared<PredictArgs>();
  CLI::App* c = app.add_subcommand(
      "predict",
      "Predict lip trajectories from speech with a trained model.\n"
      "Example: speechface predict speaker.model new.wav --out new_lips.csv --fap new.fap");
  c->add_option("model", args->model, "Model file from `speechface train`")->required();
  c->add_option("input", args->input, "Sound file")->required()->check(CLI::ExistingFile);
  c->add_option("--out", args->out, "Trajectory CSV to write (t_s,<parameters>)");
  c->add_option("--fap", args->fap,
                "Also (or instead) an MPEG-4 FAP file of the prediction, at 60 fps");
  c->callback([args] {
    if (args->out.empty() && args->fap.empty()) throw CLI::RequiredError("--out or --fap");
    run_predict(*args);
  });
}

}  // namespace speechface::app

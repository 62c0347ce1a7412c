// speechface start: the built-in default. With a display, the operator panel on
// the simulated rig (live lip-sync from the first second). Without one (or with
// --headless) a walk through the offline pipeline on the simulated speaker:
// demo corpus, held-out evaluation (Table 2 layout), a trained model, a
// prediction for a new sentence.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "assets.h"
#include "audio/corpus.h"
#include "audio/features.h"
#include "audio/model_file.h"
#include "audio/simulated_speaker.h"
#include "audio/sound_file.h"
#include "audio/trajectory.h"
#include "capture/sentence_script.h"
#include "commands.h"
#include "corpus_evaluation.h"
#include "panel_app.h"
#include "panel_window.h"

namespace speechface::app {
namespace {

struct StartArgs {
  std::string workdir;
  bool headless = false;
};

void run_walkthrough(const StartArgs& a) {
  const std::filesystem::path dir =
      a.workdir.empty() ? cache_dir() / "demo" : std::filesystem::path(a.workdir);
  const auto corpus_dir = dir / "corpus";
  if (!std::filesystem::exists(corpus_dir / "takes.csv")) {
    std::printf(
        "Making the demo corpus: the paper's 5 sentences x 5 repetitions, spoken by the "
        "simulated speaker (espeak-ng + coarticulation model) ...\n");
    audio::DemoCorpusOptions o;
    o.sentences = capture::read_sentence_script(asset_path("scripts/paper_timit5.txt"));
    audio::write_demo_corpus(corpus_dir, o);
  }
  std::printf("Corpus: %s\n\nHeld-out evaluation, one repetition at a time (paper §4):\n\n",
              corpus_dir.c_str());
  const audio::Corpus corpus = audio::open_corpus(corpus_dir);
  const audio::ModelSettings paper;  // every default is the paper's
  print_table(stdout, evaluate_corpus(corpus, paper, /*compare=*/true));

  const auto takes = audio::load_corpus(corpus, paper.features);
  std::vector<audio::TrainingTake> train;
  for (const auto& t : takes) train.push_back({t.features, t.targets});
  audio::Model model =
      audio::train_model(train, paper, takes.front().feature_names, takes.front().param_names);
  const auto model_path = dir / "demo.model";
  audio::save_model(model, model_path);

  // A sentence the model never heard.
  const std::string sentence = "Speech drives the face of the animated speaker.";
  const audio::SimulatedTake fresh = audio::simulate_take(sentence, audio::repetition_style(9, 3));
  audio::write_wav(dir / "new_sentence.wav", fresh.audio, fresh.sample_rate_hz);
  const audio::Predictor predictor(std::move(model));
  audio::FeatureExtractor extractor(paper.features);
  const audio::Matrix v = predictor.predict(extractor.compute(fresh.audio).values);
  std::vector<double> t(v.rows);
  for (size_t k = 0; k < t.size(); ++k) t[k] = extractor.grid().center_s(static_cast<int64_t>(k));
  audio::write_trajectory_csv(dir / "new_sentence_lips.csv", predictor.model().param_names, t, v);
  std::printf("\nTrained %s on all %zu takes -> %s\n", paper.describe().c_str(), takes.size(),
              model_path.c_str());
  std::printf("Predicted v1..v4 for a new sentence (\"%s\"): %zu frames -> %s\n", sentence.c_str(),
              v.rows, (dir / "new_sentence_lips.csv").c_str());
  std::printf("\nNext: speechface evaluate %s --compare --plot fig3.png\n", corpus_dir.c_str());
}

void run_start(const StartArgs& a) {
  if (!a.headless && display_available()) {
    PanelAppOptions o;  // the simulated rig: two virtual cameras and the simulated speaker
    o.live.session_dir = default_session_dir();
    std::printf("The operator panel on the simulated rig; takes and models go to %s\n",
                o.live.session_dir.c_str());
    std::fflush(stdout);
    if (const int r = run_panel(o)) std::exit(r);
    return;
  }
  if (!a.headless)
    std::printf(
        "No display here, so no panel: the offline pipeline instead. To see the panel on a "
        "headless machine: xvfb-run -a speechface demo --screenshot panel.png\n\n");
  run_walkthrough(a);
}

}  // namespace

void register_start(CLI::App& app) {
  auto args = std::make_shared<StartArgs>();
  CLI::App* c = app.add_subcommand(
      "start",
      "The built-in default (no hardware needed): the operator panel on the simulated rig, "
      "or without a display the offline pipeline on the simulated speaker.\n"
      "Example: speechface start");
  c->add_flag("--headless", args->headless,
              "The offline pipeline in the terminal, even when there is a display");
  c->add_option("--workdir", args->workdir,
                "Where the demo corpus and model go (default: ~/.cache/speechface/demo)");
  c->callback([args] { run_start(*args); });
}

}  // namespace speechface::app

// speechface train CORPUS --out MODEL [model options]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "audio/corpus.h"
#include "audio/model_file.h"
#include "commands.h"
#include "model_building.h"
#include "model_options.h"

namespace speechface::app {
namespace {

struct TrainArgs {
  std::string corpus;
  std::string out;
  ModelOptions model;
  std::vector<std::string> leave_out;
};

void run_train(const TrainArgs& a) {
  const audio::ModelSettings settings = a.model.settings();
  const audio::Corpus corpus =
      open_chosen_corpus(a.corpus, {a.leave_out.begin(), a.leave_out.end()}, true);
  const std::vector<audio::TakeData> takes = audio::load_corpus(corpus, settings.features);
  std::vector<audio::TrainingTake> train;
  for (const auto& t : takes) train.push_back({t.features, t.targets});
  audio::Model model =
      audio::train_model(train, settings, takes.front().feature_names, takes.front().param_names);
  const audio::Predictor predictor(model);  // builds the index once: proves the table is usable
  audio::save_model(model, a.out);
  std::printf(
      "trained %s on %zu takes: %zu table rows of %zu values -> %zu parameters (%s); "
      "index %s\nwrote %s\n",
      settings.describe().c_str(), takes.size(), model.inputs.rows, model.inputs.cols,
      model.outputs.cols, a.corpus.c_str(),
      std::string(audio::to_string(predictor.index_kind())).c_str(), a.out.c_str());
}

}  // namespace

void register_train(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* c = app.add_subcommand("train",
                                   "Build the nearest-neighbour model of §3.3 from a corpus.\n"
                                   "Example: speechface train corpus/ --out speaker.model");
  c->add_option("corpus", args->corpus, "Corpus directory (takes.csv, <take>.wav, <take>.csv)")
      ->required();
  c->add_option("--out", args->out, "Model file to write")->required();
  args->model.add_to(*c);
  c->add_option(
      "--leave-out", args->leave_out,
      "Takes (ids in takes.csv) not to train on, as the panel's Model tab leaves them out");
  c->callback([args] { run_train(*args); });
}

}  // namespace speechface::app

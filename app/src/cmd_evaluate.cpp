// speechface evaluate CORPUS [model options] [--json OUT] [--plot OUT.png] [--compare]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>

#include "audio/corpus.h"
#include "audio/evaluation.h"
#include "commands.h"
#include "corpus_evaluation.h"
#include "evaluation_report.h"
#include "model_building.h"
#include "model_options.h"
#include "trajectory_plot.h"

namespace speechface::app {
namespace {

struct EvaluateArgs {
  std::string corpus;
  ModelOptions model;
  std::string folds = "repetition";
  std::string json;
  std::string plot;
  bool compare = false;
  std::vector<std::string> leave_out;
};

void run_evaluate(const EvaluateArgs& a) {
  const audio::ModelSettings settings = a.model.settings();
  const audio::Corpus corpus =
      open_chosen_corpus(a.corpus, {a.leave_out.begin(), a.leave_out.end()}, true);
  const std::vector<LabelledEvaluation> results = evaluate_corpus(corpus, settings, a.compare);
  print_table(stdout, results);

  if (!a.json.empty()) {
    nlohmann::json j = evaluation_json(results.front().evaluation);
    if (a.compare) {
      j["compare"] = nlohmann::json::array();
      for (const auto& r : results) {
        nlohmann::json run = evaluation_json(r.evaluation);
        run["label"] = r.label;
        j["compare"].push_back(run);
      }
    }
    std::ofstream out(a.json);
    out << j.dump(2) << '\n';
    if (!out) throw std::runtime_error(a.json + ": cannot write the JSON report");
    std::printf("wrote %s\n", a.json.c_str());
  }
  if (!a.plot.empty()) {
    // Figure 3: the takes of the first held-out repetition.
    const audio::Evaluation& ev = results.front().evaluation;
    std::vector<audio::TakePrediction> first_fold;
    for (const auto& t : ev.takes) {
      if (t.repetition == ev.takes.front().repetition) first_fold.push_back(t);
    }
    plot_predictions(first_fold, ev.param_names, a.plot);
    std::printf("wrote %s (%zu takes of repetition %d)\n", a.plot.c_str(), first_fold.size(),
                ev.takes.front().repetition);
  }
}

}  // namespace

void register_evaluate(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* c = app.add_subcommand(
      "evaluate",
      "Held-out evaluation as in §4: normalised MSE and correlation per parameter (Table 2).\n"
      "Example: speechface evaluate corpus/ --compare --json eval.json --plot fig3.png");
  c->add_option("corpus", args->corpus, "Corpus directory")->required();
  args->model.add_to(*c);
  c->add_option("--folds", args->folds, "Hold out one repetition at a time and train on the rest")
      ->check(CLI::IsMember({"repetition"}))
      ->capture_default_str();
  c->add_option("--json", args->json, "Write the scores as JSON");
  c->add_option("--plot", args->plot, "Draw predicted against true trajectories (PNG, Figure 3)");
  c->add_option(
      "--leave-out", args->leave_out,
      "Takes (ids in takes.csv) neither trained on nor held out, as the panel's Model tab "
      "leaves them out");
  c->add_flag("--compare", args->compare,
              "Side by side: PCBF and LPC, each with the delay line and without (context 0)");
  c->callback([args] { run_evaluate(*args); });
}

}  // namespace speechface::app

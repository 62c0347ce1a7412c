#include "audio/evaluation.h"

#include <set>
#include <stdexcept>

#include "capture/stop.h"

namespace speechface::audio {

Evaluation cross_validate_by_repetition(const std::vector<TakeData>& takes,
                                        const ModelSettings& settings, std::stop_token stop) {
  if (takes.empty()) throw std::invalid_argument("evaluation: the corpus holds no takes");
  std::set<int> repetitions;
  for (const auto& t : takes) repetitions.insert(t.repetition);
  if (repetitions.size() < 2) {
    throw std::invalid_argument(
        "evaluation by repetition needs takes of at least two repetitions (column 'repetition' "
        "in takes.csv); this corpus has only " +
        std::to_string(repetitions.size()));
  }
  Evaluation ev;
  ev.settings = settings;
  ev.param_names = takes.front().param_names;
  Matrix all_pred, all_truth;
  for (int held_out : repetitions) {
    capture::stop_if_asked(stop, "before holding out repetition ", std::to_string(held_out));
    std::vector<TrainingTake> train;
    for (const auto& t : takes) {
      if (t.repetition != held_out) train.push_back({t.features, t.targets});
    }
    const Predictor predictor(
        train_model(train, settings, takes.front().feature_names, ev.param_names));
    ev.training_rows = predictor.model().inputs.rows;
    for (const auto& t : takes) {
      if (t.repetition != held_out) continue;
      TakePrediction p{t.id, t.repetition, t.t_s, predictor.predict(t.features), t.targets};
      all_pred.append_rows(p.predicted);
      all_truth.append_rows(p.truth);
      ev.takes.push_back(std::move(p));
    }
    ++ev.folds;
  }
  ev.params = score_parameters(all_pred, all_truth, ev.param_names);
  for (const auto& s : ev.params) {
    ev.mean_eps += s.eps / static_cast<double>(ev.params.size());
    ev.mean_rho += s.rho / static_cast<double>(ev.params.size());
  }
  ev.frames = all_truth.rows;
  return ev;
}

}  // namespace speechface::audio

#include "corpus_evaluation.h"

#include <map>

namespace speechface::app {
namespace {

std::string label_of(const audio::ModelSettings& s) {
  std::string l = s.features.kind == audio::FeatureKind::kPcbf ? "PCBF" : "LPC";
  l += " n=" + std::to_string(s.context.context);
  if (s.context.causal) l += " causal";
  return l;
}

}  // namespace

std::vector<LabelledEvaluation> evaluate_corpus(const audio::Corpus& corpus,
                                                const audio::ModelSettings& settings, bool compare,
                                                std::stop_token stop) {
  std::vector<audio::ModelSettings> runs{settings};
  if (compare) {
    runs.clear();
    const int context = settings.context.context == 0 ? 5 : settings.context.context;
    for (auto kind : {audio::FeatureKind::kPcbf, audio::FeatureKind::kLpc}) {
      for (int c : {context, 0}) {
        audio::ModelSettings s = settings;
        s.features.kind = kind;
        s.context.context = c;
        s.context.step = c == 0 ? 1 : (settings.context.context == 0 ? 5 : settings.context.step);
        runs.push_back(s);
      }
    }
  }
  std::map<audio::FeatureKind, std::vector<audio::TakeData>> data;
  std::vector<LabelledEvaluation> results;
  for (const auto& s : runs) {
    auto it = data.find(s.features.kind);
    if (it == data.end()) {
      it = data.emplace(s.features.kind, audio::load_corpus(corpus, s.features, stop)).first;
    }
    results.push_back({label_of(s), audio::cross_validate_by_repetition(it->second, s, stop)});
  }
  return results;
}

}  // namespace speechface::app

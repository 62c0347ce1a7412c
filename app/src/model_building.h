// Training the live lip-sync's two models from a corpus: the paper's (taps
// k−5, k, k+5, §3.3) and a causal one (k−10, k−5, k: no look-ahead), each saved
// beside the corpus and loaded again when the corpus has not changed.
#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <stop_token>
#include <string>

#include "audio/corpus.h"
#include "audio/model.h"

namespace speechface::app {

struct LipSyncModels {
  std::shared_ptr<const audio::Predictor> paper;
  std::shared_ptr<const audio::Predictor> causal;
  std::string summary;
};

// Takes whose id is in `left_out` are not trained on. Throws when none is left,
// and capture::Stopped at its next step once `stop` is asked (a model saved
// before that is made again next time).
LipSyncModels train_lip_sync_models(const std::filesystem::path& corpus,
                                    const std::filesystem::path& model_dir,
                                    const std::set<std::string>& left_out = {},
                                    std::stop_token stop = {});

// The corpus without the takes left out; throws, saying what to do, when none
// is left, and with `named` (ids the user typed) when one is no take of it.
audio::Corpus open_chosen_corpus(const std::filesystem::path& dir,
                                 const std::set<std::string>& left_out, bool named = false);

// The demo corpus of the simulated speaker, made in `dir` (a cache: its old
// contents go) when missing or made by another version of the speaker.
// Stopped (`stop`), it is made again next time.
std::filesystem::path ensure_demo_corpus(const std::filesystem::path& dir,
                                         std::stop_token stop = {});

// Raise when the simulated speaker or the demo corpus it makes changes, so
// that corpora cached by an older speechface are made again.
inline constexpr int kDemoCorpusVersion = 2;

}  // namespace speechface::app

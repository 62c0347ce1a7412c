// Training the live lip-sync's two models from a corpus: the paper's (taps
// k−5, k, k+5, §3.3) and a causal one (k−10, k−5, k: no look-ahead), each saved
// beside the corpus and loaded again when the corpus has not changed.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "audio/model.h"

namespace speechface::app {

struct LipSyncModels {
  std::shared_ptr<const audio::Predictor> paper;
  std::shared_ptr<const audio::Predictor> causal;
  std::string summary;
};

LipSyncModels train_lip_sync_models(const std::filesystem::path& corpus,
                                    const std::filesystem::path& model_dir);

// The demo corpus of the simulated speaker, made in `dir` (a cache: its old
// contents go) when missing or made by another version of the speaker.
std::filesystem::path ensure_demo_corpus(const std::filesystem::path& dir);

// Raise when the simulated speaker or the demo corpus it makes changes, so
// that corpora cached by an older speechface are made again.
inline constexpr int kDemoCorpusVersion = 2;

}  // namespace speechface::app

// Evaluations of a corpus under one or several settings, with the features of
// each kind extracted once.
#pragma once

#include <stop_token>
#include <vector>

#include "audio/corpus.h"
#include "evaluation_report.h"

namespace speechface::app {

// `settings` alone, or with `compare` the four runs of Table 2 and §3.3:
// PCBF and LPC, each with the settings' delay line and without (context 0).
// Throws capture::Stopped at its next step once `stop` is asked.
std::vector<LabelledEvaluation> evaluate_corpus(const audio::Corpus& corpus,
                                                const audio::ModelSettings& settings, bool compare,
                                                std::stop_token stop = {});

}  // namespace speechface::app

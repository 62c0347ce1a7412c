// Reports of evaluations: Table 2 as text, and the JSON of `evaluate --json`.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "audio/evaluation.h"

namespace speechface::app {

struct LabelledEvaluation {
  std::string label;  // column heading, e.g. "PCBF n=5"
  audio::Evaluation evaluation;
};

// Table 2 layout: one row per parameter, an ε and ρ pair per evaluation, and a mean row.
void print_table(std::FILE* out, const std::vector<LabelledEvaluation>& columns);

// {"parameters":[{"name","eps","rho"}],"mean_eps","mean_rho","frames","settings":{...}}
nlohmann::json evaluation_json(const audio::Evaluation& evaluation);

}  // namespace speechface::app

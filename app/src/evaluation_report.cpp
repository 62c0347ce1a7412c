#include "evaluation_report.h"

#include <cmath>

namespace speechface::app {
namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

void print_table(std::FILE* out, const std::vector<LabelledEvaluation>& columns) {
  if (columns.empty()) return;
  std::fprintf(out, "%-24s", "Articulatory parameter");
  for (const auto& c : columns) std::fprintf(out, "  %-17s", c.label.c_str());
  std::fprintf(out, "\n%-24s", "");
  for (size_t i = 0; i < columns.size(); ++i) std::fprintf(out, "  %-8s %-8s", "eps", "rho");
  std::fprintf(out, "\n");
  const auto& first = columns.front().evaluation;
  for (size_t p = 0; p < first.params.size(); ++p) {
    std::fprintf(out, "%-24s", first.params[p].name.c_str());
    for (const auto& c : columns) {
      std::fprintf(out, "  %-8.4f %-8.4f", c.evaluation.params[p].eps, c.evaluation.params[p].rho);
    }
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "%-24s", "mean");
  for (const auto& c : columns) {
    std::fprintf(out, "  %-8.4f %-8.4f", c.evaluation.mean_eps, c.evaluation.mean_rho);
  }
  std::fprintf(out, "\n\n");
  for (const auto& c : columns) {
    std::fprintf(out, "%s: %s; %zu held-out frames in %zu takes, %zu folds by repetition\n",
                 c.label.c_str(), c.evaluation.settings.describe().c_str(), c.evaluation.frames,
                 c.evaluation.takes.size(), c.evaluation.folds);
  }
}

nlohmann::json evaluation_json(const audio::Evaluation& ev) {
  nlohmann::json j;
  j["parameters"] = nlohmann::json::array();
  for (const auto& p : ev.params) {
    j["parameters"].push_back(
        {{"name", p.name}, {"eps", number_or_null(p.eps)}, {"rho", number_or_null(p.rho)}});
  }
  j["mean_eps"] = number_or_null(ev.mean_eps);
  j["mean_rho"] = number_or_null(ev.mean_rho);
  j["frames"] = ev.frames;
  j["folds"] = ev.folds;
  j["takes"] = ev.takes.size();
  const audio::ModelSettings& s = ev.settings;
  j["settings"] = {{"features", std::string(audio::to_string(s.features.kind))},
                   {"context", s.context.context},
                   {"step", s.context.step},
                   {"causal", s.context.causal},
                   {"taps", s.context.offsets()},
                   {"k", s.k},
                   {"smooth_ms", s.smooth_ms},
                   {"index", std::string(audio::to_string(s.index.kind))},
                   {"folds", "repetition"},
                   {"pre_emphasis", s.features.pre_emphasis},
                   {"sample_rate_hz", s.features.sample_rate_hz},
                   {"blocks_per_s", s.features.blocks_per_s}};
  return j;
}

}  // namespace speechface::app

// Figure 3 as a PNG: predicted (thin) against true (thick) trajectories, one
// row of panels per take and one column per parameter. Drawing only: the
// numbers come from an Evaluation.
#pragma once

#include <filesystem>
#include <vector>

#include "audio/evaluation.h"

namespace speechface::app {

// Throws when the image cannot be written.
void plot_predictions(const std::vector<audio::TakePrediction>& takes,
                      const std::vector<std::string>& param_names,
                      const std::filesystem::path& png);

}  // namespace speechface::app

// What `inspect` and `record` print about a take, as text or JSON.
#pragma once

#include <cstdio>

#include <nlohmann/json.hpp>

#include "capture/take.h"

namespace speechface::app {

void print_take_summary(std::FILE* out, const capture::TakeSummary& s);
// {"cameras":[{"id","frames","missing","missing_reasons"}],"pairs","slots",
//  "audio":{"samples","gaps","lost_samples","drift_ppm"},"status","duration_s",
//  "gaps":[...],"counters":{device:{name:value}}}
nlohmann::json take_summary_json(const capture::TakeSummary& s);

}  // namespace speechface::app

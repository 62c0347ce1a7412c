// Google Benchmark with ratios: each bench binary declares pairs (a measured
// benchmark and the baseline it is compared with, both run in this process)
// and, after the run, a table prints measured/baseline time and the target.
#pragma once

#include <string>

namespace speechface::bench {

// Prints "label: <measured> / <baseline> = ratio (target ...)" after the run.
// `target` is free text for the report, e.g. ">= 20x faster".
void report_ratio(const std::string& label, const std::string& measured,
                  const std::string& baseline, const std::string& target);

}  // namespace speechface::bench

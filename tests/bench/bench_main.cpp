// main() for the bench binaries: keeps freed memory as the application does,
// runs the benchmarks with a reporter that
// keeps each one's real time per iteration, then prints the declared ratios.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <vector>

#include "bench_ratio.h"
#include "memory_policy.h"

namespace speechface::bench {
namespace {

struct Ratio {
  std::string label, measured, baseline, target;
};

std::vector<Ratio>& ratios() {
  static std::vector<Ratio> r;
  return r;
}

class KeepingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration) times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  const std::map<std::string, double>& times() const { return times_; }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

void report_ratio(const std::string& label, const std::string& measured,
                  const std::string& baseline, const std::string& target) {
  ratios().push_back({label, measured, baseline, target});
}

}  // namespace speechface::bench

int main(int argc, char** argv) {
  speechface::app::keep_freed_memory_for_reuse();  // as the application does
  benchmark::Initialize(&argc, argv);
  speechface::bench::KeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf(
      "\nRatios against baselines run in this process (time of measured / time of baseline):\n");
  for (const auto& r : speechface::bench::ratios()) {
    const auto m = reporter.times().find(r.measured);
    const auto b = reporter.times().find(r.baseline);
    if (m == reporter.times().end() || b == reporter.times().end()) continue;
    std::printf("  %-44s %10.4f  (baseline %s; target %s)\n", r.label.c_str(),
                m->second / b->second, r.baseline.c_str(), r.target.c_str());
  }
  benchmark::Shutdown();
  return 0;
}

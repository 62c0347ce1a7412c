#include "take_report.h"

namespace speechface::app {

void print_take_summary(std::FILE* out, const capture::TakeSummary& s) {
  std::fprintf(out, "status: %s\nduration: %.2f s\n", s.info.status.c_str(), s.duration_s);
  if (!s.info.sentence.empty()) std::fprintf(out, "sentence: %s\n", s.info.sentence.c_str());
  for (size_t c = 0; c < s.cameras.size(); ++c) {
    const auto& cam = s.cameras[c];
    std::fprintf(out, "camera %zu (%s): %lld frames, %lld missing\n", c, cam.id.c_str(),
                 static_cast<long long>(cam.frames), static_cast<long long>(cam.missing));
    for (const auto& r : cam.missing_reasons) std::fprintf(out, "    %s\n", r.c_str());
  }
  std::fprintf(out, "slots: %lld, pairs: %lld\n", static_cast<long long>(s.slots),
               static_cast<long long>(s.pairs));
  std::fprintf(out, "audio: %lld samples, %lld gaps (%lld samples lost), drift %.1f ppm\n",
               static_cast<long long>(s.audio_samples), static_cast<long long>(s.audio_gaps),
               static_cast<long long>(s.audio_lost_samples), s.audio_drift_ppm);
  for (const auto& g : s.gaps) {
    if (g.kind == capture::GapKind::kDeviceEnded || g.kind == capture::GapKind::kAudioSamples) {
      std::fprintf(out, "  %s (device %d): %s\n", std::string(capture::to_string(g.kind)).c_str(),
                   g.device, g.reason.c_str());
    }
  }
}

nlohmann::json take_summary_json(const capture::TakeSummary& s) {
  nlohmann::json j;
  j["status"] = s.info.status;
  j["duration_s"] = s.duration_s;
  j["sentence"] = s.info.sentence;
  j["cameras"] = nlohmann::json::array();
  for (const auto& c : s.cameras) {
    j["cameras"].push_back({{"id", c.id},
                            {"frames", c.frames},
                            {"missing", c.missing},
                            {"missing_reasons", c.missing_reasons}});
  }
  j["slots"] = s.slots;
  j["pairs"] = s.pairs;
  j["audio"] = {{"samples", s.audio_samples},
                {"gaps", s.audio_gaps},
                {"lost_samples", s.audio_lost_samples},
                {"drift_ppm", s.audio_drift_ppm}};
  j["gaps"] = nlohmann::json::array();
  for (const auto& g : s.gaps) {
    j["gaps"].push_back({{"kind", std::string(capture::to_string(g.kind))},
                         {"device", g.device},
                         {"from_t_ns", g.from_t_ns},
                         {"to_t_ns", g.to_t_ns},
                         {"count", g.count},
                         {"reason", g.reason}});
  }
  j["counters"] = nlohmann::json::object();
  for (const auto& c : s.counters) j["counters"][c.device][c.name] = c.value;
  return j;
}

}  // namespace speechface::app

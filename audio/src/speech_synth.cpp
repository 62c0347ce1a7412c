#include "audio/speech_synth.h"

#include <espeak-ng/speak_lib.h>

#include <cstring>
#include <mutex>
#include <stdexcept>

namespace speechface::audio {
namespace {

struct Collector {
  std::vector<short> samples;
  std::vector<std::pair<std::string, long>> events;  // phoneme, first sample
};

Collector* g_collector = nullptr;  // guarded by espeak_mutex()

std::mutex& espeak_mutex() {
  static std::mutex m;
  return m;
}

int on_synth(short* wav, int n, espeak_EVENT* events) {
  if (!g_collector) return 1;
  if (wav && n > 0) g_collector->samples.insert(g_collector->samples.end(), wav, wav + n);
  for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    if (e->type == espeakEVENT_PHONEME) {
      std::string ph(e->id.string, strnlen(e->id.string, sizeof e->id.string));
      if (ph != ";")
        g_collector->events.emplace_back(std::move(ph), e->sample);  // ';' marks palatal
    }
  }
  return 0;
}

int initialise() {
  static int rate = [] {
    const int r = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                    espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
    if (r > 0) espeak_SetSynthCallback(on_synth);
    return r;
  }();
  if (rate <= 0) {
    throw std::runtime_error(
        "espeak-ng could not start (is the espeak-ng-data package installed?)");
  }
  return rate;
}

}  // namespace

void SynthesisOptions::check() const {
  if (words_per_minute < 80 || words_per_minute > 450) {
    throw std::invalid_argument("speech rate must be 80..450 words per minute");
  }
  if (pitch < 0 || pitch > 100 || pitch_range < 0 || pitch_range > 100) {
    throw std::invalid_argument("espeak pitch and range must be 0..100");
  }
}

SynthesisResult synthesize_speech(const std::string& text, const SynthesisOptions& options) {
  options.check();
  std::lock_guard lock(espeak_mutex());
  const int rate = initialise();
  if (espeak_SetVoiceByName(options.voice.c_str()) != EE_OK) {
    throw std::runtime_error("espeak-ng has no voice '" + options.voice +
                             "' (try en-us, en-us+f3, en)");
  }
  espeak_SetParameter(espeakRATE, options.words_per_minute, 0);
  espeak_SetParameter(espeakPITCH, options.pitch, 0);
  espeak_SetParameter(espeakRANGE, options.pitch_range, 0);
  Collector collector;
  g_collector = &collector;
  const espeak_ERROR err = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                        espeakCHARS_UTF8, nullptr, nullptr);
  espeak_Synchronize();
  g_collector = nullptr;
  if (err != EE_OK || collector.samples.empty()) {
    throw std::runtime_error("espeak-ng failed to synthesise \"" + text + "\"");
  }
  SynthesisResult out;
  out.audio.sample_rate_hz = rate;
  out.audio.samples.resize(collector.samples.size());
  for (size_t i = 0; i < collector.samples.size(); ++i) {
    out.audio.samples[i] = static_cast<float>(collector.samples[i]) / 32768.0f;
  }
  const double duration = out.audio.duration_s();
  for (size_t i = 0; i < collector.events.size(); ++i) {
    PhonemeEvent e;
    e.phoneme = collector.events[i].first;
    e.start_s = static_cast<double>(collector.events[i].second) / rate;
    e.end_s = i + 1 < collector.events.size()
                  ? static_cast<double>(collector.events[i + 1].second) / rate
                  : duration;
    if (e.end_s > e.start_s) out.phonemes.push_back(std::move(e));
  }
  return out;
}

}  // namespace speechface::audio

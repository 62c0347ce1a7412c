// speechface features IN --kind pcbf|lpc --out F.csv
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "audio/features.h"
#include "audio/sound_file.h"
#include "commands.h"

namespace speechface::app {
namespace {

struct FeaturesArgs {
  std::string input;
  std::string kind = "pcbf";
  std::string out;
  bool voicing = false;
};

void run_features(const FeaturesArgs& a) {
  audio::FeatureOptions options;
  options.kind = audio::parse_feature_kind(a.kind);
  audio::FeatureExtractor extractor(options);
  const audio::Waveform wave = audio::read_speech(a.input, options.sample_rate_hz);
  const audio::BlockFeatures f = extractor.compute(wave.samples);

  std::FILE* out = std::fopen(a.out.c_str(), "w");
  if (!out) throw std::runtime_error(a.out + ": cannot create the output file");
  std::fprintf(out, "frame,t_s");
  for (const auto& n : extractor.names()) std::fprintf(out, ",%s", n.c_str());
  if (a.voicing) std::fprintf(out, ",voicing");
  std::fprintf(out, "\n");
  for (size_t k = 0; k < f.values.rows; ++k) {
    std::fprintf(out, "%zu,%.6f", k, extractor.grid().center_s(static_cast<int64_t>(k)));
    for (size_t c = 0; c < f.values.cols; ++c) std::fprintf(out, ",%.6g", f.values.at(k, c));
    if (a.voicing) std::fprintf(out, ",%s", audio::to_string(f.voicing[k]));
    std::fprintf(out, "\n");
  }
  if (std::fclose(out) != 0)
    throw std::runtime_error(a.out + ": writing failed; is the disk full?");
  std::printf("%s: %zu blocks of 1/%d s, %zu %s features each -> %s\n", a.input.c_str(),
              f.values.rows, options.blocks_per_s, f.values.cols, a.kind.c_str(), a.out.c_str());
}

}  // namespace

void register_features(CLI::App& app) {
  auto args = std::make_shared<FeaturesArgs>();
  CLI::App* c = app.add_subcommand(
      "features",
      "Acoustic features of a sound file, one row per 1/60 s block (§3.1).\n"
      "Example: speechface features speech.wav --kind pcbf --out speech_pcbf.csv");
  c->add_option("input", args->input, "Sound file (any format and rate libsndfile reads)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--kind", args->kind, "pcbf (29 bands + F0 + energy) or lpc (16 + F0 + energy)")
      ->check(CLI::IsMember({"pcbf", "lpc"}))
      ->capture_default_str();
  c->add_option("--out", args->out, "CSV to write: frame,t_s,<feature names>")->required();
  c->add_flag("--voicing", args->voicing,
              "Add a last column with the voicing decision (periodic, mixed, aperiodic)");
  c->callback([args] { run_features(*args); });
}

}  // namespace speechface::app

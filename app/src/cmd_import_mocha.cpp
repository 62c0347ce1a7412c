// speechface import-mocha DIR --out CORPUS [--folds N] [--neutral-s S]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "audio/corpus.h"
#include "audio/mocha_ema.h"
#include "audio/sound_file.h"
#include "audio/trajectory.h"
#include "commands.h"

namespace speechface::app {
namespace {

struct ImportMochaArgs {
  std::string dir;
  std::string out;
  int folds = 5;
  double neutral_s = 0.2;
};

void run_import_mocha(const ImportMochaArgs& a) {
  std::vector<std::filesystem::path> emas;
  for (const auto& e : std::filesystem::directory_iterator(a.dir)) {
    if (e.path().extension() == ".ema") emas.push_back(e.path());
  }
  std::sort(emas.begin(), emas.end());
  if (emas.empty()) throw std::runtime_error(a.dir + ": no .ema files (MOCHA-TIMIT EMA) found");
  std::filesystem::create_directories(a.out);
  std::vector<audio::CorpusTake> takes;
  for (size_t i = 0; i < emas.size(); ++i) {
    const auto wav = std::filesystem::path(emas[i]).replace_extension(".wav");
    if (!std::filesystem::exists(wav)) {
      throw std::runtime_error(emas[i].string() + ": no matching " + wav.filename().string());
    }
    const audio::Trajectory t = audio::read_mocha_ema(emas[i], {a.neutral_s});
    audio::Waveform w = audio::read_sound_file(wav);
    // The EMA may stop before the audio: keep the audio the articulators cover.
    const auto covered = static_cast<size_t>(t.t_s.back() * w.sample_rate_hz) + 1;
    if (w.samples.size() > covered) w.samples.resize(covered);
    const std::string id = emas[i].stem().string();
    audio::write_wav(std::filesystem::path(a.out) / (id + ".wav"), w.samples, w.sample_rate_hz);
    audio::write_trajectory_csv(std::filesystem::path(a.out) / (id + ".csv"), t.names, t.t_s,
                                t.values);
    // MOCHA reads each sentence once: folds stand in for repetitions.
    takes.push_back({id, id, static_cast<int>(i % static_cast<size_t>(a.folds)) + 1, {}, {}});
  }
  audio::write_takes_csv(a.out, takes);
  std::printf("imported %zu MOCHA utterances into %s (v2, v3, v4; %d folds in 'repetition')\n",
              takes.size(), a.out.c_str(), a.folds);
}

}  // namespace

void register_import_mocha(CLI::App& app) {
  auto args = std::make_shared<ImportMochaArgs>();
  CLI::App* c = app.add_subcommand(
      "import-mocha",
      "Turn MOCHA-TIMIT EMA + speech (<id>.ema, <id>.wav) into a corpus of v2, v3, v4.\n"
      "Example: speechface import-mocha mocha/fsew0/ --out fsew0-corpus/");
  c->add_option("dir", args->dir, "Folder with MOCHA .ema and .wav files")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--out", args->out, "Corpus directory to write")->required();
  c->add_option("--folds", args->folds,
                "MOCHA has one reading per sentence: utterance i goes to fold (i mod N) + 1, "
                "stored as its repetition")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c->add_option("--neutral-s", args->neutral_s, "Leading seconds averaged as the neutral face")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  c->callback([args] { run_import_mocha(*args); });
}

}  // namespace speechface::app

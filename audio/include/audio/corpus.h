// The corpus: what recordings and imported data become for training.
//
//   DIR/takes.csv      header `take,sentence,repetition` (more columns allowed)
//   DIR/<take>.wav     the speech (any format and rate libsndfile reads)
//   DIR/<take>.csv     the trajectory (trajectory.h), any rate
//
// Trajectories are resampled by linear interpolation to the centres of the
// 1/60 s audio blocks. Rejected with a message naming the file: a missing
// file, a take listed twice, a trajectory that is shorter or longer than its
// audio by more than 2 blocks, NaN, time that does not increase, takes whose
// parameter names differ.
#pragma once

#include <filesystem>
#include <stop_token>
#include <string>
#include <vector>

#include "audio/features.h"
#include "audio/matrix.h"

namespace speechface::audio {

struct CorpusTake {
  std::string id;
  std::string sentence;
  int repetition = 0;
  std::filesystem::path audio_path;
  std::filesystem::path trajectory_path;
};

struct Corpus {
  std::filesystem::path dir;
  std::vector<CorpusTake> takes;
};

// Reads and checks takes.csv and that every take's files exist.
Corpus open_corpus(const std::filesystem::path& dir);

// One take's frames, ready for training or testing.
struct TakeData {
  std::string id;
  std::string sentence;
  int repetition = 0;
  std::vector<double> t_s;  // block centres
  Matrix features;          // blocks × features
  Matrix targets;           // blocks × parameters
  std::vector<std::string> feature_names;
  std::vector<std::string> param_names;
};

// Maximum mismatch between audio and trajectory durations, in blocks.
inline constexpr double kMaxLengthMismatchBlocks = 2.0;

TakeData load_take(const CorpusTake& take, FeatureExtractor& extractor);
// Every take, with the same parameter names checked across takes. Throws
// capture::Stopped, between takes, once `stop` is asked.
std::vector<TakeData> load_corpus(const Corpus& corpus, const FeatureOptions& options,
                                  std::stop_token stop = {});

// Writes takes.csv for a corpus directory (the take files are written by the caller).
void write_takes_csv(const std::filesystem::path& dir, const std::vector<CorpusTake>& takes);

// Adds a take to a corpus (creating it): copies `wav` to <id>.wav and adds or
// replaces the take's row in takes.csv. <id>.csv is the caller's.
void add_take_to_corpus(const std::filesystem::path& dir, const CorpusTake& take,
                        const std::filesystem::path& wav);

}  // namespace speechface::audio

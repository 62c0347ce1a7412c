// The `speechface` executable as a user runs it: help, errors, and the offline
// pipeline end to end (features → train → evaluate → predict).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "audio/trajectory.h"
#include "capture/csv.h"
#include "synthetic_corpus.h"
#include "test_paths.h"

namespace speechface {
namespace {

using test::run_command;

std::string sf() {
  return test::speechface_binary().string();
}

TEST(Cli, HelpDocumentsEveryCommand) {
  const auto r = run_command(sf() + " --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* cmd :
       {"start", "features", "train", "evaluate", "predict", "demo-corpus", "import-mocha"}) {
    EXPECT_NE(r.out.find(cmd), std::string::npos) << cmd;
    const auto sub = run_command(sf() + " " + cmd + " --help");
    EXPECT_EQ(sub.exit_code, 0) << cmd;
    EXPECT_NE(sub.out.find("Example: speechface " + std::string(cmd)), std::string::npos) << cmd;
  }
}

TEST(Cli, BadArgumentsFailWithAMessage) {
  auto r = run_command(sf());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("subcommand is required"), std::string::npos);
  r = run_command(sf() + " features /nonexistent.wav --out /tmp/x.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("File does not exist"), std::string::npos) << r.out;
  r = run_command(sf() + " evaluate /nonexistent-corpus");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("speechface: error: /nonexistent-corpus: not a corpus directory"),
            std::string::npos)
      << r.out;
  r = run_command(sf() + " train /tmp --out /tmp/m.model --context 5 --step 2");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("must divide --context"), std::string::npos) << r.out;
  r = run_command(sf() + " train /tmp --out /tmp/m.model --causal --f0-window centred");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("leave out --f0-window centred"), std::string::npos) << r.out;
  r = run_command(sf() + " panel --script /nonexistent-script.txt");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("File does not exist: /nonexistent-script.txt"), std::string::npos) << r.out;
  r = run_command(sf() + " panel --repetitions 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("--repetitions: Value 0 not in range 1 to 100"), std::string::npos) << r.out;
  r = run_command(sf() + " features x.wav --kind mfcc --out y.csv");
  EXPECT_NE(r.exit_code, 0);
  const auto dir = test::fresh_temp_dir("cli-badmodel");
  std::ofstream(dir / "bad.model") << "garbage";
  std::ofstream(dir / "a.wav") << "garbage";
  r = run_command(sf() + " predict " + (dir / "bad.model").string() + " " +
                  (dir / "a.wav").string() + " --out " + (dir / "o.csv").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("not a speechface model file"), std::string::npos) << r.out;
  std::ofstream(dir / "empty_script.txt") << "# nothing to say\n";
  r = run_command(sf() + " panel --script " + (dir / "empty_script.txt").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("speechface: error: " + (dir / "empty_script.txt").string() +
                       ": the script holds no sentence"),
            std::string::npos)
      << r.out;
}

TEST(Cli, OfflinePipelineEndToEnd) {
  const auto dir = test::fresh_temp_dir("cli-pipeline");
  test::SyntheticCorpusOptions o;
  o.lead_s = 5.0 / 60.0;
  test::write_synthetic_corpus(dir / "corpus", o);
  const std::string corpus = (dir / "corpus").string();

  auto r = run_command(sf() + " train " + corpus + " --out " + (dir / "m.model").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("index exact"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("F0 window"), std::string::npos) << r.out;  // the default: trailing
  r = run_command(sf() + " train " + corpus + " --f0-window centred --out " +
                  (dir / "centred.model").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("centred F0 window"), std::string::npos) << r.out;

  r = run_command(sf() + " evaluate " + corpus + " --json " + (dir / "e.json").string() +
                  " --plot " + (dir / "fig.png").string() + " --compare");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("PCBF n=5"), std::string::npos);
  EXPECT_NE(r.out.find("LPC n=0"), std::string::npos);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "e.json"));
  ASSERT_EQ(j["parameters"].size(), 2u);
  EXPECT_EQ(j["parameters"][0]["name"], "v1");
  EXPECT_GT(j["parameters"][0]["rho"].get<double>(), 0.8);
  EXPECT_GT(j["mean_rho"].get<double>(), 0.8);
  EXPECT_EQ(j["frames"].get<int>(), 9 * 180);
  EXPECT_EQ(j["settings"]["context"], 5);
  EXPECT_EQ(j["compare"].size(), 4u);
  EXPECT_TRUE(std::filesystem::file_size(dir / "fig.png") > 1000);

  // Takes left out, as the Model tab leaves them out.
  r = run_command(sf() + " train " + corpus + " --leave-out s1_r1 s2_r3 --out " +
                  (dir / "less.model").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find(" on 7 takes"), std::string::npos) << r.out;
  r = run_command(sf() + " evaluate " + corpus + " --leave-out s1_r1 --json " +
                  (dir / "less.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "less.json"))["frames"].get<int>(), 8 * 180);
  r = run_command(sf() + " evaluate " + corpus + " --leave-out s9_r1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("--leave-out s9_r1: " + corpus + " has no such take"), std::string::npos)
      << r.out;

  const std::string wav = (dir / "corpus" / "s1_r1.wav").string();
  r = run_command(sf() + " predict " + (dir / "m.model").string() + " " + wav + " --out " +
                  (dir / "p.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const audio::Trajectory p = audio::read_trajectory_csv(dir / "p.csv");
  EXPECT_EQ(p.names, (std::vector<std::string>{"v1", "v2"}));
  EXPECT_EQ(p.t_s.size(), 180u);

  r = run_command(sf() + " features " + wav + " --kind lpc --out " + (dir / "f.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const capture::CsvTable f = capture::read_csv(dir / "f.csv");
  EXPECT_EQ(f.header.size(), 2u + 18u);
  EXPECT_EQ(f.header[0], "frame");
  EXPECT_EQ(f.header[1], "t_s");
  EXPECT_EQ(f.rows.size(), 180u);
}

TEST(Cli, FeaturesOfRealSpeech) {
  SPEECHFACE_REQUIRE_SHARED(wav, "speech/speech_orig_16k.wav");
  const auto dir = test::fresh_temp_dir("cli-real");
  const auto r = run_command(sf() + " features " + wav.string() + " --out " +
                             (dir / "f.csv").string() + " --voicing");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const capture::CsvTable f = capture::read_csv(dir / "f.csv");
  ASSERT_EQ(f.rows.size(), 648u);  // 10.8 s × 60 blocks/s
  ASSERT_EQ(f.header.size(), 2u + 31u + 1u);
  // Real speech has voiced and unvoiced stretches, and voiced F0 in a human range.
  const int f0 = f.require_column("f0_hz");
  const int voicing = f.require_column("voicing");
  size_t periodic = 0, aperiodic = 0;
  double f0_sum = 0;
  for (size_t r2 = 0; r2 < f.rows.size(); ++r2) {
    if (f.rows[r2][static_cast<size_t>(voicing)] == "periodic") {
      ++periodic;
      f0_sum += f.number(r2, f0);
    } else if (f.rows[r2][static_cast<size_t>(voicing)] == "aperiodic") {
      ++aperiodic;
      EXPECT_EQ(f.number(r2, f0), 0.0);
    }
  }
  EXPECT_GT(periodic, 150u);
  EXPECT_GT(aperiodic, 100u);
  const double mean_f0 = f0_sum / static_cast<double>(periodic);
  EXPECT_GT(mean_f0, 80.0);
  EXPECT_LT(mean_f0, 350.0);
}

TEST(Cli, RealSpeechThroughADemoModel) {
  // The built-in demo end to end, then the real recording through its model.
  SPEECHFACE_REQUIRE_SHARED(wav, "speech/speech_orig_16k.wav");
  const auto dir = test::fresh_temp_dir("cli-start");
  auto r = run_command(sf() + " start --headless --workdir " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("PCBF n=5"), std::string::npos);
  r = run_command(sf() + " predict " + (dir / "demo.model").string() + " " + wav.string() +
                  " --out " + (dir / "real.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const audio::Trajectory p = audio::read_trajectory_csv(dir / "real.csv");
  EXPECT_EQ(p.t_s.size(), 648u);
  EXPECT_EQ(p.names.size(), 4u);
}

TEST(Cli, MochaImportGivesACorpus) {
  SPEECHFACE_REQUIRE_SHARED(mocha, "mocha-fsew0_001");
  const auto dir = test::fresh_temp_dir("cli-mocha");
  auto r = run_command(sf() + " import-mocha " + mocha.string() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const audio::Trajectory t = audio::read_trajectory_csv(dir / "fsew0_001.csv");
  EXPECT_EQ(t.names, (std::vector<std::string>{"v2", "v3", "v4"}));
  EXPECT_EQ(t.t_s.size(), 966u);
  // Neutral subtracted: the leading silence averages to zero.
  double lead = 0;
  size_t n = 0;
  for (size_t k = 0; k < t.t_s.size() && t.t_s[k] <= 0.2; ++k, ++n) lead += t.values.at(k, 0);
  EXPECT_NEAR(lead / static_cast<double>(n), 0.0, 1e-3);
  // The lips open during the utterance: v2 reaches a few mm above neutral.
  float max_open = 0;
  for (size_t k = 0; k < t.t_s.size(); ++k) max_open = std::max(max_open, t.values.at(k, 0));
  EXPECT_GT(max_open, 2.0f);
  // And the corpus loads: the audio was trimmed to the EMA's span.
  r = run_command(sf() + " features " + (dir / "fsew0_001.wav").string() + " --out " +
                  (dir / "f.csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  r = run_command(sf() + " train " + dir.string() + " --out " + (dir / "m.model").string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(Cli, RecordInspectAndExportOnTheSimulatedRig) {
  const auto dir = test::fresh_temp_dir("cli-record");
  const std::string take = (dir / "take").string();
  auto r = run_command(
      sf() + " record --camera virtual:0 --camera virtual:1 --mic virtual --seconds 2 --out " +
      take + " --sentence 'Too much curiosity can get you into trouble.' --speaker tester");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = run_command(sf() + " inspect " + take + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cameras"].size(), 2u);
  EXPECT_EQ(j["cameras"][0]["frames"], 120);
  EXPECT_EQ(j["cameras"][1]["frames"], 120);
  EXPECT_EQ(j["cameras"][0]["missing"], 0);
  EXPECT_EQ(j["pairs"], 120);
  EXPECT_NEAR(j["audio"]["samples"].get<double>(), 32000.0, 300.0);
  EXPECT_EQ(j["audio"]["gaps"], 0);
  EXPECT_EQ(j["status"], "complete");
  // ffprobe opens the videos.
  const auto probe = run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 " +
      take + "/cam0.mkv");
  ASSERT_EQ(probe.exit_code, 0) << probe.out;
  EXPECT_EQ(std::stoi(probe.out), 120);
  r = run_command(sf() + " export " + take + " --out " + (dir / "exp").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "exp" / "cam1" / "000119.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "exp" / "audio.wav"));
  // Bad takes and devices are clear errors.
  r = run_command(sf() + " inspect " + (dir / "nope").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("not a take directory"), std::string::npos) << r.out;
  r = run_command(sf() + " record --camera v4l2:/dev/video99 --mic none --seconds 1 --out " +
                  (dir / "v").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("v4l2:/dev/video99: cannot open"), std::string::npos) << r.out;
  r = run_command(sf() + " record --camera virtual:0 --mic none --seconds 1 --out " + take);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("already holds files"), std::string::npos) << r.out;
}

TEST(Cli, DevicesListsTheSimulatedRig) {
  const auto r = run_command(sf() + " devices --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  bool virtual0 = false, speaker = false;
  for (const auto& c : j["cameras"]) virtual0 = virtual0 || c["spec"] == "virtual:0";
  for (const auto& m : j["microphones"]) speaker = speaker || m["spec"] == "virtual";
  EXPECT_TRUE(virtual0);
  EXPECT_TRUE(speaker);
}

}  // namespace
}  // namespace speechface

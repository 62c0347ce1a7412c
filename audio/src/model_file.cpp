#include "audio/model_file.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "capture/whole_file.h"

namespace speechface::audio {
namespace {

constexpr char kMagic[8] = {'S', 'P', 'F', 'M', 'O', 'D', 'E', 'L'};

class Writer {
 public:
  template <typename T>
  void put(T v) {
    static_assert(std::is_arithmetic_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.append(p, sizeof v);
  }
  void put_string(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size()));
    bytes_.append(s);
  }
  void put_strings(const std::vector<std::string>& v) {
    put<uint32_t>(static_cast<uint32_t>(v.size()));
    for (const auto& s : v) put_string(s);
  }
  void put_floats(const std::vector<float>& v) {
    put<uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  }
  void put_matrix(const Matrix& m) {
    put<uint64_t>(m.rows);
    put<uint64_t>(m.cols);
    put_floats(m.values);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}
  template <typename T>
  T get() {
    T v;
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::string get_string() {
    const auto n = get<uint32_t>();
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<std::string> get_strings() {
    const auto n = get<uint32_t>();
    if (n > 100000) corrupt("implausible name count");
    std::vector<std::string> v;
    for (uint32_t i = 0; i < n; ++i) v.push_back(get_string());
    return v;
  }
  std::vector<float> get_floats() {
    const auto n = get<uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(float)) need(n * sizeof(float));
    std::vector<float> v(n);
    std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(float));
    pos_ += n * sizeof(float);
    return v;
  }
  Matrix get_matrix() {
    Matrix m;
    m.rows = get<uint64_t>();
    m.cols = get<uint64_t>();
    m.values = get_floats();
    if (m.values.size() != m.rows * m.cols) corrupt("table size does not match its shape");
    return m;
  }
  [[noreturn]] void corrupt(const std::string& what) const {
    throw std::runtime_error(where_ + ": corrupted model file (" + what +
                             "); train the model again");
  }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void need(size_t n) const {
    if (bytes_.size() - pos_ < n) corrupt("payload ends early");
  }
  const std::string& bytes_;
  std::string where_;
  size_t pos_ = 0;
};

void put_settings(Writer& w, const ModelSettings& s) {
  const FeatureOptions& f = s.features;
  w.put<int32_t>(static_cast<int32_t>(f.kind));
  w.put<int32_t>(f.sample_rate_hz);
  w.put<int32_t>(f.blocks_per_s);
  w.put<double>(f.pre_emphasis);
  w.put<int32_t>(f.num_bands);
  w.put<int32_t>(f.lpc_order);
  w.put<int32_t>(f.fft_size);
  w.put<double>(f.pitch.window_s);
  w.put<double>(f.pitch.min_f0_hz);
  w.put<double>(f.pitch.max_f0_hz);
  w.put<double>(f.pitch.periodic_threshold);
  w.put<double>(f.pitch.mixed_threshold);
  w.put<double>(f.pitch.silence_dbfs);
  w.put<double>(f.pitch.subharmonic_ratio);
  w.put<uint8_t>(static_cast<uint8_t>(f.pitch_window));
  w.put<int32_t>(s.context.context);
  w.put<int32_t>(s.context.step);
  w.put<uint8_t>(s.context.causal ? 1 : 0);
  w.put<int32_t>(s.k);
  w.put<double>(s.smooth_ms);
  w.put<int32_t>(static_cast<int32_t>(s.index.kind));
  w.put<uint64_t>(s.index.auto_exact_max_rows);
  w.put<int32_t>(s.index.trees);
  w.put<int32_t>(s.index.checks);
}

ModelSettings get_settings(Reader& r, uint32_t version) {
  ModelSettings s;
  FeatureOptions& f = s.features;
  f.kind = static_cast<FeatureKind>(r.get<int32_t>());
  f.sample_rate_hz = r.get<int32_t>();
  f.blocks_per_s = r.get<int32_t>();
  f.pre_emphasis = r.get<double>();
  f.num_bands = r.get<int32_t>();
  f.lpc_order = r.get<int32_t>();
  f.fft_size = r.get<int32_t>();
  f.pitch.window_s = r.get<double>();
  f.pitch.min_f0_hz = r.get<double>();
  f.pitch.max_f0_hz = r.get<double>();
  f.pitch.periodic_threshold = r.get<double>();
  f.pitch.mixed_threshold = r.get<double>();
  f.pitch.silence_dbfs = r.get<double>();
  f.pitch.subharmonic_ratio = r.get<double>();
  // Version 1 files predate the trailing window: theirs is centred.
  f.pitch_window =
      version >= 2 ? static_cast<PitchWindow>(r.get<uint8_t>()) : PitchWindow::kCentred;
  f.pitch.sample_rate_hz = f.sample_rate_hz;
  s.context.context = r.get<int32_t>();
  s.context.step = r.get<int32_t>();
  s.context.causal = r.get<uint8_t>() != 0;
  s.k = r.get<int32_t>();
  s.smooth_ms = r.get<double>();
  s.index.kind = static_cast<IndexKind>(r.get<int32_t>());
  s.index.auto_exact_max_rows = r.get<uint64_t>();
  s.index.trees = r.get<int32_t>();
  s.index.checks = r.get<int32_t>();
  try {
    s.check();
  } catch (const std::exception& e) {
    r.corrupt(std::string("settings: ") + e.what());
  }
  return s;
}

}  // namespace

void save_model(const Model& model, const std::filesystem::path& path) {
  Writer payload;
  put_settings(payload, model.settings);
  payload.put_strings(model.feature_names);
  payload.put_strings(model.param_names);
  payload.put_floats(model.normalizer.mean);
  payload.put_floats(model.normalizer.scale);
  payload.put_matrix(model.inputs);
  payload.put_matrix(model.outputs);

  Writer file;
  const std::string& body = payload.bytes();
  const auto crc = static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
  file.put<uint32_t>(kModelFormatVersion);
  file.put<uint64_t>(body.size());
  // Whole or not at all: a model file that is there is complete.
  capture::write_file_whole(path,
                            {std::string_view(kMagic, sizeof kMagic), file.bytes(), body,
                             std::string_view(reinterpret_cast<const char*>(&crc), sizeof crc)});
}

Model load_model(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path.string() + ": cannot open the model file (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const std::string name = path.string();
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw std::runtime_error(name +
                             ": not a speechface model file (make one with `speechface train`)");
  }
  const size_t header = sizeof kMagic + sizeof(uint32_t) + sizeof(uint64_t);
  if (bytes.size() < header) {
    throw std::runtime_error(name + ": truncated model file (the header is incomplete)");
  }
  uint32_t version = 0;
  uint64_t size = 0;
  std::memcpy(&version, bytes.data() + sizeof kMagic, sizeof version);
  std::memcpy(&size, bytes.data() + sizeof kMagic + sizeof version, sizeof size);
  if (version > kModelFormatVersion) {
    throw std::runtime_error(name + ": made by a newer speechface (model format " +
                             std::to_string(version) + ", this build reads up to " +
                             std::to_string(kModelFormatVersion) + "); update speechface");
  }
  if (version == 0) throw std::runtime_error(name + ": corrupted model file (version 0)");
  if (size > bytes.size() - header || bytes.size() - header - size < sizeof(uint32_t)) {
    throw std::runtime_error(name + ": truncated model file (" + std::to_string(bytes.size()) +
                             " bytes, expected " + std::to_string(header + size + 4) +
                             "); train the model again");
  }
  const std::string body = bytes.substr(header, size);
  uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, bytes.data() + header + size, sizeof stored_crc);
  const auto crc = static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
  if (crc != stored_crc) {
    throw std::runtime_error(name + ": corrupted model file (checksum mismatch); train it again");
  }
  Reader r(body, name);
  Model m;
  m.settings = get_settings(r, version);
  m.feature_names = r.get_strings();
  m.param_names = r.get_strings();
  m.normalizer.mean = r.get_floats();
  m.normalizer.scale = r.get_floats();
  m.inputs = r.get_matrix();
  m.outputs = r.get_matrix();
  if (!r.at_end()) r.corrupt("trailing bytes");
  const size_t taps = m.settings.context.offsets().size();
  if (m.feature_names.size() != m.settings.features.dims() ||
      m.normalizer.mean.size() != m.feature_names.size() ||
      m.normalizer.scale.size() != m.feature_names.size() ||
      m.inputs.cols != m.feature_names.size() * taps || m.outputs.cols != m.param_names.size() ||
      m.inputs.rows != m.outputs.rows || m.inputs.rows == 0) {
    r.corrupt("shapes do not agree");
  }
  return m;
}

}  // namespace speechface::audio

#include "render/fap_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace speechface::render {
namespace {

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> t;
  std::string w;
  while (s >> w) t.push_back(w);
  return t;
}

int to_int(const std::string& s, const std::string& where) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size()) throw std::runtime_error(where + "'" + s + "' is not an integer");
  return v;
}

}  // namespace

FapSequence read_fap_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the FAP file");
  FapSequence seq;
  std::string line;
  int line_no = 0;
  int declared = -1;
  bool want_mask = true;
  FapFrame frame;
  auto where = [&] { return path.string() + ":" + std::to_string(line_no) + ": "; };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto t = tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    if (declared < 0) {
      if (t.size() < 4 || t[0] != "2.1") {
        throw std::runtime_error(where() + "expected the header '2.1 <name> <fps> <frames>'");
      }
      try {
        seq.fps = std::stod(t[t.size() - 2]);
      } catch (const std::exception&) {
        throw std::runtime_error(where() + "the frame rate '" + t[t.size() - 2] +
                                 "' is not a number");
      }
      if (!(seq.fps > 0 && seq.fps <= 1000))
        throw std::runtime_error(where() + "frame rate out of range");
      declared = to_int(t.back(), where());
      if (declared < 0) throw std::runtime_error(where() + "negative frame count");
      seq.name.clear();
      for (size_t i = 1; i + 2 < t.size(); ++i) seq.name += (i > 1 ? " " : "") + t[i];
      continue;
    }
    if (want_mask) {
      if (t.size() != kFapCount) {
        throw std::runtime_error(where() + "a mask line needs 68 zeros and ones, this one has " +
                                 std::to_string(t.size()) + " entries");
      }
      frame = FapFrame{};
      for (int i = 0; i < kFapCount; ++i) {
        if (t[static_cast<size_t>(i)] != "0" && t[static_cast<size_t>(i)] != "1") {
          throw std::runtime_error(where() + "mask entry " + std::to_string(i + 1) + " is '" +
                                   t[static_cast<size_t>(i)] + "', not 0 or 1");
        }
        if (t[static_cast<size_t>(i)] == "1") frame.mask.set(static_cast<size_t>(i));
      }
      want_mask = false;
      continue;
    }
    size_t need = 1;
    for (int f = 1; f <= kFapCount; ++f) {
      if (frame.has(f)) need += f == 1 ? 4 : f == 2 ? 6 : 1;
    }
    if (t.size() != need) {
      throw std::runtime_error(where() + "the mask above sets " +
                               std::to_string(frame.mask.count()) + " FAPs, which need " +
                               std::to_string(need) + " numbers here, not " +
                               std::to_string(t.size()));
    }
    frame.number = to_int(t[0], where());
    size_t k = 1;
    for (int f = 1; f <= kFapCount; ++f) {
      if (!frame.has(f)) continue;
      if (f == 1) {
        for (auto& v : frame.viseme) v = to_int(t[k++], where());
      } else if (f == 2) {
        for (auto& v : frame.expression) v = to_int(t[k++], where());
      } else {
        frame.value[static_cast<size_t>(f - 1)] = to_int(t[k++], where());
      }
    }
    seq.frames.push_back(frame);
    want_mask = true;
  }
  if (declared < 0) throw std::runtime_error(path.string() + ": empty FAP file (no header)");
  if (!want_mask)
    throw std::runtime_error(path.string() + ":" + std::to_string(line_no) +
                             ": the last mask has no values line");
  if (static_cast<int>(seq.frames.size()) != declared) {
    throw std::runtime_error(path.string() + ": the header says " + std::to_string(declared) +
                             " frames but the file holds " + std::to_string(seq.frames.size()));
  }
  return seq;
}

void write_fap_file(const std::filesystem::path& path, const FapSequence& seq) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot create");
  out << "# MPEG-4 FAP file written by speechface\n";
  std::string name = seq.name.empty() ? "speechface" : seq.name;
  for (char& c : name) {
    if (c == '\n') c = ' ';
  }
  char fps[32];
  std::snprintf(fps, sizeof fps, "%g", seq.fps);
  out << "2.1 " << name << ' ' << fps << ' ' << seq.frames.size() << '\n';
  for (const FapFrame& f : seq.frames) {
    for (int i = 0; i < kFapCount; ++i)
      out << (i ? " " : "") << (f.mask.test(static_cast<size_t>(i)) ? 1 : 0);
    out << '\n' << f.number;
    for (int n = 1; n <= kFapCount; ++n) {
      if (!f.has(n)) continue;
      if (n == 1) {
        for (int v : f.viseme) out << ' ' << v;
      } else if (n == 2) {
        for (int v : f.expression) out << ' ' << v;
      } else {
        out << ' ' << f.value[static_cast<size_t>(n - 1)];
      }
    }
    out << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": writing failed; is the disk full?");
}

}  // namespace speechface::render

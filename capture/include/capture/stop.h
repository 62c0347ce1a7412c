// Stopping a long job (tracking a take, loading a corpus, cross-validation)
// at its next step: the job is handed a std::stop_token and throws Stopped
// once a stop is asked for. What it finished before stays; what it was making
// is not written.
#pragma once

#include <stdexcept>
#include <stop_token>
#include <string>

namespace speechface::capture {

struct Stopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws Stopped, saying where (`during...`: "while tracking take ", id), when
// a stop has been asked for. The words are joined only then.
template <class... Words>
void stop_if_asked(const std::stop_token& stop, const Words&... during) {
  if (stop.stop_requested()) throw Stopped((std::string("stopped ") + ... + during));
}

}  // namespace speechface::capture

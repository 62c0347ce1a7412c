// A process started by a test and killed when the test ends (fake cameras,
// the speechface binary). Also: loopback addresses for fake GigE cameras.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

namespace speechface::test {

class ChildProcess {
 public:
  // Starts argv[0] from PATH; output goes to `log_path` (or /dev/null).
  explicit ChildProcess(const std::vector<std::string>& argv, const std::string& log_path = "");
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void kill(int signal);
  // Waits for it to exit; its exit status, or -1 (killed by a signal).
  int wait();

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

// Makes sure 127.0.0.<n> exists on lo (needs root); false when it cannot.
bool ensure_loopback_address(int n);
// Starts arv-fake-gv-camera-0.8 on 127.0.0.<n> and waits until it answers.
// Empty when the tool or the address is not available.
std::unique_ptr<ChildProcess> start_fake_gige_camera(int n, int lost_per_thousand = 0);

}  // namespace speechface::test

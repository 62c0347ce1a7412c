#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "capture/aravis_camera.h"
#include "test_paths.h"

extern char** environ;

namespace speechface::test {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& log_path) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = log_path.empty() ? "/dev/null" : log_path;
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  if (posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
  posix_spawn_file_actions_destroy(&actions);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && running()) {
    ::kill(pid_, SIGKILL);
    wait();
  }
}

bool ChildProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return true;
  if (r == pid_) exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  pid_ = -1;  // reaped: wait() gives its exit code
  return false;
}

void ChildProcess::kill(int signal) {
  if (pid_ > 0) ::kill(pid_, signal);
}

int ChildProcess::wait() {
  if (pid_ <= 0) return exit_code_;
  int status = 0;
  if (waitpid(pid_, &status, 0) != pid_) return -1;
  pid_ = -1;
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return exit_code_;
}

bool ensure_loopback_address(int n) {
  const std::string addr = "127.0.0." + std::to_string(n);
  if (n == 1) return true;
  if (run_command("ip -4 addr show dev lo | grep -q 'inet " + addr + "/'").exit_code == 0)
    return true;
  return run_command("ip addr add " + addr + "/8 dev lo").exit_code == 0;
}

std::unique_ptr<ChildProcess> start_fake_gige_camera(int n, int lost_per_thousand) {
  if (run_command("command -v arv-fake-gv-camera-0.8").exit_code != 0) return nullptr;
  if (!ensure_loopback_address(n)) return nullptr;
  const std::string addr = "127.0.0." + std::to_string(n);
  std::vector<std::string> argv{"arv-fake-gv-camera-0.8", "-i", addr, "-s",
                                "GV" + std::to_string(n)};
  if (lost_per_thousand > 0) {
    argv.push_back("-r");
    argv.push_back(std::to_string(lost_per_thousand));
  }
  auto child = std::make_unique<ChildProcess>(argv);
  if (child->pid() <= 0) return nullptr;
  for (int i = 0; i < 50; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    for (const auto& d : capture::list_aravis_cameras()) {
      if (d.address == addr) return child;
    }
  }
  return nullptr;
}

}  // namespace speechface::test

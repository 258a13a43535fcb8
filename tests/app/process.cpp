#include "process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "support/file_contents.h"
#include "support/test_paths.h"

extern char** environ;

namespace filosim::test {
namespace {

std::filesystem::path unique_log_folder() {
  static std::atomic<int> counter{0};
  const auto p = std::filesystem::temp_directory_path() / "filosim-tests" / "logs" /
                 (std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace

FilosimProcess::FilosimProcess(const std::vector<std::string>& args,
                               const std::filesystem::path& log_folder, bool stderr_terminal,
                               const std::vector<std::string>& wrapper)
    : out_(log_folder / "stdout.txt"), err_(log_folder / "stderr.txt") {
  std::filesystem::create_directories(log_folder);
  std::vector<std::string> argv_text = wrapper;
  argv_text.push_back(::filosim::test::executable());
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string slave_name;
  if (stderr_terminal) {
    pty_master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (pty_master_ < 0 || grantpt(pty_master_) != 0 || unlockpt(pty_master_) != 0) {
      throw std::runtime_error("cannot open a pseudo-terminal");
    }
    slave_name = ptsname(pty_master_);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, slave_name.c_str(), O_RDWR | O_NOCTTY,
                                     0);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv_text[0]);
}

FilosimProcess::~FilosimProcess() {
  if (!reaped_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
  }
  if (pty_master_ >= 0) close(pty_master_);
}

void FilosimProcess::signal(int signal_number) const { kill(pid_, signal_number); }

void FilosimProcess::drain_pty() {
  if (pty_master_ < 0) return;
  pollfd p{pty_master_, POLLIN, 0};
  char buffer[4096];
  while (poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
    const ssize_t n = read(pty_master_, buffer, sizeof buffer);
    if (n <= 0) break;
    pty_text_.append(buffer, static_cast<std::size_t>(n));
  }
}

bool FilosimProcess::running() {
  drain_pty();
  if (reaped_) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  return !reaped_;
}

ProcessResult FilosimProcess::wait(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status_, 0);
      reaped_ = true;
      break;
    }
    // A full pseudo-terminal would block the child: keep reading it while waiting.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  drain_pty();
  ProcessResult r;
  r.exit_code = WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
  r.out = file_contents(out_);
  r.err = pty_master_ >= 0 ? pty_text_ : file_contents(err_);
  return r;
}

ProcessResult run_filosim(const std::vector<std::string>& args, double timeout_s) {
  FilosimProcess p(args, unique_log_folder());
  return p.wait(timeout_s);
}

bool wait_for_file(FilosimProcess& p, const std::filesystem::path& file, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!std::filesystem::exists(file) && p.running() &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::filesystem::exists(file) && p.running();
}

}  // namespace filosim::test

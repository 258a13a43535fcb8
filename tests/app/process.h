#pragma once
// Running the built filosim executable from a test: its exit status and what it printed.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace filosim::test {

struct ProcessResult {
  int exit_code = -1;  ///< the exit status, or 128 + the signal that killed it
  std::string out;     ///< stdout
  std::string err;     ///< stderr
};

/// A started filosim process whose stdout and stderr go to files in `log_folder`.
class FilosimProcess {
 public:
  /// `stderr_terminal`: stderr is the slave side of a pseudo-terminal (read back by wait()).
  /// `wrapper`: a command that runs filosim for the test, by absolute path and with its own
  /// arguments before filosim's path (e.g. prlimit with a file-size limit).
  FilosimProcess(const std::vector<std::string>& args, const std::filesystem::path& log_folder,
                 bool stderr_terminal = false, const std::vector<std::string>& wrapper = {});
  ~FilosimProcess();
  FilosimProcess(const FilosimProcess&) = delete;
  FilosimProcess& operator=(const FilosimProcess&) = delete;

  void signal(int signal_number) const;
  /// Whether it is still running (reaps it if not).
  bool running();
  /// Waits for the end (killing it after `timeout_s`) and collects its output.
  ProcessResult wait(double timeout_s = 120.0);

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  int pty_master_ = -1;
  std::string pty_text_;
  std::filesystem::path out_, err_;
  void drain_pty();
};

/// Runs filosim with `args` to the end.
ProcessResult run_filosim(const std::vector<std::string>& args, double timeout_s = 120.0);

/// Waits until `file` exists while `p` runs; false if the run ended first or it took longer
/// than `timeout_s`.
bool wait_for_file(FilosimProcess& p, const std::filesystem::path& file, double timeout_s = 120.0);

/// A signal that stops a run, the exit code the run ends with, and its name (test parameters).
struct StopSignal {
  int signal;
  int exit_code;
  const char* name;
};

}  // namespace filosim::test

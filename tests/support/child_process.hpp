#pragma once
// A program run as a child process the way a shell runs it (fork, chdir,
// exec), for tests that need more than std::system: send it real signals
// mid-run, hold it between fork and exec (to know its pid first), give it
// extra environment variables, and measure its peak memory.
//
// Peak memory is VmHWM of /proc/PID/status read at the child's exit (ptrace
// PTRACE_O_TRACEEXIT stops it just before its memory goes away). Not
// ru_maxrss: Linux carries the forking process's resident size over exec,
// so the child's ru_maxrss would be at least this test program's size.
#include <fcntl.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace hocbf::testing {

struct ChildOptions {
  std::filesystem::path workdir = ".";
  std::vector<std::string> environment;  ///< NAME=VALUE entries added (replacing NAME's value)
  bool trace_peak_memory = false;        ///< measure VmHWM at exit (ptrace)
  bool hold_before_exec = false;         ///< wait for release() between fork and exec
};

struct ChildExit {
  int exit_code = -1;    ///< when it exited
  int signal = 0;        ///< when a signal ended it
  long peak_kb = -1;     ///< VmHWM at exit (trace_peak_memory)
  std::string out, err;  ///< what it wrote to stdout and stderr
  double seconds = 0.0;  ///< from start to exit
};

class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, ChildOptions options)
      : options_(std::move(options)), start_(std::chrono::steady_clock::now()) {
    // Outside WORKDIR, so that the child's output never shows among its files.
    static int counter = 0;
    const std::string base =
        (std::filesystem::temp_directory_path() /
         ("hocbf-child-" + std::to_string(::getpid()) + "-" + std::to_string(++counter)))
            .string();
    out_path_ = base + ".stdout";
    err_path_ = base + ".stderr";
    // Everything the child needs is prepared before fork: after it, only
    // async-signal-safe calls (this program may have threads).
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<char*> env;
    const auto replaced = [&](const char* entry) {
      for (const auto& e : options_.environment) {
        const auto eq = e.find('=');
        if (std::strncmp(entry, e.c_str(), eq + 1) == 0) return true;
      }
      return false;
    };
    for (char** e = environ; *e; ++e)
      if (!replaced(*e)) env.push_back(*e);
    for (const auto& e : options_.environment) env.push_back(const_cast<char*>(e.c_str()));
    env.push_back(nullptr);
    const std::string dir = options_.workdir.string();
    if (::pipe(gate_) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::close(gate_[1]);
      if (options_.hold_before_exec) {
        char c;
        while (::read(gate_[0], &c, 1) < 0 && errno == EINTR) {
        }
      }
      ::close(gate_[0]);
      if (::chdir(dir.c_str()) != 0) ::_exit(126);
      const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0) ::_exit(126);
      ::dup2(out, 1);
      ::dup2(err, 2);
      ::close(out);
      ::close(err);
      if (options_.trace_peak_memory) ::ptrace(PTRACE_TRACEME, 0, nullptr, nullptr);
      ::execve(args[0], args.data(), env.data());
      ::_exit(127);
    }
    ::close(gate_[0]);
    if (!options_.hold_before_exec) release();
    if (options_.trace_peak_memory) {
      // The child stops with SIGTRAP at exec (PTRACE_TRACEME).
      int status = 0;
      ::waitpid(pid_, &status, 0);
      ::ptrace(PTRACE_SETOPTIONS, pid_, nullptr,
               reinterpret_cast<void*>(PTRACE_O_TRACEEXIT | PTRACE_O_EXITKILL));
      ::ptrace(PTRACE_CONT, pid_, nullptr, nullptr);
    }
  }
  ~ChildProcess() {
    if (!reaped_) {
      ::kill(pid_, SIGKILL);
      ChildExit ignored;
      reap(ignored, -1.0);
    }
    if (gate_[1] >= 0) ::close(gate_[1]);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// What the child has written to stderr so far.
  std::string err_so_far() const {
    std::ifstream err(err_path_);
    std::stringstream e;
    e << err.rdbuf();
    return e.str();
  }
  /// Lets a child held before exec go on (hold_before_exec).
  void release() {
    if (gate_[1] < 0) return;
    // Only a held child reads the gate (writing to a closed pipe would raise SIGPIPE here).
    if (options_.hold_before_exec) ::write(gate_[1], "x", 1);
    ::close(gate_[1]);
    gate_[1] = -1;
  }
  void send(int signal) const { ::kill(pid_, signal); }
  bool running() {
    if (reaped_ || options_.trace_peak_memory) return !reaped_;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      early_status_ = status;
      reaped_ = true;
    }
    return !reaped_;
  }

  /// Waits for the exit (killing the child after TIMEOUT seconds: then signal is SIGKILL).
  ChildExit wait(double timeout_seconds = 600.0) {
    ChildExit result;
    reap(result, timeout_seconds);
    std::ifstream out(out_path_), err(err_path_);
    std::stringstream o, e;
    o << out.rdbuf();
    e << err.rdbuf();
    result.out = o.str();
    result.err = e.str();
    std::filesystem::remove(out_path_);
    std::filesystem::remove(err_path_);
    return result;
  }

 private:
  void take_status(int status, ChildExit& result) {
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void reap(ChildExit& result, double timeout_seconds) {
    if (reaped_) {
      if (early_status_ >= 0) take_status(early_status_, result);
      return;
    }
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
    bool killed = false;
    while (true) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, timeout_seconds < 0 ? 0 : WNOHANG);
      if (r == 0) {
        if (!killed && std::chrono::steady_clock::now() > deadline) {
          ::kill(pid_, SIGKILL);
          killed = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      if (r < 0) return;
      if (WIFSTOPPED(status)) {  // only when traced
        if ((status >> 8) == (SIGTRAP | (PTRACE_EVENT_EXIT << 8))) {
          result.peak_kb = vm_hwm_kb();
          ::ptrace(PTRACE_CONT, pid_, nullptr, nullptr);
        } else {
          const int sig = WSTOPSIG(status);
          ::ptrace(PTRACE_CONT, pid_, nullptr,
                   reinterpret_cast<void*>(static_cast<long>(sig == SIGTRAP ? 0 : sig)));
        }
        continue;
      }
      take_status(status, result);
      reaped_ = true;
      return;
    }
  }

  long vm_hwm_kb() const {
    std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("VmHWM:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
    }
    return -1;
  }

  ChildOptions options_;
  std::string out_path_, err_path_;
  std::chrono::steady_clock::time_point start_;
  pid_t pid_ = -1;
  int gate_[2] = {-1, -1};
  bool reaped_ = false;
  int early_status_ = -1;
};

/// ASAN_OPTIONS for a child that gets an LD_PRELOAD library: the options this
/// program runs with, plus leave to load the library before the ASan runtime
/// (in a sanitized build; elsewhere the variable is ignored).
inline std::string asan_options_for_preload() {
  const char* current = std::getenv("ASAN_OPTIONS");
  std::string value = current && *current ? std::string(current) + ":" : std::string();
  return "ASAN_OPTIONS=" + value + "verify_asan_link_order=0";
}

/// Polls CONDITION every 10 ms for up to TIMEOUT seconds; true when it held.
inline bool wait_until(const std::function<bool()>& condition, double timeout_seconds) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

}  // namespace hocbf::testing

#pragma once
// Test helpers: unique names per test process, waiting on conditions, child processes.

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "snake_dc/runtime/child_process.hpp"

namespace snake_dc::test {

/// A name unique to this test process ("<base>_<pid>"), so parallel tests never share topics.
inline std::string unique(const std::string& base) { return base + "_" + std::to_string(::getpid()); }
/// A TCP port nothing on 127.0.0.1 listens on now (the kernel's choice for port 0).
inline int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(s);
  return ntohs(a.sin_port);
}

/// A fresh unique name on every call ("<base>_<pid>_<n>").
inline std::string fresh(const std::string& base) {
  static int n = 0;
  return unique(base) + "_" + std::to_string(n++);
}

/// A new empty folder for this test's output, <temp>/<base>_<pid>_<n>: a leftover of an earlier
/// process that had the same pid (pids repeat, the temp folder is not cleaned) is removed first;
/// no live process can own it. Without that, a test that reads "the run folder in it" read an old run.
inline std::filesystem::path fresh_dir(const std::string& base) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fresh(base);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// One CSV line's cells, as numbers.
inline std::vector<double> csv_numbers(const std::string& line) {
  std::vector<double> out;
  std::stringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) out.push_back(std::stod(cell));
  return out;
}

/// The first data row of a CSV file (after its header), as numbers; `header` gets the header line.
inline std::vector<double> first_csv_row(const std::string& file, std::string* header = nullptr) {
  std::ifstream in(file);
  std::string head, row;
  std::getline(in, head);
  std::getline(in, row);
  if (header) *header = head;
  return csv_numbers(row);
}

/// Every data row of a CSV file (after its header), as numbers.
inline std::vector<std::vector<double>> csv_rows(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) rows.push_back(csv_numbers(line));
  return rows;
}

/// A promised bound (a reaction time the README states) stretched for a sanitized build (`./run
/// sanitize`), whose every process runs several times slower: 3x under ThreadSanitizer, 2x under
/// ASan; as stated otherwise, so a normal build checks the promise itself.
inline std::chrono::milliseconds promised(std::chrono::milliseconds bound) {
#if defined(__SANITIZE_THREAD__)
  return 3 * bound;
#elif defined(__SANITIZE_ADDRESS__)
  return 2 * bound;
#else
  return bound;
#endif
}

/// Polls `condition` every 5 ms until true or `timeout`; returns its last value.
inline bool wait_until(const std::function<bool()>& condition,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

/// Path of the executable `program` built by this project (in the build tree's bin/).
inline std::string built(const std::string& program) {
  return std::string(SNAKE_DC_TEST_BINARY_DIR) + "/bin/" + program;
}
/// Path of a file in the source tree.
inline std::string source(const std::string& relative) {
  return std::string(SNAKE_DC_TEST_SOURCE_DIR) + "/" + relative;
}
/// The whole text of the file at `path` ("" when it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A child process with stdout+stderr captured to a file.
class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv) {
    output_path_ = "/tmp/snake_dc_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++) + ".log";
    pid_ = snake_dc::runtime::spawn_process(argv, output_path_);
  }
  ~ChildProcess() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      wait(std::chrono::milliseconds(2000));
    }
  }
  bool started() const { return pid_ > 0; }
  bool running() {
    if (pid_ <= 0 || exited_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
      return false;
    }
    return true;
  }
  void signal(int sig) {
    if (pid_ > 0) ::kill(pid_, sig);
  }
  /// Waits for exit; returns the exit code, or -1 on timeout, -(128 + sig) when killed by a signal.
  int wait(std::chrono::milliseconds timeout) {
    if (!wait_until([&] { return !running(); }, timeout)) return -1;
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    return -(128 + WTERMSIG(status_));
  }
  std::string output() const {
    std::ifstream in(output_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
  std::string output_path_;
};

/// What a config-file loader throws (`Error`) for `text` written to a fresh temporary file, with
/// the file's path cut off (so a test compares ":3: key 'a.b': ..."); "no error" when it loads.
template <class Error, class Load>
std::string config_error(const std::string& text, Load load) {
  const std::string path = ::testing::TempDir() + fresh("config") + ".yaml";
  std::ofstream(path) << text;
  try {
    load(path);
  } catch (const Error& e) {
    const std::string what = e.what();
    return what.rfind(path, 0) == 0 ? what.substr(path.size()) : what;
  }
  return "no error";
}

/// Runs a command to completion; returns exit code and fills `output`.
inline int run_command(std::vector<std::string> argv, std::string& output,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(20000)) {
  ChildProcess child(std::move(argv));
  const int code = child.wait(timeout);
  output = child.output();
  return code;
}

}  // namespace snake_dc::test

#include "snake_dc/runtime/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

namespace snake_dc::runtime {

pid_t spawn_process(const std::vector<std::string>& argv, const std::string& log_path, int stdin_fd,
                    const std::vector<std::string>& environment) {
  if (argv.empty()) return -1;
  // Everything the child needs is prepared before fork(): between fork and exec only
  // async-signal-safe calls (the parent has DDS threads).
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (auto& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env_copy = environment;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const auto equals = entry.find('=');
    const std::string name = equals == std::string::npos ? entry + "=" : entry.substr(0, equals + 1);
    bool replaced = false;
    for (const auto& added : environment) replaced = replaced || added.rfind(name, 0) == 0;
    if (!replaced) env_copy.push_back(entry);
  }
  std::vector<char*> env;
  for (auto& e : env_copy) env.push_back(e.data());
  env.push_back(nullptr);
  // The log is made empty here, before the child exists: opened in the child, a reader of it
  // right after spawn_process() could still see an older process's log of the same name (pids
  // repeat) until the child had run (a loaded machine: a test read "all active" from one).
  const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) {  // parent (or -1)
    if (fd >= 0) close(fd);
    return pid;
  }
  if (fd >= 0) {
    dup2(fd, 1);  // dup2 clears close-on-exec on 1 and 2
    dup2(fd, 2);
  }
  if (stdin_fd >= 0) dup2(stdin_fd, 0);  // dup2 clears close-on-exec on 0
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);  // the child gets SIGTERM/SIGINT normally
  // No child outlives its launcher, however that ends (kill -9 included): the kernel sends
  // SIGTERM when the thread that spawned it exits; a parent already gone means exit now.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(127);
  execve(args[0], args.data(), env.data());
  _exit(127);
}

namespace {
std::string describe(bool exited, int value) {
  if (exited) return "exited with code " + std::to_string(value);
  const char* name = sigabbrev_np(value);
  return "killed by signal " + std::to_string(value) + (name ? " (SIG" + std::string(name) + ")" : std::string());
}
}  // namespace

std::optional<std::string> child_ended(pid_t pid) {
  if (pid <= 0) return std::nullopt;
  siginfo_t info{};
  if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid == 0)
    return std::nullopt;
  return describe(info.si_code == CLD_EXITED, info.si_status);
}

std::string describe_wait_status(int status) {
  if (WIFEXITED(status)) return describe(true, WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return describe(false, WTERMSIG(status));
  return "stopped";
}

std::optional<int> wait_process_for(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

int wait_process(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace snake_dc::runtime

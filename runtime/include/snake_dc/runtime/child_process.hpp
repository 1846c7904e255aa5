#pragma once
/// Starting a program with its output in a log file: how snake_launch starts components,
/// snake_experiment starts snake_launch, the video is encoded by ffmpeg, and the tests start
/// executables. No DDS (library snake_dc::process, below the runtime and the tools).

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace snake_dc::runtime {

/// Starts argv[0] (a path) with stdout and stderr written to `log_path` (truncated), stdin from
/// `stdin_fd` when it is not -1 (the read end of a close-on-exec pipe: the child keeps only it), and
/// SIGINT/SIGTERM unblocked (component mains block them in their own threads). The child gets
/// SIGTERM when the calling thread ends (PR_SET_PDEATHSIG), so no child outlives its launcher:
/// call it from a thread that lives as long as the child should (the main thread). Returns the
/// pid, or -1 when fork() failed; a program that cannot be executed exits with 127. `environment`
/// ("NAME=value") is added to (or replaces in) the child's environment.
pid_t spawn_process(const std::vector<std::string>& argv, const std::string& log_path, int stdin_fd = -1,
                    const std::vector<std::string>& environment = {});

/// Waits for `pid`; its exit code, 128 + signal when a signal ended it, -1 on error.
int wait_process(pid_t pid);

/// Waits up to `timeout` for child `pid` to end and reaps it: its waitpid() status, or nullopt
/// while it still runs (a child gives no event to wait on: polled every 10 ms).
std::optional<int> wait_process_for(pid_t pid, std::chrono::milliseconds timeout);

/// How child `pid` ended, if it has, without reaping it: "exited with code 3", "killed by signal
/// 11 (SIGSEGV)". nullopt while it runs (or when it is not our child).
std::optional<std::string> child_ended(pid_t pid);

/// A waitpid() status in the words of child_ended().
std::string describe_wait_status(int status);

}  // namespace snake_dc::runtime

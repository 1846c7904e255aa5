// Starting a program: its output in the log, its exit code, its stdin from a pipe, and a program
// that cannot be executed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "snake_dc/runtime/child_process.hpp"

using namespace snake_dc::runtime;
namespace fs = std::filesystem;

namespace {

std::string log_file(const std::string& name) {
  return (fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()) + ".log")).string();
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ChildProcess, OutputGoesToTheLogAndTheExitCodeComesBack) {
  const std::string log = log_file("child_exit");
  const pid_t pid = spawn_process({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, log);
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_process(pid), 3);
  EXPECT_EQ(text_of(log), "out\nerr\n");
}

TEST(ChildProcess, StdinComesFromThePipeAndItsEndEndsTheChild) {
  const std::string log = log_file("child_stdin");
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
  const pid_t pid = spawn_process({"/bin/cat"}, log, fds[0]);
  ::close(fds[0]);
  ASSERT_GT(pid, 0);
  const std::string frames = "frame 1\nframe 2\n";
  ASSERT_EQ(::write(fds[1], frames.data(), frames.size()), static_cast<ssize_t>(frames.size()));
  ::close(fds[1]);  // cat holds no copy of the write end (close-on-exec), so it sees the end
  EXPECT_EQ(wait_process(pid), 0);
  EXPECT_EQ(text_of(log), frames);
}

TEST(ChildProcess, AProgramThatCannotBeExecutedExitsWith127) {
  const pid_t pid = spawn_process({"/nonexistent/program"}, log_file("child_missing"));
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_process(pid), 127);
  EXPECT_EQ(wait_process(pid), -1);  // reaped: nothing left to wait for
}

TEST(ChildProcess, TheEnvironmentGivenIsAddedToOrReplacesTheParents) {
  ::setenv("SNAKE_DC_TEST_REPLACED", "parent", 1);
  const std::string log = log_file("child_environment");
  const pid_t pid = spawn_process({"/bin/sh", "-c", "echo $SNAKE_DC_TEST_ADDED $SNAKE_DC_TEST_REPLACED $HOME"}, log, -1,
                                  {"SNAKE_DC_TEST_ADDED=added", "SNAKE_DC_TEST_REPLACED=child"});
  ::unsetenv("SNAKE_DC_TEST_REPLACED");
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_process(pid), 0);
  EXPECT_EQ(text_of(log), std::string("added child ") + (std::getenv("HOME") ? std::getenv("HOME") : "") + "\n");
}

// The log is empty when spawn_process returns, before the child has run: a log of the same name
// (pids repeat; the ChildProcess helper names its logs by pid) read right after the spawn must not
// be an older process's. On one CPU the parent runs on after fork, so a log truncated by the
// child was still the old one here nearly every time.
TEST(ChildProcess, TheLogIsEmptyWhenSpawnReturnsNotAnOlderProcesssOfTheSameName) {
  cpu_set_t all, one;
  ASSERT_EQ(::sched_getaffinity(0, sizeof(all), &all), 0);
  CPU_ZERO(&one);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &all)) {
      CPU_SET(cpu, &one);
      break;
    }
  ASSERT_EQ(::sched_setaffinity(0, sizeof(one), &one), 0);
  struct Unpin {  // the other CPUs back however the test ends (an ASSERT returns early)
    cpu_set_t& cpus;
    ~Unpin() { ::sched_setaffinity(0, sizeof(cpus), &cpus); }
  } unpin{all};
  const std::string log = log_file("child_stale");
  int stale = 0;
  for (int i = 0; i < 20; ++i) {
    std::ofstream(log) << "all active\n";  // what an older process of this name wrote
    const pid_t pid = spawn_process({"/bin/sh", "-c", "echo new"}, log);
    if (text_of(log).find("all active") != std::string::npos) ++stale;
    ASSERT_GT(pid, 0);
    EXPECT_EQ(wait_process(pid), 0);
    EXPECT_EQ(text_of(log), "new\n");
  }
  EXPECT_EQ(stale, 0) << "of 20 spawns, read the older log right after the spawn";
}

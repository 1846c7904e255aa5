#include "snake_dc/experiment/worker_pool.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "snake_dc/experiment/trial_record.hpp"
#include "snake_dc/runtime/child_process.hpp"

namespace snake_dc::experiment {
namespace {

/// A worker: trials until the counter runs past the plan, then exit (never returns).
[[noreturn]] void work(const ExperimentConfig& config, const std::vector<TrialSpec>& plan,
                       std::atomic<std::size_t>& next, int fd) {
  FILE* out = fdopen(fd, "w");
  for (std::size_t k = next.fetch_add(1); k < plan.size(); k = next.fetch_add(1)) {
    double reported = 0;
    const TrialResult r = run_trial_in_process(config, plan[k], [&](double t) {
      std::fprintf(out, "P %.3f\n", t - reported);
      std::fflush(out);
      reported = t;
    });
    const std::string record = encode_trial_record(r);
    std::fwrite(record.data(), 1, record.size(), out);
    std::fflush(out);
  }
  std::fclose(out);
  _exit(0);
}

/// Reads one worker's pipe: progress lines and records, until the worker closes it.
void read_worker(FILE* in, const ExperimentConfig& config, const std::vector<TrialSpec>& plan,
                 std::vector<TrialResult>& results, std::mutex& results_mutex, const WorkerCallbacks& callbacks) {
  std::string line;
  char chunk[4096];
  while (std::fgets(chunk, sizeof(chunk), in)) {
    line += chunk;
    if (line.back() != '\n') continue;  // a longer line: keep reading
    if (line[0] == 'P') {
      if (callbacks.simulated) callbacks.simulated(std::atof(line.c_str() + 2));
    } else if (line.rfind("R ", 0) == 0) {
      std::string record;
      while (std::fgets(chunk, sizeof(chunk), in)) {
        record += chunk;
        if (record.size() >= 5 && record.compare(record.size() - 5, 5, "\nend\n") == 0) break;
      }
      std::istringstream stream(record);
      TrialResult r;
      if (decode_trial_record(line.substr(0, line.size() - 1), stream, r)) {
        const auto it =
            std::find_if(plan.begin(), plan.end(), [&](const TrialSpec& t) { return t.index == r.spec.index; });
        if (it != plan.end()) {
          r.spec = *it;
          r.metrics = trial_metrics(r.trajectory, config.jam, config.duration);
          if (callbacks.trial_done) callbacks.trial_done(r);
          std::lock_guard<std::mutex> lock(results_mutex);
          results[static_cast<std::size_t>(it - plan.begin())] = std::move(r);
        }
      }
    }
    line.clear();
  }
  std::fclose(in);
}

}  // namespace

std::vector<TrialResult> run_trials_in_workers(const ExperimentConfig& config, const std::vector<TrialSpec>& plan,
                                               int jobs, const WorkerCallbacks& callbacks) {
  auto* next = static_cast<std::atomic<std::size_t>*>(
      mmap(nullptr, sizeof(std::atomic<std::size_t>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  if (next == MAP_FAILED) throw std::runtime_error("cannot map the shared trial counter");
  new (next) std::atomic<std::size_t>(0);
  std::vector<pid_t> pids;
  std::vector<FILE*> pipes;
  for (int w = 0; w < std::max(1, jobs); ++w) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("cannot create a pipe for worker " + std::to_string(w));
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start worker " + std::to_string(w));
    if (pid == 0) {
      close(fds[0]);
      for (FILE* f : pipes) std::fclose(f);  // the other workers' pipes are not ours
      work(config, plan, *next, fds[1]);
    }
    close(fds[1]);
    pids.push_back(pid);
    pipes.push_back(fdopen(fds[0], "r"));
  }
  if (callbacks.started) callbacks.started(pids);
  std::vector<TrialResult> results(plan.size());
  std::mutex results_mutex;
  std::vector<std::thread> readers;
  for (FILE* in : pipes)
    readers.emplace_back([&, in] { read_worker(in, config, plan, results, results_mutex, callbacks); });
  for (auto& r : readers) r.join();
  int crashed = 0;
  for (pid_t pid : pids) crashed += runtime::wait_process(pid) != 0;
  munmap(next, sizeof(std::atomic<std::size_t>));
  for (std::size_t k = 0; k < plan.size(); ++k) {
    if (!results[k].trajectory.empty() || !results[k].error.empty()) continue;
    results[k].spec = plan[k];
    results[k].error = "no result: its worker process died (" + std::to_string(crashed) + " of " +
                       std::to_string(pids.size()) + " workers did)";
  }
  return results;
}

}  // namespace snake_dc::experiment

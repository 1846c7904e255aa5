#pragma once
/// The launch's Traverse goal (LaunchSpec::traverse), sent to the controller's action once every
/// node is active: one row of traverse.csv per feedback message, the result for summary.json.
/// Its own thread: it resends until the controller accepts (it refuses before its odometry
/// runs), then waits for the result; the destructor stops waiting (the controller's
/// deactivation at the run's end aborts a goal still running).

#include <atomic>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/launch/run_summary.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::launch {

class TraverseGoalSender {
 public:
  /// `action`: the controller's action name (/snake/traverse).
  TraverseGoalSender(runtime::DdsParticipant& participant, const std::string& action, const TraverseGoalSpec& goal,
                     const std::string& csv_path);
  ~TraverseGoalSender();
  TraverseGoalSender(const TraverseGoalSender&) = delete;
  TraverseGoalSender& operator=(const TraverseGoalSender&) = delete;

  /// What came back so far.
  TraverseRecord record() const;

 private:
  struct Client;
  void run(TraverseGoalSpec goal);
  mutable std::mutex mutex_;
  TraverseRecord record_;
  std::ofstream csv_;
  std::atomic<bool> stop_{false};
  std::unique_ptr<Client> client_;
  std::thread thread_;
};

}  // namespace snake_dc::launch

#include "snake_dc/launch/traverse_goal_sender.hpp"

#include <iostream>

#include "snake_dc/interfaces/traverse_action.hpp"
#include "snake_dc/runtime/action_client.hpp"

namespace snake_dc::launch {

using interfaces::TraverseAction;
using std::chrono::milliseconds;

struct TraverseGoalSender::Client {
  template <class... Args>
  explicit Client(Args&&... args) : client(std::forward<Args>(args)...) {}
  runtime::ActionClient<TraverseAction> client;
};

TraverseGoalSender::TraverseGoalSender(runtime::DdsParticipant& participant, const std::string& action,
                                       const TraverseGoalSpec& goal, const std::string& csv_path)
    : csv_(csv_path) {
  if (!csv_) throw std::runtime_error("cannot write " + csv_path);
  csv_ << "elapsed,distance_remaining,progress,heading_error,distance_travelled,jammed,jammed_time\n";
  record_.status = "not accepted";
  client_ = std::make_unique<Client>(participant, action, runtime::ServiceFormat::kFastrtps,
                                     runtime::ActionClient<TraverseAction>::FeedbackCallback(
                                         [this](const runtime::GoalId&, const TraverseAction::Feedback& f) {
                                           std::lock_guard<std::mutex> lock(mutex_);
                                           csv_ << f.elapsed() << "," << f.distance_remaining() << "," << f.progress()
                                                << "," << f.heading_error() << "," << f.distance_travelled() << ","
                                                << (f.jammed() ? 1 : 0) << "," << f.jammed_time() << "\n";
                                           ++record_.feedback;
                                         }));
  thread_ = std::thread([this, goal] { run(goal); });
}

TraverseGoalSender::~TraverseGoalSender() {
  stop_ = true;
  thread_.join();
  client_.reset();  // no feedback after this
}

TraverseRecord TraverseGoalSender::record() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return record_;
}

void TraverseGoalSender::run(TraverseGoalSpec spec) {
  auto& client = client_->client;
  if (!client.wait_for_server(milliseconds(10000))) {
    std::cerr << "snake_launch: warning: no Traverse action server answered; the goal was not sent" << std::endl;
    return;
  }
  TraverseAction::Goal goal;
  goal.target().x(spec.x);
  goal.target().y(spec.y);
  goal.relative(spec.relative);
  goal.tolerance(spec.tolerance);
  goal.timeout(spec.timeout);
  std::optional<runtime::GoalId> id;
  while (!stop_ && !id) {  // refused until the controller's odometry runs
    if (const auto r = client.send_goal(goal, milliseconds(2000)); r && r->accepted) {
      id = r->id;
    } else {
      std::this_thread::sleep_for(milliseconds(200));
    }
  }
  if (!id) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    record_.status = "running";
  }
  std::cout << "\nsnake_launch: Traverse goal " << runtime::to_string(*id) << " accepted" << std::endl;
  while (!stop_ && !runtime::is_terminal(client.status(*id))) std::this_thread::sleep_for(milliseconds(20));
  if (stop_) return;
  const auto result = client.get_result(*id, milliseconds(5000));
  if (!result) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& r = result->result;
  record_.status = runtime::to_string(result->status);
  record_.outcome = r.outcome();
  record_.message = r.message();
  record_.distance_made_good = r.distance_made_good();
  record_.distance_remaining = r.distance_remaining();
  record_.distance_travelled = r.distance_travelled();
  record_.elapsed = r.elapsed();
  std::cout << "\nsnake_launch: Traverse goal " << record_.status << ": " << r.message() << " (made good "
            << r.distance_made_good() << " m, " << r.distance_remaining() << " m left, " << r.elapsed() << " s)"
            << std::endl;
}

}  // namespace snake_dc::launch

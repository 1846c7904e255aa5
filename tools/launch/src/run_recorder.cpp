#include "snake_dc/launch/run_recorder.hpp"

#include "snake_dc/geometry/body_attitude.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <stdexcept>

#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::launch {
namespace {

const char* kModeNames[] = {"NC", "PDC", "NDC"};
const char* kObstaclesHeader = "x,y,radius,sx,sy,yaw,z,sz\n";

std::uint8_t known_mode(std::uint8_t mode) { return mode < 3 ? mode : 0; }

void open(std::ofstream& file, const std::filesystem::path& path) {
  file.open(path);
  if (!file) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace

RunRecorder::RunRecorder(const std::string& run_dir, double duration_s)
    : duration_s_(duration_s), obstacles_path_(std::filesystem::path(run_dir) / "obstacles.csv") {
  const std::filesystem::path dir(run_dir);
  std::ofstream obstacles;
  open(obstacles, obstacles_path_);
  obstacles << kObstaclesHeader;  // no simulator, no field: the header alone
  open(joint_states_, dir / "joint_states.csv");
  open(joint_commands_, dir / "joint_commands.csv");
  open(controller_state_, dir / "controller_state.csv");
  open(regions_, dir / "regions.csv");
  open(ground_truth_, dir / "ground_truth.csv");
  ground_truth_ << std::setprecision(17);  // full precision: trajectories are compared across runs
  controller_state_ << "t,strategy,holding,plane,window,s_left,s_right,nominal,amplitude,rate,force,absition,mode\n";
  regions_ << "t,frame,plane,region,s_begin,s_end,deviation,friction_offset,absition,mode\n";
}

void RunRecorder::on_obstacles(const visualization_msgs::msg::MarkerArray& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  // The latest field replaces the file (a reset with a new seed publishes a new one).
  std::ofstream obstacles;
  open(obstacles, obstacles_path_);
  obstacles << kObstaclesHeader;
  for (const auto& marker : m.markers()) {
    const auto& p = marker.pose().position();
    const auto& q = marker.pose().orientation();
    const double yaw = std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
    if (marker.type() == visualization_msgs::msg::Marker_Constants::CYLINDER)  // a peg: radius, centre height
      obstacles << p.x() << "," << p.y() << "," << marker.scale().x() / 2 << ",0,0," << yaw << "," << p.z() << ",0\n";
    else  // a rock's box
      obstacles << p.x() << "," << p.y() << ",0," << marker.scale().x() << "," << marker.scale().y() << "," << yaw
                << "," << p.z() << "," << marker.scale().z() << "\n";
  }
}

void RunRecorder::on_joint_states(const sensor_msgs::msg::JointState& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  if (!joint_states_header_) {
    joint_states_ << "t";
    for (std::size_t i = 0; i < m.position().size(); ++i) joint_states_ << ",q" << i;
    for (std::size_t i = 0; i < m.effort().size(); ++i) joint_states_ << ",effort" << i;
    joint_states_ << "\n";
    joint_states_header_ = true;
  }
  joint_states_ << runtime::to_seconds(m.header().stamp());
  for (double v : m.position()) joint_states_ << "," << v;
  for (double v : m.effort()) joint_states_ << "," << v;
  joint_states_ << "\n";
}

void RunRecorder::on_joint_commands(const snake_msgs::msg::JointCommand& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  if (!joint_commands_header_) {
    joint_commands_ << "t";
    for (std::size_t i = 0; i < m.position().size(); ++i) joint_commands_ << ",q" << i;
    joint_commands_ << "\n";
    joint_commands_header_ = true;
  }
  joint_commands_ << runtime::to_seconds(m.header().stamp());
  for (double v : m.position()) joint_commands_ << "," << v;
  joint_commands_ << "\n";
}

void RunRecorder::count_mode(std::map<std::uint32_t, std::uint8_t>& last, std::uint32_t key, std::uint8_t mode,
                             bool counts) {
  auto it = last.find(key);
  if (counts && it != last.end() && it->second != mode) {
    ++mode_switches_;
    dc_episodes_ += it->second == 0 ? 1 : 0;
  }
  last[key] = mode;
}

void RunRecorder::on_controller_state(const snake_msgs::msg::ControllerState& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const double t = runtime::to_seconds(m.header().stamp());
  // Past the end: not part of the run (how many arrive before deactivation depends on the wall
  // clock, and the run's counts must not).
  if (duration_s_ > 0 && t > duration_s_ + 1e-9) return;
  const double dt = last_controller_time_ >= 0 ? t - last_controller_time_ : 0.0;
  last_controller_time_ = t;
  rejected_states_ = m.rejected_joint_states();
  std::string modes;
  for (const auto& [plane, state] : {std::pair{"lateral", &m.lateral()}, std::pair{"dorsal", &m.dorsal()}}) {
    if (state->windows().empty()) continue;
    const std::uint32_t plane_bit = plane == std::string("lateral") ? 0u : 1u;
    // In the region frame the modes live on the regions: a window crossing into a region of
    // another mode is no switch.
    const bool by_region = state->absition_frame() == "region";
    for (std::size_t r = 0; r < state->regions().size(); ++r) {
      const auto& g = state->regions()[r];
      const std::uint8_t mode = known_mode(g.mode());
      regions_ << t << "," << state->absition_frame() << "," << plane << "," << r << "," << g.s_begin() << ","
               << g.s_end() << "," << g.deviation() << "," << g.friction_offset() << "," << g.absition() << ","
               << kModeNames[mode] << "\n";
      count_mode(last_region_mode_, static_cast<std::uint32_t>(r) * 2u + plane_bit, mode, by_region);
    }
    modes += std::string(plane_bit == 0 ? " L[" : " D[");
    for (const auto& w : state->windows()) {
      const std::uint8_t mode = known_mode(w.mode());
      controller_state_ << t << "," << m.strategy() << "," << m.holding() << "," << plane << "," << w.id() << ","
                        << w.s_left() << "," << w.s_right() << "," << w.nominal_amplitude() << "," << w.amplitude()
                        << "," << w.amplitude_rate() << "," << w.force() << "," << w.absition() << ","
                        << kModeNames[mode] << "\n";
      // Only windows on the body count toward time in mode.
      const double on_body = std::clamp(std::min(w.s_right(), 1.0) - std::max(w.s_left(), 0.0), 0.0, 1.0);
      if (on_body > 0) mode_seconds_[std::string(plane) + "." + kModeNames[mode]] += dt;
      count_mode(last_window_mode_, w.id() * 2u + plane_bit, mode, !by_region);
      if (on_body > 0) modes += std::string(kModeNames[mode]) + " ";
    }
    if (modes.back() == ' ') modes.pop_back();
    modes += "]";
  }
  modes_now_ = modes;
}

void RunRecorder::on_ground_truth(const snake_msgs::msg::BodyState& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const double t = runtime::to_seconds(m.header().stamp());
  if (duration_s_ > 0 && t > duration_s_ + 1e-9) {  // past the end: not part of the run
    sim_time_ = t;
    return;
  }
  if (!ground_truth_header_) {
    ground_truth_ << "t,cx,cy,cz,vx,vy,contacts";
    for (std::size_t i = 0; i < m.link_poses().size(); ++i) ground_truth_ << ",x" << i << ",y" << i;
    for (std::size_t i = 0; i < m.link_poses().size(); ++i)
      ground_truth_ << ",z" << i;  // after: readers of x, y keep their columns
    for (std::size_t i = 0; i < m.link_poses().size(); ++i) ground_truth_ << ",roll" << i;  // and after the heights
    ground_truth_ << "\n";
    ground_truth_header_ = true;
  }
  const Eigen::Vector3d c(m.geometric_center().x(), m.geometric_center().y(), m.geometric_center().z());
  if (!have_start_) {
    start_ = c;
    last_ = c;
    have_start_ = true;
  }
  path_length_ += (c - last_).head<2>().norm();
  last_ = c;
  sim_time_ = t;
  ++samples_;
  ground_truth_ << t << "," << c.x() << "," << c.y() << "," << c.z() << "," << m.center_velocity().x() << ","
                << m.center_velocity().y() << "," << m.contact_count();
  for (const auto& p : m.link_poses()) ground_truth_ << "," << p.position().x() << "," << p.position().y();
  for (const auto& p : m.link_poses()) ground_truth_ << "," << p.position().z();
  for (const auto& p : m.link_poses()) {
    const auto& q = p.orientation();
    ground_truth_ << "," << geometry::link_roll({q.x(), q.y(), q.z(), q.w()});
  }
  ground_truth_ << "\n";
}

void RunRecorder::on_hal_diagnostics(const snake_msgs::msg::HalDiagnostics& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  hal_ = m;
  have_hal_ = true;
}

RunRecorder::Progress RunRecorder::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {sim_time_, (last_ - start_).head<2>().norm(), modes_now_};
}

void RunRecorder::finish(RunSummary& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
  // A file no message reached still gets the columns it can name.
  if (!joint_states_header_) joint_states_ << "t\n";
  if (!joint_commands_header_) joint_commands_ << "t\n";
  if (!ground_truth_header_) ground_truth_ << "t,cx,cy,cz,vx,vy,contacts\n";
  for (auto* f : {&joint_states_, &joint_commands_, &controller_state_, &regions_, &ground_truth_}) f->close();
  s.sim_time_s = duration_s_ > 0 ? std::min(sim_time_, duration_s_) : sim_time_;
  const Eigen::Vector3d displacement = last_ - start_;
  s.displacement_xy_m = {displacement.x(), displacement.y()};
  s.path_length_m = path_length_;
  s.mode_switches = mode_switches_;
  s.dc_episodes = dc_episodes_;
  s.window_seconds_in_mode = mode_seconds_;
  s.rejected = {{"controller_joint_states", rejected_states_}};
  if (have_hal_)
    s.rejected.insert(s.rejected.end(), {{"hal_non_finite", hal_.rejected_non_finite()},
                                         {"hal_wrong_length", hal_.rejected_wrong_length()},
                                         {"hal_out_of_order", hal_.rejected_out_of_order()},
                                         {"hal_stale_holds", hal_.stale_holds()},
                                         {"hal_clamped_position", hal_.clamped_position()},
                                         {"hal_slewed", hal_.slewed()},
                                         {"hal_rejected_feedback", hal_.rejected_feedback()}});
  s.ground_truth_samples = samples_;
}

}  // namespace snake_dc::launch

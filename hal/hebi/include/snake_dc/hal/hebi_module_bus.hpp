#pragma once
/// The module bus on real HEBI modules (the SEA Snake's): a HEBI group through HEBI's C API
/// (libhebi.so.2), or HEBI's own imitation group, which returns what it is commanded as feedback.
///
/// open():  checks the library's version (major 2), makes the group (imitation, or a lookup of the
///          family and the names head to tail within lookup_timeout; the host must have a network
///          interface besides loopback: libhebi 2.0.0 crashes in its lookup without one), sets and
///          reads back the feedback rate and command lifetime, and starts feedback.
/// Feedback: HEBI's background thread calls the handler with one FeedbackFrame per group feedback,
///          module i of the group as the i-th id given (body order); fields a module does not send
///          are marked unreported (FeedbackField), never read as zero.
/// write(): position (HEBI's high-resolution angle) and feed-forward velocity in position mode, the
///          held angle in hold, NaN set points in limp (no controller acts); effort limits +-torque_limit;
///          every other field unsent. Thread safe; one reused HEBI command, no allocation.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "snake_dc/hal/hebi_bus_settings.hpp"
#include "snake_dc/hal/module_bus.hpp"

// HEBI's opaque handles (hebi.h), declared here so that users of the bus need not include hebi.h.
struct HebiGroup_;
struct HebiGroupFeedback_;

namespace snake_dc::hal {

/// HEBI's library version, "major.minor.revision".
std::string hebi_library_version();
/// Empty when the bus can use a HEBI C API of this version (major 2: libhebi.so.2's interface),
/// else why not.
std::string hebi_version_problem(int major, int minor, int revision);

class HebiModuleBus : public ModuleBus {
 public:
  /// `ids`: the calibration's module ids in body order, one per group module.
  HebiModuleBus(HebiBusSettings settings, std::vector<std::uint16_t> ids);
  ~HebiModuleBus() override;
  bool open(FeedbackHandler handler, std::string& error) override;
  void close() override;
  bool write(const modules::CommandFrame& frame) override;
  std::vector<std::pair<std::string, std::string>> describe() const override;

  /// What the group reports now (read back from HEBI): feedback rate, Hz, and command lifetime, s.
  double feedback_frequency() const;
  double command_lifetime() const;
  /// The effort limits (N·m) of module `index`'s last command, read back from HEBI's command object.
  std::pair<double, double> effort_limits(std::size_t index) const;
  /// HEBI's group, for tools and tests that talk to the library directly (null before open()).
  ::HebiGroup_* group() const;

 private:
  struct Group;
  static void on_group_feedback(::HebiGroupFeedback_* feedback, void* bus);  // HEBI's C handler
  void on_feedback(::HebiGroupFeedback_* feedback);

  HebiBusSettings settings_;
  std::vector<std::uint16_t> ids_;
  std::vector<int> index_of_id_;  // id -> group index, -1 for none
  mutable std::mutex mutex_;      // the group and the command
  std::unique_ptr<Group> group_;
  FeedbackHandler handler_;
  modules::FeedbackFrame frame_;  // reused by HEBI's feedback thread
  std::int64_t first_receive_us_ = -1, first_stamp_ns_ = 0;
};

}  // namespace snake_dc::hal

#include "snake_dc/hal/hebi_module_bus.hpp"

#include <hebi.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "snake_dc/hal/hebi_lookup.hpp"

namespace snake_dc::hal {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// Field bits as HEBI's own C++ API reads them (message_helpers.cpp): one bit per field, at the
// field type's offset into the message's bitfield (the metadata is fixed for a loaded library).
const HebiFeedbackMetadata& feedback_metadata() {
  static const HebiFeedbackMetadata m = [] {
    HebiFeedbackMetadata data{};
    hebiFeedbackGetMetadata(&data);
    return data;
  }();
  return m;
}
const HebiCommandMetadata& command_metadata() {
  static const HebiCommandMetadata m = [] {
    HebiCommandMetadata data{};
    hebiCommandGetMetadata(&data);
    return data;
  }();
  return m;
}
bool bit(const std::int32_t* bits, std::uint32_t i) {
  return ((static_cast<std::uint32_t>(bits[i / 32]) >> (i % 32)) & 1u) != 0;
}
void set_bit(std::int32_t* bits, std::uint32_t i) {
  bits[i / 32] = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits[i / 32]) | (1u << (i % 32)));
}

double angle(const HebiHighResAngleStruct& a) {
  return static_cast<double>(a.revolutions_) * kTwoPi + static_cast<double>(a.offset_);
}
void set_angle(HebiCommandRef& ref, HebiCommandHighResAngleField field, double value) {
  auto& a = ref.high_res_angle_fields_[field];
  if (std::isfinite(value)) {
    const double revolutions = std::floor(value / kTwoPi);
    a.revolutions_ = static_cast<std::int64_t>(revolutions);
    a.offset_ = static_cast<float>(value - revolutions * kTwoPi);
  } else {
    a.revolutions_ = 0;
    a.offset_ = std::numeric_limits<float>::quiet_NaN();
  }
  set_bit(ref.message_bitfield_,
          command_metadata().high_res_angle_field_bitfield_offset_ + static_cast<std::uint32_t>(field));
}
void set_float(HebiCommandRef& ref, HebiCommandFloatField field, double value) {
  ref.float_fields_[field] = static_cast<float>(value);
  set_bit(ref.message_bitfield_, command_metadata().float_field_bitfield_offset_ + static_cast<std::uint32_t>(field));
}

std::int64_t system_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

std::string hebi_library_version() {
  std::int32_t major = 0, minor = 0, revision = 0;
  hebiGetLibraryVersion(&major, &minor, &revision);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(revision);
}

std::string hebi_version_problem(int major, int minor, int revision) {
  if (major == 2) return "";
  return "HEBI's C API " + std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(revision) +
         " is loaded; the HEBI bus needs major version 2 (libhebi.so.2)";
}

struct HebiModuleBus::Group {
  HebiLookupPtr lookup = nullptr;
  HebiGroupPtr group = nullptr;
  HebiGroupCommandPtr command = nullptr;
  ~Group() {
    if (group) {
      hebiGroupClearFeedbackHandlers(group);
      hebiGroupRelease(group);  // stops its feedback thread
    }
    if (command) hebiGroupCommandRelease(command);
    if (lookup) hebiLookupRelease(lookup);
  }
};

void HebiModuleBus::on_group_feedback(HebiGroupFeedbackPtr feedback, void* bus) {
  static_cast<HebiModuleBus*>(bus)->on_feedback(feedback);
}

HebiModuleBus::HebiModuleBus(HebiBusSettings settings, std::vector<std::uint16_t> ids)
    : settings_(std::move(settings)), ids_(std::move(ids)) {
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (ids_[i] >= index_of_id_.size()) index_of_id_.resize(ids_[i] + 1u, -1);
    index_of_id_[ids_[i]] = static_cast<int>(i);
  }
}

HebiModuleBus::~HebiModuleBus() { close(); }

bool HebiModuleBus::open(FeedbackHandler handler, std::string& error) {
  close();
  std::int32_t major = 0, minor = 0, revision = 0;
  hebiGetLibraryVersion(&major, &minor, &revision);
  error = hebi_version_problem(major, minor, revision);
  if (!error.empty()) return false;
  const std::size_t n = ids_.size();
  auto g = std::make_unique<Group>();
  if (settings_.imitation) {
    g->group = hebiGroupCreateImitation(n);
  } else {
    const auto& names = settings_.names;
    std::set<std::string> seen;
    for (const auto& name : names)
      if (!seen.insert(name).second) {
        error = "hebi.names lists '" + name + "' twice";
        return false;
      }
    if (names.size() != n) {
      error = "hebi.names lists " + std::to_string(names.size()) + " modules, the calibration " + std::to_string(n);
      return false;
    }
    const std::string reason = hebi_lookup_unavailable_reason();
    if (!reason.empty()) {
      error = "cannot look up HEBI modules: " + reason;
      return false;
    }
    g->lookup = hebiLookupCreate(nullptr, 0);
    std::vector<const char*> name_ptrs;
    for (const auto& name : names) name_ptrs.push_back(name.c_str());
    const char* family = settings_.family.c_str();
    const auto timeout_ms = static_cast<std::int32_t>(std::lround(settings_.lookup_timeout * 1000.0));
    g->group = g->lookup ? hebiGroupCreateFromNames(g->lookup, &family, 1, name_ptrs.data(), n, timeout_ms) : nullptr;
    if (!g->group) {
      std::set<std::string> found;
      if (g->lookup)
        for (const auto& e : hebi_lookup_entries(g->lookup))
          if (settings_.family == "*" || settings_.family == e.family) found.insert(e.name);
      std::vector<std::string> missing;
      for (const auto& name : names)
        if (!found.count(name)) missing.push_back(name);
      error = "no HEBI modules of family '" + settings_.family + "' answered to every name within " +
              std::to_string(settings_.lookup_timeout) + " s (hebi.lookup_timeout); not found: " + join(missing);
      return false;
    }
  }
  if (!g->group) {
    error = "HEBI could not make an imitation group of " + std::to_string(n) + " modules";
    return false;
  }
  if (hebiGroupGetSize(g->group) != n) {
    error = "the HEBI group has " + std::to_string(hebiGroupGetSize(g->group)) + " modules, the calibration " +
            std::to_string(n);
    return false;
  }
  const auto frequency = static_cast<float>(settings_.feedback_frequency);
  if (hebiGroupSetFeedbackFrequencyHz(g->group, frequency) != HebiStatusSuccess ||
      std::abs(hebiGroupGetFeedbackFrequencyHz(g->group) - frequency) > 1e-3f * frequency) {
    error = "hebi.feedback_frequency: HEBI did not take " + std::to_string(settings_.feedback_frequency) + " Hz";
    return false;
  }
  const auto lifetime_ms = static_cast<std::int32_t>(std::lround(settings_.command_lifetime * 1000.0));
  if (hebiGroupSetCommandLifetime(g->group, lifetime_ms) != HebiStatusSuccess ||
      hebiGroupGetCommandLifetime(g->group) != lifetime_ms) {
    error = "hebi.command_lifetime: HEBI did not take " + std::to_string(lifetime_ms) + " ms (it reads back " +
            std::to_string(hebiGroupGetCommandLifetime(g->group)) + " ms)";
    return false;
  }
  g->command = hebiGroupCommandCreate(n);
  frame_.modules.assign(n, {});
  first_receive_us_ = -1;
  handler_ = std::move(handler);
  HebiGroupPtr group = g->group;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    group_ = std::move(g);
  }
  hebiGroupRegisterFeedbackHandler(group, on_group_feedback, this);
  return true;
}

void HebiModuleBus::close() {
  std::unique_ptr<Group> g;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    g = std::move(group_);
  }
  g.reset();  // outside the lock: HEBI's feedback thread may be in write() until the group is released
}

void HebiModuleBus::on_feedback(HebiGroupFeedbackPtr feedback) {
  const auto& m = feedback_metadata();
  const std::size_t n = ids_.size();
  if (hebiGroupFeedbackGetSize(feedback) != n) return;
  std::int64_t receive_us = -1;
  for (std::size_t i = 0; i < n; ++i) {
    HebiFeedbackRef ref{};
    hebiFeedbackGetReference(hebiGroupFeedbackGetModuleFeedback(feedback, i), &ref);
    modules::RawFeedback& r = frame_.modules[i];
    r = modules::RawFeedback{};
    r.id = ids_[i];
    r.reported = 0;
    const std::int32_t* bits = ref.message_bitfield_;
    // A float field holds a reading when its bit is set and it is a number.
    auto read = [&](HebiFeedbackFloatField field, double& out, std::uint32_t flag) {
      const float v = ref.float_fields_[field];
      if (!bit(bits, m.float_field_bitfield_offset_ + static_cast<std::uint32_t>(field)) || !std::isfinite(v)) return;
      out = v;
      r.reported |= flag;
    };
    if (bit(bits, m.high_res_angle_field_bitfield_offset_ + HebiFeedbackHighResAnglePosition)) {
      r.output_angle = angle(ref.high_res_angle_fields_[HebiFeedbackHighResAnglePosition]);
      r.reported |= modules::kFieldOutputAngle;  // a NaN angle stays one: the HAL refuses the frame
    }
    read(HebiFeedbackFloatVelocity, r.velocity, modules::kFieldVelocity);
    read(HebiFeedbackFloatEffort, r.effort, modules::kFieldEffort);
    read(HebiFeedbackFloatDeflection, r.spring_deflection, modules::kFieldSpringDeflection);
    read(HebiFeedbackFloatMotorWindingTemperature, r.temperature, modules::kFieldTemperature);
    if (r.has(modules::kFieldOutputAngle | modules::kFieldSpringDeflection)) {
      r.motor_angle = r.output_angle + r.spring_deflection;  // the spring's input side (HEBI's motor
      r.reported |= modules::kFieldMotorAngle;               // position is before the gears)
    }
    auto vector = [&](HebiFeedbackVector3fField field, std::array<double, 3>& out, std::uint32_t flag) {
      if (!bit(bits, m.vector3f_field_bitfield_offset_ + static_cast<std::uint32_t>(field))) return;
      const HebiVector3f& v = ref.vector3f_fields_[field];
      out = {v.x, v.y, v.z};
      r.reported |= flag;
    };
    vector(HebiFeedbackVector3fGyro, r.imu.gyro, modules::kFieldImuGyro);
    vector(HebiFeedbackVector3fAccelerometer, r.imu.accelerometer, modules::kFieldImuAccelerometer);
    if (bit(bits, m.quaternionf_field_bitfield_offset_ + HebiFeedbackQuaternionfOrientation)) {
      const HebiQuaternionf& q = ref.quaternionf_fields_[HebiFeedbackQuaternionfOrientation];
      r.imu.orientation = {q.x, q.y, q.z, q.w};  // HEBI's order is w, x, y, z
      r.reported |= modules::kFieldImuOrientation;
    }
    if (i == 0 && bit(bits, m.uint64_field_bitfield_offset_ + HebiFeedbackUInt64ReceiveTime))
      receive_us = static_cast<std::int64_t>(ref.uint64_fields_[HebiFeedbackUInt64ReceiveTime]);
  }
  // The stamp: HEBI's receive time where reported (free of this thread's scheduling), on the
  // system clock the rest of the stack stamps with; else the time the frame reached us.
  const std::int64_t now = system_ns();
  if (receive_us >= 0) {
    if (first_receive_us_ < 0) {
      first_receive_us_ = receive_us;
      first_stamp_ns_ = now;
    }
    frame_.stamp_ns = first_stamp_ns_ + (receive_us - first_receive_us_) * 1000;
  } else {
    frame_.stamp_ns = now;
  }
  ++frame_.sequence;
  handler_(frame_);
}

bool HebiModuleBus::write(const modules::CommandFrame& frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!group_) return false;
  HebiGroupCommandPtr command = group_->command;
  hebiGroupCommandClear(command);  // every field unsent but those set below
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& c : frame.modules) {
    if (c.id >= index_of_id_.size() || index_of_id_[c.id] < 0) return false;
    HebiCommandRef ref{};
    hebiCommandGetReference(hebiGroupCommandGetModuleCommand(command, static_cast<std::size_t>(index_of_id_[c.id])),
                            &ref);
    switch (c.mode) {
      case modules::ModuleMode::kPosition:
        set_angle(ref, HebiCommandHighResAnglePosition, c.position);
        set_float(ref, HebiCommandFloatVelocity, c.velocity);
        break;
      case modules::ModuleMode::kHold:
        set_angle(ref, HebiCommandHighResAnglePosition, c.position);
        break;
      case modules::ModuleMode::kLimp:  // NaN set points: no controller acts
        set_angle(ref, HebiCommandHighResAnglePosition, nan);
        set_float(ref, HebiCommandFloatVelocity, nan);
        set_float(ref, HebiCommandFloatEffort, nan);
        break;
    }
    set_float(ref, HebiCommandFloatEffortLimitMin, -c.torque_limit);
    set_float(ref, HebiCommandFloatEffortLimitMax, c.torque_limit);
  }
  return hebiGroupSendCommand(group_->group, command) == HebiStatusSuccess;
}

double HebiModuleBus::feedback_frequency() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return group_ ? static_cast<double>(hebiGroupGetFeedbackFrequencyHz(group_->group)) : 0.0;
}

double HebiModuleBus::command_lifetime() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return group_ ? hebiGroupGetCommandLifetime(group_->group) * 1e-3 : 0.0;
}

std::pair<double, double> HebiModuleBus::effort_limits(std::size_t index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!group_ || index >= ids_.size()) return {nan, nan};
  HebiCommandRef ref{};
  hebiCommandGetReference(hebiGroupCommandGetModuleCommand(group_->command, index), &ref);
  const auto& m = command_metadata();
  auto get = [&](HebiCommandFloatField f) {
    return bit(ref.message_bitfield_, m.float_field_bitfield_offset_ + static_cast<std::uint32_t>(f))
               ? static_cast<double>(ref.float_fields_[f])
               : nan;
  };
  return {get(HebiCommandFloatEffortLimitMin), get(HebiCommandFloatEffortLimitMax)};
}

::HebiGroup_* HebiModuleBus::group() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return group_ ? group_->group : nullptr;
}

std::vector<std::pair<std::string, std::string>> HebiModuleBus::describe() const {
  std::vector<std::pair<std::string, std::string>> d = {
      {"bus", "hebi"},
      {"hebi_library", hebi_library_version()},
      {"hebi_group", settings_.imitation ? "imitation of " + std::to_string(ids_.size()) + " modules"
                                         : "family " + settings_.family + ": " + join(settings_.names)}};
  d.emplace_back("hebi_feedback_frequency", std::to_string(feedback_frequency()));
  d.emplace_back("hebi_command_lifetime", std::to_string(command_lifetime()));
  return d;
}

}  // namespace snake_dc::hal

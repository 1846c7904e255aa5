#include "snake_dc/controller/controller_settings.hpp"

namespace snake_dc::controller {

using controller::PlaneParams;
using runtime::member;
using runtime::ParameterTable;

namespace {

using Table = ParameterTable<ControllerSettings>;
// Short names for the rows' member paths.
using S = ControllerSettings;
using Core = controller::ControllerParams;
using Gait = controller::GaitParams;
using Odometry = controller::OdometryParams;
using Filter = controller::PoseFilterParams;
using Teleop = controller::TeleopParams;
using Traverse = controller::TraverseParams;

void add_plane(Table& t, const std::string& plane, PlaneParams controller::ControllerParams::*plane_member) {
  // `field` picks a member of the plane: member(&PlaneParams::mass).
  auto add = [&](const std::string& key, auto field, const std::string& what) -> runtime::ParameterDescriptor& {
    auto in_plane = [ plane_member, field ](auto& s) -> auto& { return field(s.core.*plane_member); };
    return t.add(plane + "." + key, in_plane, what);
  };
  // The gait: GaitCommand changes these live too (set_parameters or /snake/gait alike).
  add("amplitude", member(&PlaneParams::gait, &Gait::amplitude), "A0, nominal amplitude of new windows, rad")
      .changes_live();
  add("spatial_frequency", member(&PlaneParams::gait, &Gait::spatial_frequency), "eta, rad per body length (> 0)")
      .changes_live();
  add("temporal_frequency", member(&PlaneParams::gait, &Gait::temporal_frequency), "omega, rad/s").changes_live();
  add("offset", member(&PlaneParams::gait, &Gait::offset), "kappa, rad").changes_live();
  add("phase", member(&PlaneParams::gait, &Gait::phase), "phi, rad").changes_live();
  add("mass", member(&PlaneParams::mass), "M of the amplitude admittance, N·m·s²/rad (> 0)");
  add("damping", member(&PlaneParams::damping), "B, N·m·s/rad (> 0)");
  add("stiffness", member(&PlaneParams::stiffness), "K, N·m/rad (> 0)");
  add("torque_deadband", member(&PlaneParams::torque_deadband), "external torque deadband, N·m (>= 0)");
  add("amplitude_min", member(&PlaneParams::amplitude_min), "window amplitude clamp, rad");
  add("amplitude_max", member(&PlaneParams::amplitude_max), "window amplitude clamp, rad");
  add("threshold_scale", member(&PlaneParams::threshold_scale), "DS thresholds = +-scale * |A0|, rad·s (> 0)");
  add("zero_amplitude_threshold", member(&PlaneParams::zero_amplitude_threshold),
      "DS threshold when A0 = 0, rad·s (> 0)");
  add("threshold_upper", member(&PlaneParams::threshold_upper), "explicit upper DS threshold, rad·s (.nan: derived)");
  add("threshold_lower", member(&PlaneParams::threshold_lower), "explicit lower DS threshold, rad·s (.nan: derived)");
}

Table make_table() {
  Table t;
  t.add_enum("strategy", member(&S::core, &Core::strategy), "compliance strategy",
             std::vector<Strategy>{Strategy::kNominal, Strategy::kPositive, Strategy::kNegative,
                                   Strategy::kDynamicalSystem, Strategy::kDynamicalSystemPdc})
      .changes_live();
  t.add("planar", member(&S::core, &Core::planar), "only the lateral plane moves");
  t.add("module_count", member(&S::core, &Core::module_count), "modules, head to tail").range(kMinModules, kMaxModules);
  t.add("window_slope", member(&S::core, &Core::window_slope), "m, sigmoid slope of the windows, 1/body length");
  t.add("window_margin", member(&S::core, &Core::window_margin), "window life beyond head and tail, body lengths");
  t.add("centralised", member(&S::core, &Core::centralised),
        "one window spanning the whole body (the paper's Fig. 3) instead of travelling windows");
  t.add("control_period", member(&S::core, &Core::control_period), "nominal step, s");
  t.add_enum("absition_frame", member(&S::core, &Core::absition_frame),
             "absition and DS mode per travelling window or per body region",
             std::vector<AbsitionFrame>{AbsitionFrame::kWindow, AbsitionFrame::kRegion});
  t.add("region_count", member(&S::core, &Core::region_count), "body regions of the region frame, head to tail")
      .range(1.0, double(kMaxBodyRegions));
  t.add_enum("absition_source", member(&S::core, &Core::absition_source),
             "region absition of A_d (the paper) or of the amplitude the joints reached",
             std::vector<AbsitionSource>{AbsitionSource::kDesired, AbsitionSource::kMeasured});
  t.add_enum("exit_rule", member(&S::core, &Core::exit_rule),
             "DS return to NC: absition at zero, back inside the thresholds, or threshold as nominal in eq. 7",
             std::vector<ExitRule>{ExitRule::kZero, ExitRule::kThreshold, ExitRule::kSubstituted});
  t.add("transition_rate", member(&S::core, &Core::transition_rate),
        "largest set-point speed while a gait change blends in, rad/s (the SEA Snake's motor limit)")
      .range(kMinTransitionRate, kMaxTransitionRate);
  add_plane(t, "lateral", &ControllerParams::lateral);
  add_plane(t, "dorsal", &ControllerParams::dorsal);
  t.add("friction_calibration", member(&S::friction_calibration),
        "friction offset: none, startup (measure on first activation) or file")
      .one_of({"none", "startup", "file"});
  t.add("calibration_cycles", member(&S::calibration_cycles), "gait cycles measured at startup").range(0.5, 100.0);
  t.add("calibration_file", member(&S::calibration_file),
        "friction offsets YAML: read for 'file', written after 'startup' when set");
  t.add("state_timeout", member(&S::state_timeout), "no joint state this long -> holding, s (wall)").range(0.001, 60.0);
  t.add("odometry_period", member(&S::odometry_period),
        "odom and the odom -> base_link transform every this, s of stamp time (0: every sample)")
      .range(0.0, 10.0);
  t.add_enum("odometry.model", member(&S::odometry, &Odometry::model),
             "the odometry's motion model: friction_balance (open ground), held_slide (links the torques say are "
             "pushed sideways slide along themselves), held_stance (they stay put) or contact_track (the "
             "obstacles where the sideways load peaks stay put while the body slides past them)",
             std::vector<OdometryModel>{OdometryModel::kFrictionBalance, OdometryModel::kHeldSlide,
                                        OdometryModel::kHeldStance, OdometryModel::kContactTrack});
  t.add_enum("odometry.friction_law", member(&S::odometry, &Odometry::friction_law),
             "the friction balance's law: coulomb (against the slip direction, Hu et al.) or per_axis (each "
             "body axis saturates on its own, as the simulator's anchors)",
             std::vector<FrictionLaw>{FrictionLaw::kCoulomb, FrictionLaw::kPerAxis});
  t.add("odometry.held_load", member(&S::odometry, &Odometry::held_load),
        "held_slide: a link's sideways load from which it counts as held (fully at twice this), N")
      .range(0.01, 1000.0);
  t.add("odometry.held_contrast", member(&S::odometry, &Odometry::held_contrast),
        "held_slide: nor below this many times the body's median sideways load (0: held_load only)")
      .range(0.0, 100.0);
  t.add("odometry.held_weight", member(&S::odometry, &Odometry::held_weight),
        "held_slide: a held link's no-side-slip row against one sliding module's friction")
      .range(0.0, 1e6);
  t.add("odometry.contact_gate", member(&S::odometry, &Odometry::contact_gate),
        "contact_track: a sideways-load peak continues the last sample's on its side within this arc, m")
      .range(0.001, 1.0);
  t.add("odometry.filter.along_error", member(&S::odometry, &Odometry::filter, &Filter::along_error),
        "the pose filter's prior sigma of the motion model's relative error along the body")
      .range(0.0, 100.0);
  t.add("odometry.filter.across_error", member(&S::odometry, &Odometry::filter, &Filter::across_error),
        "the pose filter's prior sigma of the motion model's sideways error per metre of travel")
      .range(0.0, 100.0);
  t.add("odometry.filter.error_walk", member(&S::odometry, &Odometry::filter, &Filter::error_walk),
        "the pose filter's random walk of the model's errors, 1/sqrt(s)")
      .range(0.0, 10.0);
  t.add("odometry.filter.step_noise", member(&S::odometry, &Odometry::filter, &Filter::step_noise),
        "the pose filter's white position noise, m per sqrt(m) of travel")
      .range(0.0, 10.0);
  t.add("odometry.filter.position_floor", member(&S::odometry, &Odometry::filter, &Filter::position_floor),
        "the pose filter's sigma of the chassis from the measured shape against the true one, m")
      .range(0.0, 10.0);
  t.add("odometry.friction_ratio", member(&S::odometry, &Odometry::friction_ratio),
        "mu across / mu along the body the odometry assumes (the outdoor skin: 3)")
      .range(1.0, 1e6);
  t.add("odometry.contact_height", member(&S::odometry, &Odometry::contact_height),
        "modules within this of the lowest carry weight in the odometry, m")
      .range(0.0, 1.0);
  t.add("gait", member(&S::gait), "a gait of gait_file by name; '' runs the lateral.* and dorsal.* parameters as given")
      .changes_live();
  t.add("gait_file", member(&S::gait_file), "gait library YAML (config/gaits/*.yaml)");
  t.add("cmd_vel_timeout", member(&S::teleop, &Teleop::timeout),
        "no cmd_vel this long: the gait slows to a stop and the body straightens, s (gait clock)")
      .range(0.01, 60.0);
  t.add("teleop.max_linear", member(&S::teleop, &Teleop::max_linear),
        "cmd_vel linear.x / linear.y that runs the gait at its full temporal frequency, m/s (beyond: refused)")
      .range(1e-4, 10.0);
  t.add("teleop.max_angular", member(&S::teleop, &Teleop::max_angular),
        "cmd_vel angular.z of the full steering offset or turn-in-place speed, rad/s (beyond: refused)")
      .range(1e-4, 10.0);
  t.add("teleop.max_offset", member(&S::teleop, &Teleop::max_offset), "lateral steering offset at full angular.z, rad")
      .range(0.0, 1.0);
  t.add("teleop.ramp_time", member(&S::teleop, &Teleop::ramp_time), "time from a standstill to full speed and back, s")
      .range(0.01, 60.0);
  t.add("teleop.sidewind_gait", member(&S::sidewind_gait), "the gait cmd_vel linear.y runs (needs planar: false)");
  t.add("teleop.turn_gait", member(&S::turn_gait),
        "the gait cmd_vel angular.z runs at linear.x = 0 (needs planar: false)");
  t.add("joy_file", member(&S::joy_file),
        "joystick mapping YAML for joy (config/teleop/joy_*.yaml): axes -> cmd_vel, the enable button");
  t.add("traverse.heading_band", member(&S::traverse, &Traverse::heading_band),
        "Traverse: heading error that asks the full turn rate (teleop.max_angular), rad")
      .range(0.01, 3.2);
  t.add("traverse.speed", member(&S::traverse, &Traverse::speed),
        "Traverse: forward command as a fraction of teleop.max_linear")
      .range(0.01, 1.0);
  t.add("traverse.jam_window", member(&S::traverse, &Traverse::jam_window),
        "Traverse: jammed while the odometry moved less than jam_distance in this, s")
      .range(0.1, 600.0);
  t.add("traverse.jam_distance", member(&S::traverse, &Traverse::jam_distance), "Traverse: see jam_window, m")
      .range(0.0, 10.0);
  t.add("traverse.jam_abort", member(&S::traverse, &Traverse::jam_abort),
        "Traverse: jammed this long without a break ends the goal (JAMMED), s (0: never)")
      .range(0.0, 3600.0);
  t.add("traverse.progress_window", member(&S::traverse, &Traverse::progress_window),
        "Traverse: no progress_distance gained toward the target in this ends the goal (JAMMED), s (0: never)")
      .range(0.0, 3600.0);
  t.add("traverse.progress_distance", member(&S::traverse, &Traverse::progress_distance),
        "Traverse: see progress_window, m")
      .range(0.0, 100.0);
  t.add("traverse.goal_pose_tolerance", member(&S::traverse, &Traverse::goal_pose_tolerance),
        "Traverse: tolerance of a goal from goal_pose (geometry_msgs/PoseStamped in odom), m")
      .range(0.01, 10.0);
  t.add("traverse.arrival_radius", member(&S::traverse, &Traverse::arrival_radius),
        "Traverse: inside the tolerance the goal goes on toward the target and ends this close to it "
        "(>= the tolerance: at the tolerance's edge), m")
      .range(0.0, 10.0);
  t.add("traverse.arrival_overshoot", member(&S::traverse, &Traverse::arrival_overshoot),
        "Traverse: inside the tolerance the goal ends once the distance is this much above its least there "
        "(the closest approach passed), m")
      .range(0.0, 10.0);
  t.add("traverse.feedback_period", member(&S::traverse_feedback_period),
        "Traverse: feedback every this, s of stamp time")
      .range(0.0, 60.0);
  t.add("max_stamp_step", member(&S::max_stamp_step),
        "largest forward jump of joint-state stamps taken while stepping, s")
      .range(0.001, 3600.0);
  return t;
}

}  // namespace

ControllerSettings controller_defaults() {
  ControllerSettings s;
  s.core.dorsal.gait.amplitude = 0.0;
  return s;
}

const ParameterTable<ControllerSettings>& controller_parameter_table() {
  static const Table table = make_table();
  return table;
}

runtime::ParameterDeclarations declare_controller_parameters() {
  return controller_parameter_table().declarations(controller_defaults());
}

ControllerSettings controller_settings_from(const runtime::Parameters& p) {
  return controller_parameter_table().read(p, controller_defaults());
}

controller::ControllerParams controller_params_from(const runtime::Parameters& p) {
  return controller_settings_from(p).core;
}

}  // namespace snake_dc::controller

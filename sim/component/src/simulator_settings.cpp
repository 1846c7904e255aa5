#include "snake_dc/sim/simulator_settings.hpp"

namespace snake_dc::sim {

namespace {

using runtime::member;
// Short names for the rows' member paths.
using S = SimulatorSettings;
using Sim = SimParams;
using Imu = SimParams::Imu;
using Actuator = modules::SeaActuatorParams;

runtime::ParameterTable<SimulatorSettings> make_table() {
  runtime::ParameterTable<SimulatorSettings> t;
  t.add("world_file", member(&S::world_file), "world YAML (config/worlds/*.yaml)");
  t.add("robot_file", member(&S::robot_file), "robot URDF");
  t.add("mode", member(&S::mode), "lockstep: one control period per command (deterministic); realtime: wall clock pace")
      .one_of({"lockstep", "realtime"});
  t.add("physics_step", member(&S::sim, &Sim::physics_step), "DART time step, s").range(1e-5, 0.01);
  t.add("control_period", member(&S::control_period), "module feedback period, s").range(1e-4, 1.0);
  t.add("seed", member(&S::seed), "world seed (-1: the world file's)").range(-1.0, 4294967295.0);
  t.add("random_start", member(&S::random_start), "draw the start pose from the seed");
  t.add("start_seed", member(&S::start_seed), "seed of a random start pose (-1: the world file's)")
      .range(-1.0, 4294967295.0);
  t.add("pose_jitter", member(&S::sim, &Sim::pose_jitter), "std of start position jitter, m").range(0.0, 1.0);
  t.add("noise_seed", member(&S::sim, &Sim::noise_seed), "seed of noise and jitter (0: from the world seed)")
      .range(0.0, 4294967295.0);
  t.add("angle_noise", member(&S::sim, &Sim::angle_noise), "std of joint angle noise, rad").range(0.0, 1.0);
  t.add("torque_noise", member(&S::sim, &Sim::torque_noise), "std of sensed torque noise, N·m").range(0.0, 10.0);
  t.add("encoder_resolution", member(&S::sim, &Sim::encoder_resolution), "output encoder quantum, rad (0: ideal)")
      .range(0.0, 1.0);
  t.add("module_command_lifetime", member(&S::sim, &Sim::command_lifetime),
        "s of sim time a module keeps its last command, then holds where it is (0: forever)")
      .range(0.0, 1e6);
  t.add("actuator.position_gain", member(&S::sim, &Sim::actuator, &Actuator::position_gain),
        "Kp of each module's motor position loop, N·m/rad")
      .range(0.1, 1e4);
  t.add("actuator.velocity_gain", member(&S::sim, &Sim::actuator, &Actuator::velocity_gain),
        "Kd of each module's motor position loop, N·m·s/rad")
      .range(0.0, 1e3);
  t.add("actuator.spring_stiffness", member(&S::sim, &Sim::actuator, &Actuator::spring_stiffness),
        "series spring of each module, N·m/rad (the HAL's calibration must use the same)")
      .range(0.1, 1e4);
  t.add("actuator.max_velocity", member(&S::sim, &Sim::actuator, &Actuator::max_velocity),
        "each module's motor speed limit at the output, rad/s (0: none; the SEA Snake: 2.2089)")
      .range(0.0, 100.0);
  t.add("joint.damping", member(&S::sim, &Sim::joint_damping), "viscous friction at each output joint, N·m·s/rad")
      .range(0.0, 100.0);
  t.add("joint.friction", member(&S::sim, &Sim::joint_friction), "Coulomb friction at each output joint, N·m")
      .range(0.0, 100.0);
  t.add("torque_sensing.resolution", member(&S::sim, &Sim::torque_resolution),
        "quantum of the sensed torque, N·m (0: ideal)")
      .range(0.0, 10.0);
  t.add("torque_sensing.offset", member(&S::sim, &Sim::torque_offset),
        "std of each module's constant torque zero offset, N·m (drawn once per module from the noise seed)")
      .range(0.0, 10.0);
  t.add("torque_sensing.thermal_drift", member(&S::sim, &Sim::torque_thermal_drift),
        "torque offset per K of winding temperature above 25 deg C, N·m/K")
      .range(-1.0, 1.0);
  t.add("torque_sensing.hysteresis", member(&S::sim, &Sim::torque_hysteresis),
        "play band of the sensed torque, N·m (it follows the true torque only beyond it)")
      .range(0.0, 10.0);
  t.add("imu.gyro_noise", member(&S::sim, &Sim::imu, &Imu::gyro_noise), "std of each gyro sample, rad/s (0: none)")
      .range(0.0, 10.0);
  t.add("imu.gyro_offset", member(&S::sim, &Sim::imu, &Imu::gyro_offset),
        "gyro zero-rate offsets drawn within +-this per module and axis, rad/s")
      .range(0.0, 10.0);
  t.add("imu.gyro_thermal_drift", member(&S::sim, &Sim::imu, &Imu::gyro_thermal_drift),
        "gyro offset slopes drawn within +-this per module and axis, rad/s per K of warming")
      .range(0.0, 1.0);
  t.add("imu.accel_noise", member(&S::sim, &Sim::imu, &Imu::accel_noise),
        "std of each accelerometer sample, m/s^2 (0: none)")
      .range(0.0, 100.0);
  t.add("imu.accel_offset", member(&S::sim, &Sim::imu, &Imu::accel_offset),
        "accelerometer zero-g offsets drawn within +-this per module and axis, m/s^2")
      .range(0.0, 100.0);
  t.add("imu.yaw_random_walk", member(&S::sim, &Sim::imu, &Imu::yaw_random_walk),
        "random walk of each module's orientation filter about the vertical, rad/sqrt(s)")
      .range(0.0, 1.0);
  t.add("contact.stiffness", member(&S::sim, &Sim::contact_stiffness), "3D worlds: normal spring per contact, N/m")
      .range(1e3, 1e7);
  t.add("contact.damping", member(&S::sim, &Sim::contact_damping), "3D worlds: normal damper per contact, N·s/m")
      .range(0.0, 1e4);
  t.add("ground_truth_period", member(&S::ground_truth_period), "ground truth period, s of sim time")
      .range(0.001, 10.0);
  t.add("idle_feedback_rate", member(&S::idle_feedback_rate), "feedback rate while paused, Hz (wall)")
      .range(1.0, 1000.0);
  t.add("latency_report", member(&S::latency_report), "write loop-latency statistics here on deactivate");
  t.add("latency_warmup", member(&S::latency_warmup),
        "sim time before loop latency counts (first cycles wake caches and discovery), s")
      .range(0.0, 1e6);
  return t;
}

}  // namespace

const runtime::ParameterTable<SimulatorSettings>& simulator_parameter_table() {
  static const auto table = make_table();
  return table;
}

runtime::ParameterDeclarations declare_simulator_parameters() { return simulator_parameter_table().declarations(); }

}  // namespace snake_dc::sim

// The emulated world without DDS: MuJoCo physics of the robot and the fixture, the latch, the
// gripper's servo, and the device readings (what each device would report). The node
// (hw_emulators/sim/node) publishes them on hw/* and feeds commands in; tests drive it directly.
//
// Units SI. Frames: W (world = robot base at start), S (F/T sensor frame at the flange), D (door
// frame, world.proto). Time is the physics step count times the timestep; nothing here reads a
// clock. Noise comes from one generator seeded by Options::seed, drawn in a fixed order, so the
// same world, seed and commands give the same readings.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/robot.pb.h"
#include "config/world.pb.h"

struct mjModel_;
struct mjData_;

namespace ajar::sim {

struct ArmReading {
  std::array<double, 7> q{}, qdot{}, tau{};  // [rad], [rad/s], [N m] (tau = applied drive torque)
  std::array<double, 3> base{};              // x [m], y [m], yaw [rad] of the base in W
};

/// Wrench the gripper exerts on the sensor, in S, about S's origin: at rest the gripper's weight
/// shows as m g along the world's down direction expressed in S. Includes bias and noise.
struct Wrench {
  std::array<double, 3> force{}, torque{};
};

struct GripperReading {
  double width = 0;     // [m] between the pads
  double velocity = 0;  // [m/s] of the width, positive opening
  double force = 0;     // [N] closing force each finger's drive applies (mean of the two)
};

struct GripperCommandSpec {
  enum Mode { kPosition = 0, kForce = 1 };
  int mode = kPosition;
  double width = 0.0;      // [m] POSITION target
  double speed = 0.0;      // [m/s] of the width; 0 = 0.1
  double max_force = 0.0;  // [N] per finger; 0 = the gripper's max_force
};

struct Truth {
  double fixture_position = 0;  // [rad] door angle or [m] drawer travel, 0 closed
  bool is_drawer = false;
  double latch_angle = 0;       // [rad] lever / knob rotation, positive towards unlatching
  bool latched = false;
  uint32_t gripper_contacts = 0;       // contacts between the fingers and anything
  double handle_contact_force = 0;     // [N] normal force between the robot and the handle
};

struct Pose {
  std::array<double, 3> p{};       // [m]
  std::array<double, 9> R{};       // row-major rotation
};

class World {
 public:
  struct Options {
    uint64_t seed = 1;
    std::string extra_worldbody_xml;  // see BuildOptions (probe objects in tests)
  };

  /// Loads the world file, the robot file it names and builds the model. Throws WorldError.
  static std::unique_ptr<World> load(const std::string& world_path, const Options& options,
                                     const ajar::config::WorldOverrides& overrides = {});
  /// `world` must have its defaults applied (load_world does).
  World(const ajar::config::World& world, const ajar::config::RobotModel& robot, const std::string& world_path,
        const Options& options);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // --- commands (take effect at the next step) ---
  void set_arm_torque(const std::array<double, 7>& tau);  // clamped to max_torque
  void set_gripper_command(const GripperCommandSpec& cmd);
  void set_base_velocity(double vx, double vy, double wz);  // in the base frame; no-op without base
  /// Joint torques that hold the arm still at its current state (MuJoCo's qfrc_bias: gravity and
  /// Coriolis), what a driverless arm needs not to fall.
  std::array<double, 7> gravity_compensation() const;

  /// One physics step: latch logic, slip, gripper servo, mj_step.
  void step();
  uint64_t step_count() const { return steps_; }
  double time() const;     // [s] sim time = steps * timestep
  double timestep() const;

  // --- device readings at the current state ---
  ArmReading arm();                 // with encoder noise
  Wrench ft();                      // in S, with bias and noise
  std::array<uint16_t, 112> tactile();            // counts, TactileRaw layout, with noise
  std::array<double, 112> tactile_pressure_kpa() const;  // noise-free pressures
  GripperReading gripper() const;
  Truth truth() const;

  // --- tests and tools ---
  /// Generalised force on the fixture joint (door hinge [N m] / drawer slide [N]) and the latch
  /// joint [N m], added every step until changed.
  void set_fixture_effort(double effort);
  void set_latch_effort(double effort);
  /// Force [N] in W applied at point p_W on `body` every step until cleared (zero force).
  void set_external_force(const std::string& body, const std::array<double, 3>& p_W,
                          const std::array<double, 3>& f_W);
  void set_arm_state(const std::array<double, 7>& q);  // teleport (zero velocity), forward
  Pose site_pose(const std::string& site) const;       // "ft_site", "tcp"
  Pose body_pose(const std::string& body) const;
  Pose camera_pose() const;                            // Kinect optical frame C in W
  double fixture_inertia() const;                      // [kg m^2] or [kg] about / along the joint
  double gripper_mass() const;                         // [kg] below the sensor
  std::vector<double> qpos() const;                    // state snapshot for the renderer
  const ajar::config::World& config() const { return world_; }
  const ajar::config::RobotModel& robot() const { return robot_; }
  const mjModel_* model() const { return m_; }
  const std::string& mjcf() const { return mjcf_; }

 private:
  void update_latch();
  void update_slip();
  void gripper_servo();
  double gauss(double sigma);

  ajar::config::World world_;
  ajar::config::RobotModel robot_;
  std::string mjcf_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  uint64_t steps_ = 0;
  struct Ids;
  std::unique_ptr<Ids> ids_;
  struct Rng;
  std::unique_ptr<Rng> rng_;
  std::array<double, 7> tau_cmd_{};
  GripperCommandSpec gripper_cmd_;
  double finger_ref_[2] = {0, 0};
  double finger_force_[2] = {0, 0};
  double base_cmd_[3] = {0, 0, 0};
  double fixture_effort_ = 0, latch_effort_ = 0;
  int ext_body_ = -1;
  std::array<double, 3> ext_p_{}, ext_f_{};
  bool latched_ = false;
  bool slipped_ = false;
  int slip_state_ = 0;  // 0 before, 1 slippery, 2 restored
  uint64_t released_steps_ = 0;
  std::vector<double> handle_friction_;
};

}  // namespace ajar::sim

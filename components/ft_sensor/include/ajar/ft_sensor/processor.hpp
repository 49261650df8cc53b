// The F/T driver's logic (issue 3; seed 000 section V), without DDS:
//   raw wrench in S (hw/ft/raw, 1 kHz)
//     -> saturation check per axis on the raw value (|v| >= range, ATI Mini40 defaults)
//     -> median (7) -> moving average (25)                             filters.hpp
//     -> minus gripper weight for the current orientation R_WS           gravity.hpp
//     -> minus bias (tare)
//     = wrench_S (ft/wrench, frame "ft_sensor"), and wrench_W = R_WS wrench_S (ft/wrench_world)
// The bias is the offset of the sensor itself: it is taken on the gravity-compensated value, so it
// stays right when the arm moves. A tare request waits until the filters have settled and, with
// gravity compensation on, until an orientation is known; then bias = filtered - weight.
// Saturation: a raw sample at its range corrupts every output it influences, so an axis stays
// flagged for the filter span (median_window + average_window - 1 samples) after the last one.
// Not thread-safe: the node serialises calls.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ajar/ft_sensor/filters.hpp"
#include "ajar/ft_sensor/gravity.hpp"

namespace ajar::ft_sensor {

struct FtConfig {
  std::size_t median_window = 7;
  std::size_t average_window = 25;
  Vector6 range = {80.0, 80.0, 240.0, 4.0, 4.0, 4.0};  // ATI Mini40 SI-80-4
  GripperLoad load;
  bool gravity_compensation = true;
  Eigen::Quaterniond q_GS = Eigen::Quaterniond::Identity();  // sensor orientation in TCP frame G
  bool tare_on_start = false;
};

struct FtOutput {
  Vector6 wrench_S{};          // filtered, weight and bias removed, in S
  Vector6 wrench_W{};          // the same in W (torque about the sensor origin); see world_valid
  bool world_valid = false;    // an orientation is known
  std::array<bool, 6> saturated{};
  bool any_saturated = false;
  bool settled = false;
  bool gravity_compensated = false;
  bool tared = false;
  bool tare_pending = false;
  Vector6 bias_S{};
  double pose_age = 0.0;       // [s] sample time minus orientation time; 0 without one
  std::uint32_t rejected_samples = 0;
};

class FtProcessor {
 public:
  explicit FtProcessor(const FtConfig& config);

  // One raw sample at time t [s] (its stamp). Returns false and leaves `out` untouched when a
  // value is not finite, or when its stamp is before the last sample's by up to
  // kSourceRestartS (out of order, or a device clock stepping back): the sample is dropped and
  // counted in rejected_samples, last_rejection() says why. A stamp further back is a source that
  // started again (a looped trace, a device reset): taken, and counted in source_restarts().
  // Equal stamps are taken (a device without stamps, stamped on arrival by a coarse clock).
  bool process(double t, const Vector6& raw_S, FtOutput& out);

  enum class Rejection { kNone, kNotFinite, kStampBack };
  Rejection last_rejection() const { return last_rejection_; }
  double last_stamp() const { return last_t_; }  // [s] of the last sample taken
  std::uint32_t source_restarts() const { return source_restarts_; }
  static constexpr double kSourceRestartS = 1.0;  // [s]

  // Orientation of the TCP frame G in W (arm/gripper_pose); R_WS = R_WG R_GS.
  void set_gripper_orientation(double t, const Eigen::Quaterniond& q_WG);
  void set_sensor_orientation(double t, const Eigen::Matrix3d& R_WS);

  void request_tare() { tare_pending_ = true; }
  void clear_tare();

  const FtConfig& config() const { return config_; }

 private:
  FtConfig config_;
  WrenchFilter filter_;
  Eigen::Matrix3d R_GS_;
  Eigen::Matrix3d R_WS_ = Eigen::Matrix3d::Identity();
  bool has_orientation_ = false;
  double orientation_time_ = 0.0;
  std::array<std::uint32_t, 6> saturation_hold_{};  // samples the flag stays up
  Vector6 bias_S_{};
  bool tared_ = false;
  bool tare_pending_ = false;
  std::uint32_t rejected_ = 0;
  Rejection last_rejection_ = Rejection::kNone;
  bool has_last_t_ = false;
  double last_t_ = 0.0;
  std::uint32_t source_restarts_ = 0;
};

}  // namespace ajar::ft_sensor

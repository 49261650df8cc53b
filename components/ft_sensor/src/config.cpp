#include "ajar/ft_sensor/config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ajar::ft_sensor {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("ft_sensor parameters: " + what);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::size_t window_or_default(std::uint32_t value, std::size_t fallback, const char* field) {
  if (value == 0) return fallback;
  if (value > kMaxWindow) {
    fail(std::string(field) + " = " + std::to_string(value) + " is too large; expected 1.." +
         std::to_string(kMaxWindow) + " samples (0 = default " + std::to_string(fallback) + ")");
  }
  return value;
}

}  // namespace

FtConfig ft_config_from_parameters(const ajar::config::FtSensorParameters& p) {
  FtConfig c;
  c.median_window = window_or_default(p.median_window(), kDefaultMedianWindow, "median_window");
  c.average_window = window_or_default(p.average_window(), kDefaultAverageWindow, "average_window");

  if (p.range_size() != 0) {
    if (p.range_size() != 6) {
      fail("range has " + std::to_string(p.range_size()) +
           " values; expected 6: |Fx| |Fy| |Fz| [N] |Tx| |Ty| |Tz| [N m]");
    }
    for (int a = 0; a < 6; ++a) {
      if (!(p.range(a) > 0.0) || !std::isfinite(p.range(a))) {
        fail("range[" + std::to_string(a) + "] = " + num(p.range(a)) + " is invalid; expected > 0");
      }
      c.range[a] = p.range(a);
    }
  }

  if (!std::isfinite(p.gripper_mass()) || p.gripper_mass() < 0.0) {
    fail("gripper_mass = " + num(p.gripper_mass()) + " kg is invalid; expected >= 0 (0 = default 0.9)");
  }
  if (p.gripper_mass() > 0.0) c.load.mass_kg = p.gripper_mass();
  if (p.gripper_com_s_size() != 0) {
    if (p.gripper_com_s_size() != 3) {
      fail("gripper_com_S has " + std::to_string(p.gripper_com_s_size()) +
           " values; expected 3 (x y z in m, sensor frame S)");
    }
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(p.gripper_com_s(i))) fail("gripper_com_S[" + std::to_string(i) + "] is not finite");
      c.load.com_S[i] = p.gripper_com_s(i);
    }
  }
  if (!std::isfinite(p.gravity()) || p.gravity() < 0.0) {
    fail("gravity = " + num(p.gravity()) + " m/s^2 is invalid; expected >= 0 (0 = default 9.81)");
  }
  if (p.gravity() > 0.0) c.load.gravity = p.gravity();

  if (p.x_gs_size() != 0) {
    if (p.x_gs_size() != 7) {
      fail("X_GS has " + std::to_string(p.x_gs_size()) +
           " values; expected 7: x y z [m] qx qy qz qw (sensor pose in the TCP frame G)");
    }
    const Eigen::Quaterniond q(p.x_gs(6), p.x_gs(3), p.x_gs(4), p.x_gs(5));  // w x y z
    const double n = q.norm();
    if (!std::isfinite(n) || std::fabs(n - 1.0) > 1e-3) {
      fail("X_GS quaternion (qx qy qz qw) has norm " + num(n) + "; expected a unit quaternion");
    }
    c.q_GS = q.normalized();
  }
  c.gravity_compensation = !p.gravity_compensation_off();
  c.tare_on_start = p.tare_on_start();
  return c;
}

}  // namespace ajar::ft_sensor

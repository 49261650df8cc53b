#include "ajar/monitor/settings.hpp"

#include <cmath>

namespace ajar::monitor {
namespace {

// 0 keeps the default: proto3 cannot tell a field left out from one set to 0.
bool take(double v, const char* field, double& target, std::string& error, double scale = 1.0) {
  if (!std::isfinite(v) || v < 0.0) {
    error = std::string("monitor parameter ") + field + " = " + std::to_string(v) +
            " is invalid: give a positive number or leave it out for the default";
    return false;
  }
  if (v > 0.0) target = v * scale;
  return true;
}

bool take_fraction(double v, const char* field, double& target, std::string& error) {
  if (!take(v, field, target, error)) return false;
  if (target > 1.0) {
    error = std::string("monitor parameter ") + field + " = " + std::to_string(v) +
            " is invalid: give a fraction in (0, 1] or leave it out for the default";
    return false;
  }
  return true;
}

}  // namespace

bool resolve_settings(const ajar::config::MonitorParameters& p, MonitorSettings& s,
                      std::string& error) {
  s = MonitorSettings{};
  const double deg = 3.14159265358979323846 / 180.0;
  if (!(take(p.slip_force_threshold(), "slip_force_threshold", s.slip_force_threshold, error) &&
        take(p.force_limit(), "force_limit", s.force_limit, error) &&
        take(p.success_angle_deg(), "success_angle_deg", s.success_angle, error, deg) &&
        take(p.success_travel(), "success_travel", s.success_travel, error) &&
        take(p.sensor_deadline(), "sensor_deadline", s.sensor_deadline, error) &&
        take(p.sensor_startup_deadline(), "sensor_startup_deadline", s.sensor_startup_deadline, error) &&
        take(p.slip_persistence(), "slip_persistence", s.slip_persistence, error) &&
        take(p.locked_force(), "locked_force", s.locked_force, error) &&
        take(p.motion_travel(), "motion_travel", s.motion_travel, error) &&
        take(p.blocked_window(), "blocked_window", s.blocked_window, error) &&
        take(p.blocked_progress(), "blocked_progress", s.blocked_progress, error) &&
        take(p.blocked_force(), "blocked_force", s.blocked_force, error) &&
        take(p.blocked_rise(), "blocked_rise", s.blocked_rise, error) &&
        take(p.wrong_direction_travel(), "wrong_direction_travel", s.wrong_direction_travel, error) &&
        take(p.partial_travel(), "partial_travel", s.partial_travel, error) &&
        take(p.push_success_travel(), "push_success_travel", s.push_success_travel, error) &&
        take_fraction(p.wrong_direction_force_fraction(), "wrong_direction_force_fraction",
                      s.wrong_direction_force_fraction, error) &&
        take_fraction(p.blocked_window_fill(), "blocked_window_fill", s.blocked_window_fill, error) &&
        take_fraction(p.success_fraction(), "success_fraction", s.success_fraction, error) &&
        take_fraction(p.push_success_fraction(), "push_success_fraction", s.push_success_fraction,
                      error)))
    return false;
  if (p.motion_points() > 0) s.motion_points = p.motion_points();
  if (s.locked_force > s.force_limit) {
    error = "monitor parameter locked_force must not exceed force_limit";
    return false;
  }
  return true;
}

}  // namespace ajar::monitor

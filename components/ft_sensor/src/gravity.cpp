#include "ajar/ft_sensor/gravity.hpp"

namespace ajar::ft_sensor {

Vector6 gravity_wrench_S(const GripperLoad& load, const Eigen::Matrix3d& R_WS) {
  const Eigen::Vector3d g_W(0.0, 0.0, -load.gravity);
  const Eigen::Vector3d f_S = load.mass_kg * (R_WS.transpose() * g_W);
  const Eigen::Vector3d tau_S = load.com_S.cross(f_S);
  return {f_S.x(), f_S.y(), f_S.z(), tau_S.x(), tau_S.y(), tau_S.z()};
}

Vector6 rotate_to_world(const Vector6& w_S, const Eigen::Matrix3d& R_WS) {
  const Eigen::Vector3d f_W = R_WS * Eigen::Vector3d(w_S[0], w_S[1], w_S[2]);
  const Eigen::Vector3d tau_W = R_WS * Eigen::Vector3d(w_S[3], w_S[4], w_S[5]);
  return {f_W.x(), f_W.y(), f_W.z(), tau_W.x(), tau_W.y(), tau_W.z()};
}

}  // namespace ajar::ft_sensor

#include "ajar/arm/arm_config.hpp"

#include <fstream>
#include <sstream>

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

namespace ajar::arm {
namespace {

class Collector : public google::protobuf::io::ErrorCollector {
 public:
  explicit Collector(std::string path) : path_(std::move(path)) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    if (first_.empty()) {
      first_ = path_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
    }
  }
  const std::string& first() const { return first_; }

 private:
  std::string path_, first_;
};

Eigen::VectorXd vector_or_empty(const google::protobuf::RepeatedField<double>& f, Eigen::Index n,
                                const char* name) {
  if (f.empty()) return Eigen::VectorXd();
  if (f.size() != n) {
    throw std::invalid_argument(std::string("arm parameters: ") + name + " needs " + std::to_string(n) +
                                " values (one per joint), got " + std::to_string(f.size()));
  }
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = f[static_cast<int>(i)];
  if (!v.allFinite()) throw std::invalid_argument(std::string("arm parameters: ") + name + " has a non-finite value");
  return v;
}

double positive_or(double v, double fallback, const char* name) {
  if (v < 0 || !std::isfinite(v)) throw std::invalid_argument(std::string("arm parameters: ") + name + " must be >= 0 (0 = default)");
  return v > 0 ? v : fallback;
}

}  // namespace

ajar::config::RobotModel load_robot_model(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot read the robot model (check `robot:` in the arm parameters)");
  std::stringstream ss;
  ss << in.rdbuf();
  ajar::config::RobotModel model;
  google::protobuf::TextFormat::Parser parser;
  Collector errors(path);
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(ss.str(), &model)) {
    throw ModelError(errors.first().empty() ? path + ": not a RobotModel text file" : errors.first());
  }
  return model;
}

EpcGains default_gains(const ajar::config::RobotModel& model) {
  const int n = model.joints_size();
  if (n != 7) {
    throw std::invalid_argument("arm parameters: no default gains for a " + std::to_string(n) +
                                "-joint arm; give kp and kd (one per joint)");
  }
  EpcGains g;
  g.kp.resize(7);
  g.kd.resize(7);
  // Shoulder and elbow carry the Cartesian stiffness; the wrist is stiffer relative to its
  // inertia (seed 001 holds the wrist with a stiff position loop).
  // With the iiwa14 model, gripper pointing +x at x 0.75-0.8 m, z 1.0 m, the TCP gives way
  // under a force like a spring of 1/(J Kp^-1 J^T)_ii = 1780-2020 N/m along x (normal to the
  // door), 280-290 along y, 240-260 along z: seed 001's 1800 / 250 / 200 (arm_stiffness_test).
  // Kd: damping ratio 0.6-0.75 on M(q)'s diagonal there; every joint's w*dt < 0.2 at 1 kHz.
  g.kp << 400, 600, 250, 150, 100, 100, 40;
  g.kd << 36, 50, 18, 15, 2.4, 2.8, 0.4;
  return g;
}

Eigen::VectorXd ready_pose(const ajar::config::RobotModel& model) {
  const int n = model.joints_size();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  if (n == 7) q << 0.0, 0.7, 0.0, -1.6, 0.0, -0.8, 0.0;
  return q;
}

ArmConfig resolve_arm_config(const ajar::config::ArmParameters& p, const ajar::config::RobotModel& model) {
  const Eigen::Index n = model.joints_size();
  ArmConfig c;
  ArmSettings& s = c.settings;
  const Eigen::VectorXd kp = vector_or_empty(p.kp(), n, "kp");
  const Eigen::VectorXd kd = vector_or_empty(p.kd(), n, "kd");
  if (kp.size() == 0 || kd.size() == 0) {
    const EpcGains d = default_gains(model);
    s.gains.kp = kp.size() ? kp : d.kp;
    s.gains.kd = kd.size() ? kd : d.kd;
  } else {
    s.gains = {kp, kd};
  }
  s.command_timeout = positive_or(p.command_timeout(), 0.5, "command_timeout");
  s.ik_rate_hz = positive_or(p.ik_rate_hz(), 100.0, "ik_rate_hz");
  s.max_joint_step = positive_or(p.max_joint_step(), 0.001, "max_joint_step");
  s.q_start = vector_or_empty(p.q_start(), n, "q_start");
  s.joint_limit_margin = positive_or(p.joint_limit_margin(), 0.02, "joint_limit_margin");
  s.max_stiffness_scale = positive_or(p.max_stiffness_scale(), 1.5, "max_stiffness_scale");
  s.ik.position_tolerance = positive_or(p.ik_position_tolerance(), 1e-3, "ik_position_tolerance");
  s.ik.orientation_tolerance = positive_or(p.ik_orientation_tolerance(), 1e-2, "ik_orientation_tolerance");
  s.ik.fallback_seeds = {ready_pose(model)};
  c.gripper.max_width = model.gripper().max_width() > 0 ? model.gripper().max_width() : 0.1;
  c.gripper.max_force = model.gripper().max_force() > 0 ? model.gripper().max_force() : 80;
  c.gripper.max_speed = positive_or(p.gripper_max_speed(), 0.1, "gripper_max_speed");
  c.base.max_linear_speed = positive_or(p.base_max_linear_speed(), 0.5, "base_max_linear_speed");
  c.base.max_angular_speed = positive_or(p.base_max_angular_speed(), 1.0, "base_max_angular_speed");
  c.base.timeout = positive_or(p.base_command_timeout(), 0.25, "base_command_timeout");
  c.publish_rate_hz = positive_or(p.publish_rate_hz(), 100.0, "publish_rate_hz");
  return c;
}

std::string describe(const ArmConfig& c) {
  std::ostringstream os;
  const Eigen::IOFormat f(4, Eigen::DontAlignCols, ", ", ", ", "", "", "[", "]");
  const auto& s = c.settings;
  os << "kp " << s.gains.kp.transpose().format(f) << " N m/rad, kd " << s.gains.kd.transpose().format(f)
     << " N m s/rad, command_timeout " << s.command_timeout << " s, ik_rate " << s.ik_rate_hz
     << " Hz, max_joint_step " << s.max_joint_step << " rad, limit margin " << s.joint_limit_margin
     << " rad, max alpha " << s.max_stiffness_scale << ", gripper <= " << c.gripper.max_width << " m / "
     << c.gripper.max_force << " N / " << c.gripper.max_speed << " m/s, base <= " << c.base.max_linear_speed
     << " m/s / " << c.base.max_angular_speed << " rad/s (timeout " << c.base.timeout << " s), publish "
     << c.publish_rate_hz << " Hz";
  if (s.q_start.size()) os << ", q_start " << s.q_start.transpose().format(f);
  return os.str();
}

}  // namespace ajar::arm

// Strategy "geometric" (seed 001 IV): door line from the planar scan, door depth from a 5 mm
// histogram in the volume of interest, handle from the occupancy grid's 26-connected clusters.
#include <algorithm>
#include <cmath>
#include <string>
#include <optional>

#include "ajar/perception/door_line.hpp"
#include "ajar/perception/grid_clusters.hpp"
#include "ajar/perception/scan.hpp"
#include "strategies.hpp"

namespace ajar::perception {
namespace {

std::string cm(double m) { return std::to_string(static_cast<int>(std::lround(m * 100))); }

class GeometricDetector final : public DoorDetector {
 public:
  GeometricDetector(const DetectorParams& p, std::shared_ptr<const TemplateLibrary> lib)
      : p_(p), lib_(std::move(lib)) {}
  std::string name() const override { return "geometric"; }

  Observation detect(const DetectorInput& in) const override {
    const std::string problem = input_problem(in);
    if (!problem.empty()) return Observation::not_found(name(), problem);
    const FrameView& f = in.frame;
    // IV-A: orientation and distance of the door from the planar scan. The scan must cut the
    // surface that holds the handle: a drawer front is 14-35 cm tall and at any height, and a
    // fixed scan height can miss it (or lie below the view of a close start). So the scan given
    // (camera/scan, at the deployment's height) is tried first, and then one made here from
    // the depth image at the designated point's height (or at scan_height when that is set).
    const ScanPose robot = camera_scan_pose(f);
    DoorLineParams lp;
    lp.min_length = p_.min_segment_length;
    lp.max_distance = p_.max_segment_distance;
    lp.max_facing_angle = p_.max_facing_angle;
    std::string why;
    const std::vector<Eigen::Vector2d>* scan = in.scan_W;
    std::optional<DoorLine> line;
    if (scan && !scan->empty()) {
      line = find_door_line(*scan, in.p_W_designated.head<2>(), {robot.x, robot.y}, robot.yaw, lp, why);
      if (!line) why = "scan given: " + why;
    }
    std::vector<Eigen::Vector2d> own_scan;
    const double height = p_.scan_height > 0 ? p_.scan_height : in.p_W_designated.z();
    // The nearest return per beam first (what a laser sees; the door's edges come from it).
    // At the handle's height the handle hides 15-30 cm of the door's line from it (a 35 cm
    // drawer front with a 20 cm bar leaves no 30 cm piece): then the farthest return of each
    // beam, the surface behind the handle seen in the rows above and below it.
    for (const ScanReturn keep : {ScanReturn::kNearest, ScanReturn::kFarthest}) {
      if (line) break;
      own_scan = scan_from_depth(f, height, 0.02, 640, nullptr, keep);
      scan = &own_scan;
      std::string why_own;
      line = find_door_line(*scan, in.p_W_designated.head<2>(), {robot.x, robot.y}, robot.yaw, lp, why_own);
      if (!line) {
        why += std::string(why.empty() ? "" : "; ") + "scan at " + cm(height) + " cm, " +
               (keep == ScanReturn::kNearest ? "nearest" : "farthest") + " return: " + why_own;
      }
    }
    if (!line) return Observation::not_found(name(), "no door: " + why);
    const Eigen::Vector3d n(line->normal.x(), line->normal.y(), 0.0);
    DoorPlane plane = make_plane(n, Eigen::Vector3d(line->point.x(), line->point.y(), 0.0), f.X_WC.translation());

    // IV-B: the volume of interest in the door frame D, centred on the designated point.
    const Eigen::Isometry3d X_WD = door_frame(plane, in.p_W_designated);
    const Eigen::Isometry3d X_DW = X_WD.inverse();
    const Eigen::Vector3d c_D = X_DW * in.p_W_designated;
    const Eigen::Vector3d lo_D = c_D - 0.5 * p_.voi_size, hi_D = c_D + 0.5 * p_.voi_size;
    Eigen::Vector3d lo_W = Eigen::Vector3d::Constant(1e9), hi_W = Eigen::Vector3d::Constant(-1e9);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d q((k & 1) ? hi_D.x() : lo_D.x(), (k & 2) ? hi_D.y() : lo_D.y(), (k & 4) ? hi_D.z() : lo_D.z());
      const Eigen::Vector3d w = X_WD * q;
      lo_W = lo_W.cwiseMin(w);
      hi_W = hi_W.cwiseMax(w);
    }
    std::vector<Eigen::Vector3d> voi;
    std::vector<double> depth;
    for (const auto& pw : points_in_box(f, lo_W, hi_W)) {
      const Eigen::Vector3d q = X_DW * pw.cast<double>();
      if ((q.array() < lo_D.array()).any() || (q.array() > hi_D.array()).any()) continue;
      voi.push_back(q);
      depth.push_back((f.X_WC.inverse() * pw.cast<double>()).z());
    }
    if (voi.size() < 200)
      return Observation::not_found(name(), "only " + std::to_string(voi.size()) +
                                                " valid depth points in the volume of interest around the designated point");
    // 5 mm histogram of depth along x_D; the fullest bin is the door.
    const int bins = std::max(1, static_cast<int>(std::ceil(p_.voi_size.x() / p_.histogram_bin)));
    std::vector<int> hist(static_cast<std::size_t>(bins), 0);
    for (const auto& q : voi) {
      const int b = std::clamp(static_cast<int>((q.x() - lo_D.x()) / p_.histogram_bin), 0, bins - 1);
      ++hist[static_cast<std::size_t>(b)];
    }
    const int best = static_cast<int>(std::max_element(hist.begin(), hist.end()) - hist.begin());
    // The Kinect's quantisation spreads a plane over a few bins: the door is the fullest bin and
    // its neighbours; their mean depth refines it.
    double sum = 0;
    int count = 0;
    for (const auto& q : voi) {
      const int b = static_cast<int>((q.x() - lo_D.x()) / p_.histogram_bin);
      if (std::abs(b - best) <= 1) { sum += q.x(); ++count; }
    }
    if (count < static_cast<int>(0.15 * static_cast<double>(voi.size())) || count < 100)
      return Observation::not_found(name(), "no door plane in the volume of interest (fullest 5 mm bin holds " +
                                                std::to_string(hist[static_cast<std::size_t>(best)]) + " of " +
                                                std::to_string(voi.size()) + " points)");
    const double x_door = sum / count;
    plane = make_plane(n, X_WD * Eigen::Vector3d(x_door, 0, 0), f.X_WC.translation());

    // IV-C: points more than 3.5 cm in front of the door, occupancy grid, 26-connected clusters.
    // Points farther out than any handle stands (handle_max_front) are something else: at a
    // close start the robot's own gripper is in view below the handle, 9-25 cm out of the door,
    // and joined the handle's cluster (or was taken for it) when they were kept.
    std::vector<Eigen::Vector3d> front;
    std::vector<double> footprint;
    HandleEvidence ev;
    for (std::size_t i = 0; i < voi.size(); ++i) {
      const double h = x_door - voi[i].x();
      if (h > p_.handle_min_offset && h <= p_.handle_max_front) {
        front.push_back(voi[i]);
        footprint.push_back(0.5 * depth[i] / f.K.fx);
      } else if (h > 0.008) {
        ev.mount_W.push_back((X_WD * voi[i]).cast<float>());
      }
    }
    const auto clusters = grid_clusters(front, lo_D, hi_D, p_.grid_cell, footprint);
    const GridCluster* chosen = nullptr;
    double chosen_d = 1e9;
    std::string sizes;
    for (const auto& cl : clusters) {
      // Size from the points themselves: the 2 cm cells would round a 6.5 cm knob up to 10 cm.
      Eigen::Vector3d pmin = Eigen::Vector3d::Constant(1e9), pmax = Eigen::Vector3d::Constant(-1e9);
      for (int i : cl.points) {
        pmin = pmin.cwiseMin(front[static_cast<std::size_t>(i)]);
        pmax = pmax.cwiseMax(front[static_cast<std::size_t>(i)]);
      }
      // Seed 001's filter (at least 4 cm long, at most 10 cm tall) per handle shape and read
      // along the cluster's own long axis (a vertical pull handle is a handle): a round knob at
      // most handle_max_height across, an elongated grip (lever, bar, vertical pull) at most
      // grip_max_thickness thick. One 10 cm limit for both let a 30 x 8 cm slab (a letter box,
      // a sign) pass as a lever.
      const double len = pmax.y() - pmin.y(), height = pmax.z() - pmin.z();
      const std::string misfit = handle_size_problem(len, height, p_);
      if (!misfit.empty() || cl.points.size() < 15) {
        if (sizes.size() < 160)
          sizes += " " + std::to_string(static_cast<int>(len * 100 + 0.5)) + "x" +
                   std::to_string(static_cast<int>(height * 100 + 0.5)) + " cm " +
                   (misfit.empty() ? "(under 15 points)" : misfit) + ";";
        continue;
      }
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (int i : cl.points) m += front[static_cast<std::size_t>(i)];
      m /= static_cast<double>(cl.points.size());
      const double d = (m - c_D).norm();
      if (d < chosen_d) { chosen_d = d; chosen = &cl; }
    }
    if (!chosen)
      return Observation::not_found(name(), "no handle: " + std::to_string(clusters.size()) +
                                                " clusters in front of the door, none of a handle's size (across x upright:" +
                                                sizes + ")");
    for (int i : chosen->points) ev.handle_W.push_back((X_WD * front[static_cast<std::size_t>(i)]).cast<float>());
    Observation obs;
    obs.strategy = name();
    obs.found = true;
    if (!describe_handle(ev, plane, "", nullptr, obs)) return Observation::not_found(name(), obs.reason);
    const GraspRule rule = grasp_rule_for(lib_.get(), obs.handle_type);
    describe_handle(ev, plane, obs.handle_type, &rule, obs);
    // Door edges from the scan points on the door line.
    std::vector<double> ys;
    double y_min = 1e9, y_max = -1e9;
    for (const auto& s : *scan) {
      const double y = (X_DW * Eigen::Vector3d(s.x(), s.y(), X_WD.translation().z())).y();
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
    for (const auto& s : line->inliers) ys.push_back((X_DW * Eigen::Vector3d(s.x(), s.y(), X_WD.translation().z())).y());
    const auto [y_r, y_l] = door_extent(ys, y_min, y_max);
    describe_door(plane, X_WD, y_r, y_l, obs);
    obs.fixture = fixture_of(f, plane, obs.X_WH.translation());
    obs.confidence = 0.5;  // type from shape alone
    obs.reason = "type " + obs.handle_type + " from shape; " + std::to_string(ev.handle_W.size()) + " handle points" +
                 (obs.reason.empty() ? "" : "; " + obs.reason);
    return obs;
  }

 private:
  DetectorParams p_;
  std::shared_ptr<const TemplateLibrary> lib_;
};

}  // namespace

std::unique_ptr<DoorDetector> make_geometric_detector(const DetectorParams& p, std::shared_ptr<const TemplateLibrary> lib) {
  return std::make_unique<GeometricDetector>(p, std::move(lib));
}

}  // namespace ajar::perception

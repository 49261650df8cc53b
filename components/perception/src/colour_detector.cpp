// Strategy "colour" (seed 000 III): the door segmented by a colour model in the RGB image
// (normalised rg chromaticity, so shading does not matter), the handle as the non-door region
// inside it, both localised in 3-D with the registered depth.
// The handle: the non-door-coloured points in front of the door plane, within the door's extent.
// The colour model is fixed by the deployment (door_colour_rgb) or, by default, learnt from
// patches 12-20 cm above and below the designated point, where the door is.
#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "ajar/perception/grid_clusters.hpp"
#include "strategies.hpp"

namespace ajar::perception {
namespace {

Eigen::Vector2d chroma(const std::uint8_t* px) {
  const double s = static_cast<double>(px[0]) + px[1] + px[2] + 1e-9;
  return {px[0] / s, px[1] / s};
}

class ColourDetector final : public DoorDetector {
 public:
  ColourDetector(const DetectorParams& p, std::shared_ptr<const TemplateLibrary> lib) : p_(p), lib_(std::move(lib)) {}
  std::string name() const override { return "colour"; }

  Observation detect(const DetectorInput& in) const override {
    const std::string problem = input_problem(in);
    if (!problem.empty()) return Observation::not_found(name(), problem);
    const FrameView& f = in.frame;
    if (!f.rgb) return Observation::not_found(name(), "the frame has no colour image (strategy colour needs RGB)");
    const Eigen::Vector3d q0 = *f.project(in.p_W_designated);
    const int u0 = static_cast<int>(q0.x()), v0 = static_cast<int>(q0.y());
    const int W = f.width, H = f.height;
    // Colour model.
    Eigen::Vector2d model;
    if (p_.door_colour_rgb.size() == 3) {
      const std::uint8_t c[3] = {static_cast<std::uint8_t>(p_.door_colour_rgb[0]),
                                 static_cast<std::uint8_t>(p_.door_colour_rgb[1]),
                                 static_cast<std::uint8_t>(p_.door_colour_rgb[2])};
      model = chroma(c);
    } else {
      // Patches 12-20 cm above and below the point, 16 cm wide; the model is a chromaticity mode
      // of them. Next to the latch edge the patches also catch the wall: of two strong modes the
      // one seen deeper wins, as doors are recessed or flush with the wall (seed 001 IV-A).
      const double px_per_m = f.K.fx / q0.z();
      const int half_w = static_cast<int>(0.08 * px_per_m) + 1;
      std::vector<double> rs, gs;
      std::vector<Eigen::Vector3d> ps;  // 3-D point of each sample (NaN when no depth)
      for (int sign : {-1, 1})
        for (int dv = static_cast<int>(0.12 * px_per_m); dv <= static_cast<int>(0.20 * px_per_m); dv += 2)
          for (int du = -half_w; du <= half_w; du += 2) {
            const int u = u0 + du, v = v0 + sign * dv;
            if (u < 0 || v < 0 || u >= W || v >= H) continue;
            const Eigen::Vector2d c = chroma(f.rgb + 3 * (static_cast<std::size_t>(v) * W + u));
            rs.push_back(c.x());
            gs.push_back(c.y());
            const int d = f.depth_mm[static_cast<std::size_t>(v) * W + u];
            ps.push_back(d > 0 ? f.point_W(u, v, d * 0.001) : Eigen::Vector3d::Constant(std::nan("")));
          }
      if (rs.size() < 20) return Observation::not_found(name(), "too little of the image around the designated point to learn the door colour");
      std::vector<int> hist(100 * 100, 0);
      auto bin = [](double x) { return std::clamp(static_cast<int>(x * 100.0), 0, 99); };
      for (std::size_t i = 0; i < rs.size(); ++i) ++hist[static_cast<std::size_t>(bin(rs[i]) * 100 + bin(gs[i]))];
      auto smoothed = [&](int i, int j) {
        int sum = 0;
        for (int di = -1; di <= 1; ++di)
          for (int dj = -1; dj <= 1; ++dj) sum += hist[static_cast<std::size_t>((i + di) * 100 + j + dj)];
        return sum;
      };
      auto centre = [](int k) { return Eigen::Vector2d((k / 100 + 0.5) / 100.0, (k % 100 + 0.5) / 100.0); };
      int best = -1, best_i = 0, second = -1, second_i = -1;
      for (int pass = 0; pass < 2; ++pass)
        for (int i = 1; i < 99; ++i)
          for (int j = 1; j < 99; ++j) {
            const int k = i * 100 + j, sum = smoothed(i, j);
            if (pass == 0 && sum > best) { best = sum; best_i = k; }
            if (pass == 1 && sum > second && (centre(k) - centre(best_i)).norm() > 0.04) { second = sum; second_i = k; }
          }
      // Surfaces of both modes are parallel (door and wall): the patches' plane normal tells
      // "deeper" apart independently of where in the image each mode lies.
      Eigen::Vector3d pm = Eigen::Vector3d::Zero();
      int np = 0;
      for (const auto& q : ps) if (q.allFinite()) { pm += q; ++np; }
      Eigen::Vector3d n_patch = -f.X_WC.linear().col(2);
      if (np > 10) {
        pm /= np;
        Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
        for (const auto& q : ps) if (q.allFinite()) C += (q - pm) * (q - pm).transpose();
        n_patch = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors().col(0);
        if (n_patch.dot(f.X_WC.translation() - pm) < 0) n_patch = -n_patch;
      }
      // Mean chromaticity and median height along n_patch of the samples near a mode.
      auto refine = [&](int k, Eigen::Vector2d& mean, double& depth) {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        int n = 0;
        std::vector<double> z;
        for (std::size_t i = 0; i < rs.size(); ++i) {
          if ((Eigen::Vector2d(rs[i], gs[i]) - centre(k)).norm() >= 0.02) continue;
          sum += Eigen::Vector2d(rs[i], gs[i]);
          ++n;
          if (ps[i].allFinite()) z.push_back(n_patch.dot(ps[i]));
        }
        mean = n > 0 ? Eigen::Vector2d(sum / n) : centre(k);
        depth = 0;
        if (z.empty()) return;
        std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
        depth = z[z.size() / 2];
      };
      double depth_best = 0;
      refine(best_i, model, depth_best);
      if (second_i >= 0 && second >= best / 4) {
        Eigen::Vector2d m2;
        double depth_second = 0;
        refine(second_i, m2, depth_second);
        if (depth_second < depth_best - 0.015) model = m2;  // farther from the viewer: the door
      }
    }
    cv::Mat mask(H, W, CV_8UC1);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const std::uint8_t* px = f.rgb + 3 * (static_cast<std::size_t>(v) * W + u);
        const bool dark = static_cast<int>(px[0]) + px[1] + px[2] < 45;
        mask.at<std::uint8_t>(v, u) = (!dark && (chroma(px) - model).norm() < p_.colour_tolerance) ? 255 : 0;
      }
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    // The door: the colour region with the most pixels in a window around the designated point.
    std::vector<int> votes(static_cast<std::size_t>(n), 0);
    const int rw = static_cast<int>(0.2 * f.K.fx / q0.z());
    for (int v = std::max(0, v0 - rw); v < std::min(H, v0 + rw); ++v)
      for (int u = std::max(0, u0 - rw); u < std::min(W, u0 + rw); ++u) ++votes[static_cast<std::size_t>(labels.at<int>(v, u))];
    votes[0] = 0;
    const int door = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    if (door == 0 || stats.at<int>(door, cv::CC_STAT_AREA) < 2000)
      return Observation::not_found(name(), "no door-coloured region around the designated point");
    // Door plane from the door pixels' depth near the point.
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(p_.passthrough_half_size);
    std::vector<int> idx;
    const auto pts = points_in_box(f, in.p_W_designated - half, in.p_W_designated + half, &idx);
    std::vector<Eigen::Vector3d> door_pts;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (labels.at<int>(idx[i] / W, idx[i] % W) == door) door_pts.push_back(pts[i].cast<double>());
    if (door_pts.size() < 200)
      return Observation::not_found(name(), "only " + std::to_string(door_pts.size()) + " door-coloured pixels with depth");
    DoorPlane plane;
    double tol = 1e9;
    for (int round = 0; round < 3; ++round) {
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      int cnt = 0;
      for (const auto& p : door_pts) if (round == 0 || std::abs(plane.height_of(p)) < tol) { m += p; ++cnt; }
      if (cnt < 50) break;
      m /= cnt;
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for (const auto& p : door_pts) if (round == 0 || std::abs(plane.height_of(p)) < tol) C += (p - m) * (p - m).transpose();
      plane = make_plane(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors().col(0), m, f.X_WC.translation());
      tol = round == 0 ? 0.015 : 0.01;
    }
    if (std::abs(plane.n_W.z()) > std::sin(20.0 * M_PI / 180.0))
      return Observation::not_found(name(), "the door-coloured surface is not vertical");
    // Door edges: door-coloured pixels in the rows around the designated point.
    const Eigen::Isometry3d X_WD = door_frame(plane, in.p_W_designated);
    const Eigen::Isometry3d X_DW = X_WD.inverse();
    std::vector<double> ys;
    double y_min = 1e9, y_max = -1e9;
    for (int v = std::max(0, v0 - 20); v < std::min(H, v0 + 20); v += 2)
      for (int u = 0; u < W; ++u) {
        const int d = f.depth_mm[static_cast<std::size_t>(v) * W + u];
        if (d == 0) continue;
        const double y = (X_DW * f.point_W(u, v, d * 0.001)).y();
        y_min = std::min(y_min, y);
        y_max = std::max(y_max, y);
        if (labels.at<int>(v, u) == door) ys.push_back(y);
      }
    const auto [y_r, y_l] = door_extent(ys, y_min, y_max);
    // The handle: what is not door-coloured, in front of the door and within the door's extent
    // (in 3-D, so a handle whose image overlaps the door's edge is still inside the door).
    std::vector<Eigen::Vector3d> front_D;
    std::vector<Eigen::Vector3f> front_W;
    HandleEvidence ev;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (labels.at<int>(idx[i] / W, idx[i] % W) == door) continue;
      const Eigen::Vector3d pw = pts[i].cast<double>();
      const double h = plane.height_of(pw);
      if (h < 0.008 || h > p_.handle_max_offset || (pw - in.p_W_designated).norm() > 0.3) continue;
      const Eigen::Vector3d d = X_DW * pw;
      if ((std::isfinite(y_r) && d.y() < y_r + 0.005) || (std::isfinite(y_l) && d.y() > y_l - 0.005)) continue;
      if (h <= p_.handle_min_offset) { ev.mount_W.push_back(pts[i]); continue; }
      front_D.push_back(d);
      front_W.push_back(pts[i]);
    }
    const Eigen::Vector3d c_D = X_DW * in.p_W_designated;
    const auto clusters = grid_clusters(front_D, c_D - Eigen::Vector3d::Constant(0.32),
                                        c_D + Eigen::Vector3d::Constant(0.32), Eigen::Vector3d::Constant(0.01), {});
    const GridCluster* best = nullptr;
    double best_d = 1e9;
    for (const auto& cl : clusters) {
      if (cl.points.size() < 15) continue;
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (int i : cl.points) m += front_D[static_cast<std::size_t>(i)];
      m /= static_cast<double>(cl.points.size());
      if ((m - c_D).norm() < best_d) { best_d = (m - c_D).norm(); best = &cl; }
    }
    if (!best || best_d > p_.max_point_distance + 0.05)
      return Observation::not_found(name(), "no non-door-coloured object in front of the door near the designated point (" +
                                                std::to_string(front_D.size()) + " points in " + std::to_string(clusters.size()) +
                                                " clusters, nearest " + std::to_string(best_d) + " m away)");
    for (int i : best->points) ev.handle_W.push_back(front_W[static_cast<std::size_t>(i)]);
    Observation obs;
    obs.strategy = name();
    obs.found = true;
    if (!describe_handle(ev, plane, "", nullptr, obs)) return Observation::not_found(name(), obs.reason);
    const GraspRule rule = grasp_rule_for(lib_.get(), obs.handle_type);
    describe_handle(ev, plane, obs.handle_type, &rule, obs);
    describe_door(plane, X_WD, y_r, y_l, obs);
    obs.fixture = fixture_of(in.frame, plane, obs.X_WH.translation());
    obs.confidence = 0.5;  // type from shape alone
    obs.reason = "type " + obs.handle_type + " from shape; door colour rg (" + std::to_string(model.x()) + ", " +
                 std::to_string(model.y()) + ")" + (obs.reason.empty() ? "" : "; " + obs.reason);
    return obs;
  }

 private:
  DetectorParams p_;
  std::shared_ptr<const TemplateLibrary> lib_;
};

}  // namespace

std::unique_ptr<DoorDetector> make_colour_detector(const DetectorParams& p, std::shared_ptr<const TemplateLibrary> lib) {
  return std::make_unique<ColourDetector>(p, std::move(lib));
}

}  // namespace ajar::perception

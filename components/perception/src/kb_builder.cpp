#include "ajar/perception/kb_builder.hpp"

#include <cmath>
#include <ostream>
#include <random>

#include "ajar/perception/detector.hpp"
#include "ajar/perception/pcl_backend.hpp"
#include "ajar/perception/recognition.hpp"
#include "config/knowledge_base.pb.h"

namespace ajar::perception {

RenderedView render_handle_view(const std::string& model, const ViewSpec& v) {
  synthetic::DoorSceneSpec s;
  s.handle = model;
  s.door_yaw = v.door_yaw;
  s.door_y = v.door_y;
  s.hinge_left = v.hinge_left;
  s.handle_height = v.handle_height;
  s.door_width = v.door_width;
  const synthetic::DoorScene scene = synthetic::make_door_scene(s);
  const Eigen::Vector3d cam(s.door_x - v.camera_distance, 0.0, v.handle_height + v.camera_height);
  const double pitch = std::atan2(v.camera_height, v.camera_distance);
  synthetic::KinectNoise noise;
  noise.seed = v.seed;
  RenderedView out;
  out.frame = synthetic::render(scene.scene, Intrinsics{}, synthetic::camera_pose(cam, 0.0, pitch), 640, 480, noise);
  out.truth = scene.truth;
  out.designated_W = scene.truth.p_WH + v.click_offset;
  return out;
}

std::vector<ViewSpec> template_views(const std::string& type) {
  std::vector<ViewSpec> out;
  std::uint32_t seed = 1000;
  for (int hinge = 0; hinge < (type == "lever" ? 2 : 1); ++hinge)
    for (double dist : {1.1, 1.6})
      for (double up : {0.25, 0.45})
        for (double yaw_deg : {-30.0, -15.0, 0.0, 15.0, 30.0}) {
          ViewSpec v;
          v.door_yaw = yaw_deg * M_PI / 180.0;
          v.camera_distance = dist;
          v.camera_height = up;
          v.hinge_left = hinge == 1;
          v.seed = seed++;
          out.push_back(v);
        }
  return out;
}

std::vector<ViewSpec> held_out_views(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::vector<ViewSpec> out;
  for (int i = 0; i < n; ++i) {
    ViewSpec v;
    v.door_yaw = U(-35, 35) * M_PI / 180.0;
    v.camera_distance = U(1.0, 1.8);
    v.camera_height = U(0.2, 0.5);
    v.hinge_left = U(0, 1) < 0.5;
    v.door_y = U(-0.2, 0.2);
    v.handle_height = U(0.9, 1.1);
    v.door_width = U(0.75, 1.0);
    v.click_offset = Eigen::Vector3d(U(-0.01, 0.02), U(-0.04, 0.04), U(-0.04, 0.04));
    v.seed = 500000u + seed * 1000u + static_cast<std::uint32_t>(i);
    out.push_back(v);
  }
  return out;
}

void add_type_knowledge(ajar::config::KnowledgeBase& kb) {
  using ajar::config::GraspPattern;
  using ajar::config::SubOperation;
  auto add = [&](const std::string& type, GraspPattern::Point point, double alpha, bool vertical,
                 std::vector<std::pair<SubOperation::Kind, double>> steps) {
    auto* t = kb.add_types();
    t->set_handle_type(type);
    t->mutable_grasp()->set_point(point);
    t->mutable_grasp()->set_alpha(alpha);
    t->mutable_grasp()->set_fingers_vertical(vertical);
    t->mutable_grasp()->set_pregrasp_distance(0.10);
    for (const auto& [kind, angle] : steps) {
      auto* s = t->add_opening_pattern();
      s->set_kind(kind);
      s->set_angle(angle);
      if (kind == SubOperation::PUSH_OR_PULL_DOOR) s->set_distance(0.30);  // seed 001 VI-D
    }
    t->mutable_prior();
  };
  const double deg = M_PI / 180.0;
  // seed 002 Fig. 4: reach pre-grasp, grasp, rotate, push / pull; seed 001 for lever twisting.
  add("lever", GraspPattern::FROM_FREE_END, 0.35, true,
      {{SubOperation::REACH_PREGRASP, 0}, {SubOperation::GRASP, 0}, {SubOperation::TWIST_LEVER, 45 * deg},
       {SubOperation::PUSH_OR_PULL_DOOR, 35 * deg}, {SubOperation::RELEASE, 0}, {SubOperation::RETREAT, 0}});
  add("knob", GraspPattern::CENTRE, 0.5, true,
      {{SubOperation::REACH_PREGRASP, 0}, {SubOperation::GRASP, 0}, {SubOperation::ROTATE_KNOB, 75 * deg},
       {SubOperation::PUSH_OR_PULL_DOOR, 35 * deg}, {SubOperation::RELEASE, 0}, {SubOperation::RETREAT, 0}});
  add("pull", GraspPattern::CENTRE, 0.5, false,
      {{SubOperation::REACH_PREGRASP, 0}, {SubOperation::GRASP, 0}, {SubOperation::PUSH_OR_PULL_DOOR, 35 * deg},
       {SubOperation::RELEASE, 0}, {SubOperation::RETREAT, 0}});
  add("bar", GraspPattern::CENTRE, 0.5, true,
      {{SubOperation::REACH_PREGRASP, 0}, {SubOperation::GRASP, 0}, {SubOperation::PUSH_OR_PULL_DOOR, 35 * deg},
       {SubOperation::RELEASE, 0}, {SubOperation::RETREAT, 0}});
}

ajar::config::KnowledgeBase build_knowledge_base(const KbBuildOptions& opt, std::ostream* log) {
  ajar::config::KnowledgeBase kb;
  kb.set_version(1);
  kb.set_normal_radius(opt.normal_radius);
  DetectorParams params;
  kb.set_cluster_min_offset(params.handle_recognition_min_offset);
  std::vector<std::string> names = opt.objects;
  if (names.empty())
    for (const auto& m : synthetic::handle_catalogue()) names.push_back(m.name);
  int total = 0;
  for (const auto& name : names) {
    const auto& model = synthetic::handle_model(name);
    auto* t = kb.add_templates();
    t->set_object(name);
    t->set_handle_type(model.type);
    auto views = template_views(model.type);
    if (opt.views_per_object > 0 && static_cast<int>(views.size()) > opt.views_per_object) {
      // An even subset of the grid.
      std::vector<ViewSpec> sub;
      for (int i = 0; i < opt.views_per_object; ++i)
        sub.push_back(views[static_cast<std::size_t>(i) * views.size() / static_cast<std::size_t>(opt.views_per_object)]);
      views.swap(sub);
    }
    int kept = 0;
    for (std::size_t i = 0; i < views.size(); ++i) {
      const RenderedView rv = render_handle_view(name, views[i]);
      DetectorInput in;
      in.frame = rv.frame.view();
      in.p_W_designated = rv.designated_W;
      std::string why;
      const auto hc = extract_handle_candidate(in, params, why);
      if (!hc) continue;
      const auto vfh = vfh_descriptor(hc->cluster_W, hc->viewpoint_W, opt.normal_radius);
      if (!vfh) continue;
      auto* v = t->add_views();
      v->set_view_id(static_cast<std::uint32_t>(i));
      v->set_door_yaw(views[i].door_yaw);
      v->set_camera_distance(views[i].camera_distance);
      v->set_camera_height(views[i].camera_height);
      v->set_mirrored(views[i].hinge_left);
      for (float x : *vfh) v->add_vfh(x);
      const Eigen::Vector2d ext = cluster_extent(hc->cluster_W, hc->X_WD);
      v->set_extent_y(static_cast<float>(ext.x()));
      v->set_extent_z(static_cast<float>(ext.y()));
      for (const auto& h : cvfh_descriptor(hc->cluster_W, hc->viewpoint_W, opt.normal_radius)) {
        auto* c = v->add_cvfh();
        for (float x : h) c->add_bins(x);
      }
      if (opt.store_points) {
        const Eigen::Isometry3d X_DW = hc->X_WD.inverse();
        for (const auto& p : hc->cluster_W) {
          const Eigen::Vector3d q = X_DW * p.cast<double>();
          v->add_points_d(static_cast<float>(q.x()));
          v->add_points_d(static_cast<float>(q.y()));
          v->add_points_d(static_cast<float>(q.z()));
        }
      }
      ++kept;
    }
    total += kept;
    if (log) *log << name << " (" << model.type << "): " << kept << " of " << views.size() << " views\n";
  }
  add_type_knowledge(kb);
  kb.set_generator("ajar kb build: " + std::to_string(names.size()) + " objects, " + std::to_string(total) +
                   " views (synthetic Kinect v1 renders, VFH + CVFH, normal radius " +
                   std::to_string(opt.normal_radius) + " m)");
  return kb;
}

}  // namespace ajar::perception

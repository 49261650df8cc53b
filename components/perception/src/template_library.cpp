#include "ajar/perception/template_library.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "config/knowledge_base.pb.h"

namespace ajar::perception {
namespace {

int shape_class(double extent_y, double extent_z);

bool to_hist(const google::protobuf::RepeatedField<float>& v, Histogram308& h) {
  if (v.size() != 308) return false;
  for (int i = 0; i < 308; ++i) h[static_cast<std::size_t>(i)] = v.Get(i);
  return true;
}

}  // namespace

TemplateLibrary::TemplateLibrary(const ajar::config::KnowledgeBase& kb)
    : kb_(std::make_unique<ajar::config::KnowledgeBase>(kb)) {
  if (kb_->normal_radius() > 0) normal_radius_ = kb_->normal_radius();
  for (int o = 0; o < kb_->templates_size(); ++o) {
    const auto& t = kb_->templates(o);
    for (int v = 0; v < t.views_size(); ++v) {
      const int shape = shape_class(t.views(v).extent_y(), t.views(v).extent_z());
      Histogram308 h;
      if (to_hist(t.views(v).vfh(), h)) {
        vfh_.push_back(h);
        vfh_entry_.push_back({o, v, shape, t.views(v).extent_y(), t.views(v).extent_z()});
      }
      for (const auto& c : t.views(v).cvfh())
        if (to_hist(c.bins(), h)) {
          cvfh_.push_back(h);
          cvfh_entry_.push_back({o, v, shape, t.views(v).extent_y(), t.views(v).extent_z()});
        }
    }
  }
}

TemplateLibrary::~TemplateLibrary() = default;

std::size_t TemplateLibrary::objects() const { return static_cast<std::size_t>(kb_->templates_size()); }

std::shared_ptr<const TemplateLibrary> TemplateLibrary::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("knowledge base '" + path + "' cannot be opened; build one with `ajar kb build -o " + path + "`");
  ajar::config::KnowledgeBase kb;
  if (!kb.ParseFromIstream(&in))
    throw std::runtime_error("knowledge base '" + path + "' is not a protobuf ajar.config.KnowledgeBase");
  if (kb.templates_size() == 0)
    throw std::runtime_error("knowledge base '" + path + "' has no templates; rebuild it with `ajar kb build`");
  return std::make_shared<const TemplateLibrary>(kb);
}

namespace {

// Shape class of a cluster: 1 horizontal, 2 vertical, 0 round (or unknown).
int shape_class(double extent_y, double extent_z) {
  if (!(extent_y > 0) || !(extent_z > 0)) return -1;
  if (extent_y > 1.6 * extent_z) return 1;
  if (extent_z > 1.6 * extent_y) return 2;
  return 0;
}

}  // namespace

template <class Dist>
std::optional<TemplateMatch> TemplateLibrary::nearest(const std::vector<Entry>& entries, const Eigen::Vector2d* extent,
                                                      Dist dist) const {
  const int shape = extent ? shape_class(extent->x(), extent->y()) : -1;
  if (entries.empty()) return std::nullopt;
  bool any_same = false;
  for (const auto& e : entries) any_same = any_same || (shape >= 0 && e.shape == shape);
  // Best distance per object; the match is the nearest object, its confidence against the
  // nearest object of another type.
  std::vector<double> best(static_cast<std::size_t>(kb_->templates_size()), std::numeric_limits<double>::infinity());
  std::vector<int> best_view(best.size(), -1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (any_same && entries[i].shape != shape) continue;
    double d = dist(i);
    // VFH hardly sees size (its distance component is normalised): a 13 cm lever and a 23 cm
    // cabinet bar, or a name plate and a flat lever, differ mostly in extent. The histogram
    // distance grows by one for every 3 cm of difference in the cluster's extent.
    if (extent && entries[i].extent_y > 0)
      d *= 1.0 + (std::abs(extent->x() - entries[i].extent_y) + std::abs(extent->y() - entries[i].extent_z)) / 0.03;
    const auto o = static_cast<std::size_t>(entries[i].object);
    if (d < best[o]) { best[o] = d; best_view[o] = entries[i].view; }
  }
  std::size_t b = 0;
  for (std::size_t o = 1; o < best.size(); ++o)
    if (best[o] < best[b]) b = o;
  if (!std::isfinite(best[b])) return std::nullopt;
  double other = std::numeric_limits<double>::infinity();
  const std::string& type_b = kb_->templates(static_cast<int>(b)).handle_type();
  for (std::size_t o = 0; o < best.size(); ++o)
    if (kb_->templates(static_cast<int>(o)).handle_type() != type_b) other = std::min(other, best[o]);
  TemplateMatch m;
  m.object = kb_->templates(static_cast<int>(b)).object();
  m.handle_type = type_b;
  m.view = best_view[b];
  m.distance = best[b];
  m.confidence = std::isfinite(other) ? other / (best[b] + other + 1e-12) : 1.0;
  return m;
}

std::optional<TemplateMatch> TemplateLibrary::match_vfh(const Histogram308& h, const Eigen::Vector2d* e) const {
  return nearest(vfh_entry_, e, [&](std::size_t i) { return histogram_distance(h, vfh_[i]); });
}

std::optional<TemplateMatch> TemplateLibrary::match_cvfh(const std::vector<Histogram308>& hs, const Eigen::Vector2d* e) const {
  if (hs.empty()) return std::nullopt;
  return nearest(cvfh_entry_, e, [&](std::size_t i) {
    float d = std::numeric_limits<float>::infinity();
    for (const auto& h : hs) d = std::min(d, histogram_distance(h, cvfh_[i]));
    return static_cast<double>(d);
  });
}

std::optional<GraspRule> TemplateLibrary::grasp_rule(const std::string& type) const {
  for (const auto& t : kb_->types())
    if (t.handle_type() == type && t.has_grasp()) {
      GraspRule r;
      r.from_free_end = t.grasp().point() == ajar::config::GraspPattern::FROM_FREE_END;
      if (t.grasp().alpha() > 0) r.alpha = t.grasp().alpha();
      r.fingers_vertical = t.grasp().fingers_vertical();
      return r;
    }
  return std::nullopt;
}

void save_knowledge_base(const ajar::config::KnowledgeBase& kb, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !kb.SerializeToOstream(&out))
    throw std::runtime_error("cannot write the knowledge base to '" + path + "' (directory missing or not writable?)");
}

}  // namespace ajar::perception

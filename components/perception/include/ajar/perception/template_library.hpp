#pragma once
// The knowledge base in memory (config/knowledge_base.proto, seed 002 II): templates for the
// nearest-neighbour match of VFH / CVFH descriptors, and per handle type the grasp pattern, the
// door-opening pattern and the prior knowledge. The protobuf stays behind this header.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ajar/perception/door_geometry.hpp"
#include "ajar/perception/pcl_backend.hpp"

namespace ajar::config { class KnowledgeBase; }

namespace ajar::perception {

struct TemplateMatch {
  std::string object;       // nearest template's object
  std::string handle_type;  // its type ("distractor" for a look-alike)
  int view = -1;
  double distance = 0;      // L1 distance to it
  double confidence = 0;    // d_other / (d_best + d_other), d_other = nearest of another type
};

class TemplateLibrary {
 public:
  explicit TemplateLibrary(const ajar::config::KnowledgeBase& kb);
  ~TemplateLibrary();
  TemplateLibrary(const TemplateLibrary&) = delete;
  TemplateLibrary& operator=(const TemplateLibrary&) = delete;

  /// Reads a protobuf binary knowledge base; throws std::runtime_error naming the file and
  /// what is wrong (missing, unreadable, not a knowledge base, no templates).
  static std::shared_ptr<const TemplateLibrary> load(const std::string& path);

  /// Nearest neighbour by L1 distance among the templates whose shape class (horizontal,
  /// vertical or round, from the cluster's extent along the door and vertically [m]) is that of
  /// `extent_yz` (all templates when none has it or `extent_yz` is null), the distance scaled by
  /// 1 + (|extent difference| summed) / 3 cm, as VFH does not see size.
  std::optional<TemplateMatch> match_vfh(const Histogram308& h, const Eigen::Vector2d* extent_yz = nullptr) const;
  std::optional<TemplateMatch> match_cvfh(const std::vector<Histogram308>& hs,
                                          const Eigen::Vector2d* extent_yz = nullptr) const;
  /// The grasp pattern of `type` if the knowledge base has one.
  std::optional<GraspRule> grasp_rule(const std::string& type) const;
  double normal_radius() const { return normal_radius_; }
  const ajar::config::KnowledgeBase& proto() const { return *kb_; }
  std::size_t objects() const;
  std::size_t views() const { return vfh_.size(); }

 private:
  struct Entry {
    int object;
    int view;
    int shape;  // shape class of the view's cluster
    double extent_y, extent_z;  // [m] of the view's cluster (0 = unknown)
  };
  template <class Dist>
  std::optional<TemplateMatch> nearest(const std::vector<Entry>& entries, const Eigen::Vector2d* extent,
                                       Dist dist) const;
  std::unique_ptr<ajar::config::KnowledgeBase> kb_;
  std::vector<Histogram308> vfh_;
  std::vector<Entry> vfh_entry_;
  std::vector<Histogram308> cvfh_;
  std::vector<Entry> cvfh_entry_;
  double normal_radius_ = 0.015;
};

/// Writes `kb` as protobuf binary; throws std::runtime_error when the file cannot be written.
void save_knowledge_base(const ajar::config::KnowledgeBase& kb, const std::string& path);

}  // namespace ajar::perception

// Strategy "recognition" (seed 002 III): door plane by RANSAC, handle points in front of it,
// VFH (or CVFH) nearest neighbour in the template library, then the recognised type's grasp.
#include "ajar/perception/recognition.hpp"
#include "ajar/perception/template_library.hpp"
#include "strategies.hpp"

#include <stdexcept>

namespace ajar::perception {
namespace {

class RecognitionDetector final : public DoorDetector {
 public:
  RecognitionDetector(const DetectorParams& p, std::shared_ptr<const TemplateLibrary> lib)
      : p_(p), lib_(std::move(lib)) {
    if (!lib_ || lib_->views() == 0)
      throw std::invalid_argument(
          "strategy 'recognition' needs a knowledge base with templates: set perception.knowledge_base "
          "to a file made by `ajar kb build -o FILE`");
    if (p_.descriptor != "vfh" && p_.descriptor != "cvfh")
      throw std::invalid_argument("perception.descriptor_type must be 'vfh' or 'cvfh', not '" + p_.descriptor + "'");
  }
  std::string name() const override { return "recognition"; }

  Observation detect(const DetectorInput& in) const override {
    const std::string problem = input_problem(in);
    if (!problem.empty()) return Observation::not_found(name(), problem);
    std::string why;
    const auto hc = extract_handle_candidate(in, p_, why);
    if (!hc) return Observation::not_found(name(), why);
    std::optional<TemplateMatch> m;
    const Eigen::Vector2d extent = cluster_extent(hc->cluster_W, hc->X_WD);
    if (p_.descriptor == "cvfh") {
      m = lib_->match_cvfh(cvfh_descriptor(hc->cluster_W, hc->viewpoint_W, lib_->normal_radius()), &extent);
    } else {
      const auto h = vfh_descriptor(hc->cluster_W, hc->viewpoint_W, lib_->normal_radius());
      if (h) m = lib_->match_vfh(*h, &extent);
    }
    if (!m) return Observation::not_found(name(), "no descriptor could be computed for the object in front of the door");
    if (m->handle_type == "distractor")
      return Observation::not_found(name(), "the object at the designated point looks like a " + m->object +
                                                " (not a handle; confidence " + std::to_string(m->confidence) + ")");
    Observation obs;
    obs.strategy = name();
    obs.found = true;
    const GraspRule rule = grasp_rule_for(lib_.get(), m->handle_type);
    if (!describe_handle(hc->evidence, hc->plane, m->handle_type, &rule, obs))
      return Observation::not_found(name(), obs.reason);
    describe_door(hc->plane, hc->X_WD, hc->y_right, hc->y_left, obs);
    obs.fixture = fixture_of(in.frame, hc->plane, obs.X_WH.translation());
    obs.confidence = m->confidence;
    obs.reason = "recognised " + m->object + " (" + p_.descriptor + " distance " + std::to_string(m->distance) + ")" +
                 (obs.reason.empty() ? "" : "; " + obs.reason);
    return obs;
  }

 private:
  DetectorParams p_;
  std::shared_ptr<const TemplateLibrary> lib_;
};

}  // namespace

std::unique_ptr<DoorDetector> make_recognition_detector(const DetectorParams& p, std::shared_ptr<const TemplateLibrary> lib) {
  return std::make_unique<RecognitionDetector>(p, std::move(lib));
}

}  // namespace ajar::perception

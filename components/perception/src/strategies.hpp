#pragma once
// Internal: the three strategy classes (built by make_detector in detector.cpp).
#include <memory>

#include "ajar/perception/detector.hpp"
#include "ajar/perception/door_geometry.hpp"

namespace ajar::perception {

std::unique_ptr<DoorDetector> make_geometric_detector(const DetectorParams& p,
                                                      std::shared_ptr<const TemplateLibrary> lib);
std::unique_ptr<DoorDetector> make_recognition_detector(const DetectorParams& p,
                                                        std::shared_ptr<const TemplateLibrary> lib);
std::unique_ptr<DoorDetector> make_colour_detector(const DetectorParams& p,
                                                   std::shared_ptr<const TemplateLibrary> lib);

/// The grasp rule of `type`: the library's pattern when it has one, else the default.
GraspRule grasp_rule_for(const TemplateLibrary* lib, const std::string& type);

/// Door edges [y_right, y_left] in the door frame from the frame's points in a horizontal band
/// (+- 0.1 m about `X_WD`'s origin height) lying within 1.5 cm of the plane.
std::pair<double, double> door_edges_from_frame(const FrameView& frame, const DoorPlane& plane,
                                                const Eigen::Isometry3d& X_WD);

}  // namespace ajar::perception

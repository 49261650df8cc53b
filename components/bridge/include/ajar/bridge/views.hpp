// Views of ajar samples in the shapes Foxglove's panels draw (Foxglove's own schemas, written
// here as OMG IDL under their documented names `foxglove::RawImage`, `foxglove::PointCloud`,
// `foxglove::SceneUpdate`, so the Image and 3D panels recognise them), encoded as CDR (little
// endian, encapsulation header first) for the bridge's `cdr` channels.
//
// - camera/frame (ajar::msg::CameraFrame) -> /camera/image: the RGB image (rgb8), frame_id
//   "camera" (optical: x right, y down, z forward); /camera/cloud: the depth as points in the
//   camera frame C, every `kCloudStride`-th pixel of each `kCloudStride`-th row, with their colour,
//   frame_id "world" and the cloud's pose X_WC, so the 3D panel puts it where the camera saw it.
// - door/observation (ajar::msg::DoorObservation) -> /door/markers: one entity "door" in frame
//   "world": the door plane near the handle (translucent 0.8 x 0.8 m panel), the handle (a bar
//   along its x, handle_length long), the grasp point (sphere) and the approach (arrow); a NOT_FOUND
//   observation deletes the entity.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace ajar::bridge::views {

inline constexpr uint32_t kCloudStride = 4;

const std::string& raw_image_idl();    // root foxglove::RawImage
const std::string& point_cloud_idl();  // root foxglove::PointCloud
const std::string& scene_update_idl(); // root foxglove::SceneUpdate

// Decodes a camera/frame sample once for both views. Not thread-safe: one per reader.
class CameraFrameViews {
 public:
  CameraFrameViews();
  ~CameraFrameViews();
  // False (and `error` says why) for bytes that are not a CameraFrame.
  bool decode(const uint8_t* cdr, size_t size, std::string& error);
  std::string image() const;  // CDR of a foxglove::RawImage
  std::string cloud() const;  // CDR of a foxglove::PointCloud

 private:
  struct Frame;
  std::unique_ptr<Frame> frame_;
};

// CDR of a foxglove::SceneUpdate from a door/observation sample; false (and `error`) for bytes
// that are not a DoorObservation.
bool door_markers(const uint8_t* cdr, size_t size, std::string& out, std::string& error);

}  // namespace ajar::bridge::views

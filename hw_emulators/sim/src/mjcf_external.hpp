// A user's door model (world.proto ExternalDoor) taken as a whole MJCF file: its <asset> (meshes,
// textures, height fields; `file` paths made absolute, relative to that file and its compiler's
// meshdir / texturedir), its <default> classes (nested under the class kExternalClass, which the
// fixture's frame body takes as its childclass, so the file's defaults never reach the robot), its
// <contact> settings and its <worldbody> bodies (placed in frame D). A file of bodies only (no
// <worldbody>) is spliced as before. The file's angles must be in radians (the world compiles with
// angle="radian"; a <compiler angle="degree"> in it is refused).
#pragma once

#include <string>

namespace ajar::sim::detail {

inline constexpr const char* kExternalClass = "ajar_external";

struct ExternalMjcf {
  std::string assets;    // inner text of every <asset>
  std::string defaults;  // inner text of the top <default>
  std::string contact;   // inner text of every <contact>
  std::string bodies;    // inner text of <worldbody> (or of <mujoco> when it has none)
};

/// Reads and splits `path` (as named by `world_path`'s external.mjcf); throws WorldError.
ExternalMjcf read_external_mjcf(const std::string& path, const std::string& world_path);

}  // namespace ajar::sim::detail

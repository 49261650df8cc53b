# components/camera: Kinect v1 driver (sensor-drivers issue 3; consumer: perception, issue 4).
#   ajar_camera_core  depth conversion, organised cloud, planar scan; no DDS (unit-tested)
#   ajar_camera       the node binary (see node/camera_node.hpp for topics and QoS)
add_library(ajar_camera_core STATIC
  src/depth_conversion.cpp
  src/camera_model.cpp
  src/point_cloud.cpp
  src/planar_scan.cpp)
target_include_directories(ajar_camera_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ajar_camera_core PUBLIC Eigen3::Eigen)

# The node: messages and settings (unit-tested without a participant), the two device sources,
# the node class. libfreenect (Debian libfreenect-dev) is linked always: the hardware source is
# chosen by the deployment's `source`, never at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FREENECT REQUIRED IMPORTED_TARGET libfreenect)
add_library(ajar_camera_node STATIC
  node/camera_settings.cpp
  node/camera_messages.cpp
  node/bus_source.cpp
  node/freenect_source.cpp
  node/camera_node.cpp)
target_include_directories(ajar_camera_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(ajar_camera_node PUBLIC ajar_camera_core ajar_runtime PRIVATE PkgConfig::FREENECT)
add_executable(ajar_camera node/main.cpp)
target_link_libraries(ajar_camera PRIVATE ajar_camera_node)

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

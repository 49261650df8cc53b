# components/perception: door, handle and handle-type detection (seed 001 IV, seed 002 III,
# seed 000 III). Core library without DDS (ajar_perception_core), a thin node, ajar_perception.
# PCL appears in two translation units only (src/pcl_*.cpp, behind pcl_backend.hpp): it is the
# slowest thing to compile here. No PCL visualisation / VTK.
find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree features sample_consensus segmentation)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)

add_library(ajar_perception_pcl STATIC src/pcl_plane.cpp src/pcl_descriptors.cpp)
target_include_directories(ajar_perception_pcl PUBLIC include)
target_include_directories(ajar_perception_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(ajar_perception_pcl PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(ajar_perception_pcl PUBLIC Eigen3::Eigen PRIVATE ${PCL_LIBRARIES})

add_library(ajar_perception_core STATIC
  src/frame.cpp
  src/door_geometry.cpp
  src/synthetic_scene.cpp
  src/handle_models.cpp
  src/scan.cpp
  src/door_line.cpp
  src/grid_clusters.cpp
  src/geometric_detector.cpp
  src/recognition_front_end.cpp
  src/recognition_detector.cpp
  src/colour_detector.cpp
  src/detector.cpp
  src/template_library.cpp
  src/kb_builder.cpp
  src/door_motion.cpp)
target_include_directories(ajar_perception_core PUBLIC include)
target_include_directories(ajar_perception_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ajar_perception_core
  PUBLIC ajar_config Eigen3::Eigen
  PRIVATE ajar_perception_pcl opencv_core opencv_imgproc)

# `ajar kb build` / `ajar kb info` (linked into build/bin/ajar by components/cli).
add_library(ajar_perception_cli STATIC cli/perception_cli.cpp)
target_link_libraries(ajar_perception_cli PUBLIC ajar_perception_core PRIVATE ajar_config CLI11::CLI11)

# The node (topics and QoS in node/perception_node.hpp) and build/bin/ajar_perception.
add_library(ajar_perception_node STATIC node/messages.cpp node/perception_node.cpp)
target_include_directories(ajar_perception_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(ajar_perception_node PUBLIC ajar_perception_core ajar_runtime ajar_msgs)
add_executable(ajar_perception node/main.cpp)
target_link_libraries(ajar_perception PRIVATE ajar_perception_node)

# unit tests of camera (core library, no DDS)
ajar_add_gtest(test_camera_core
  SOURCES test_depth_conversion.cpp test_camera_model.cpp test_point_cloud.cpp
          test_planar_scan.cpp test_rate_divider.cpp
  LIBS ajar_camera_core
  LABELS unit camera)
# the node's messages and parameters (generated types and protobuf, no participant)
ajar_add_gtest(test_camera_node_parts
  SOURCES test_camera_messages.cpp test_latest_worker.cpp
  LIBS ajar_camera_node
  LABELS unit camera)

# unit tests of camera (core library, no DDS)
ajar_add_gtest(test_camera_core
  SOURCES depth_conversion_test.cpp camera_model_test.cpp point_cloud_test.cpp
          planar_scan_test.cpp rate_divider_test.cpp
  LIBS ajar_camera_core
  LABELS unit camera)
# the node's messages and parameters (generated types and protobuf, no participant)
ajar_add_gtest(test_camera_node_parts
  SOURCES camera_messages_test.cpp latest_worker_test.cpp
  LIBS ajar_camera_node
  LABELS unit camera)

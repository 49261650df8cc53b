# unit tests of perception (synthetic Kinect v1 scenes, no DDS)
foreach(t geometric colour recognition bad_frames scene kb door_line leaf_angle)
  ajar_add_gtest(test_perception_${t} SOURCES perception_${t}_test.cpp
    LIBS ajar_perception_core ajar_config LABELS perception unit)
endforeach()
target_link_libraries(test_perception_kb PRIVATE ajar_perception_cli CLI11::CLI11)
ajar_add_gtest(test_perception_messages SOURCES perception_messages_test.cpp
  LIBS ajar_perception_node LABELS perception unit)

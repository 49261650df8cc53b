# unit tests of perception (synthetic Kinect v1 scenes, no DDS)
foreach(t geometric colour recognition bad_frames)
  ajar_add_gtest(test_perception_${t} SOURCES test_perception_${t}.cpp
    LIBS ajar_perception_core ajar_config LABELS perception unit)
endforeach()

# components/ft_sensor: wrist F/T driver (issue 3; seed 000 section V).
#   ajar_ft_sensor_core  filters, saturation, bias, gravity compensation, world frame; no DDS
#   ajar_ft_sensor_node  the node binding the core to hw/ft/raw, arm/gripper_pose, ft/*
#   ajar_ft_sensor       binary build/bin/ajar_ft_sensor --deployment FILE --component NAME
add_library(ajar_ft_sensor_core STATIC
  src/filters.cpp
  src/gravity.cpp
  src/processor.cpp
  src/config.cpp)
target_include_directories(ajar_ft_sensor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ajar_ft_sensor_core PUBLIC ajar_config Eigen3::Eigen)

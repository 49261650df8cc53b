# components/ft_sensor: wrist F/T driver (issue 3; seed 000 section V).
#   ajar_ft_sensor_core  filters, saturation, bias, gravity compensation, world frame, parameters,
#                        hardware device interface and the Net F/T backend (UDP); no DDS
#   ajar_ft_sensor_node  FtSensorNode binding the core to hw/ft/raw, arm/gripper_pose, ft/*
#   ajar_ft_sensor       binary build/bin/ajar_ft_sensor --deployment FILE --component NAME
#   ajar_netft_rdt       ATI Net F/T RDT bytes (no sockets, no DDS); also linked by hw_emulators/netft
# Folders: src/ and include/ the core, node/ the node and its main.cpp.
add_library(ajar_netft_rdt STATIC src/netft_rdt.cpp)
target_include_directories(ajar_netft_rdt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(ajar_ft_sensor_core STATIC
  src/filters.cpp
  src/gravity.cpp
  src/processor.cpp
  src/config.cpp
  src/device.cpp
  src/netft_device.cpp)
target_include_directories(ajar_ft_sensor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ajar_ft_sensor_core PUBLIC ajar_config Eigen3::Eigen ajar_netft_rdt)

add_library(ajar_ft_sensor_node STATIC node/ft_sensor_node.cpp node/device_report.cpp)
target_include_directories(ajar_ft_sensor_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(ajar_ft_sensor_node PUBLIC ajar_ft_sensor_core ajar_runtime ajar_msgs)
add_executable(ajar_ft_sensor node/main.cpp)
target_link_libraries(ajar_ft_sensor PRIVATE ajar_ft_sensor_node)

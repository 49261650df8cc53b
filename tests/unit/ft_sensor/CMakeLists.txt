# Unit tests of ajar_ft_sensor_core (issue 3, seed 000 section V): fixed inputs, hand-computed values.
if(NOT TARGET ajar_ft_sensor_core)  # AJAR_PARTS left the component out
  return()
endif()
ajar_add_gtest(test_ft_sensor_core
  SOURCES
    ft_filters_test.cpp
    ft_gravity_test.cpp
    ft_processor_test.cpp
    ft_config_test.cpp
  LIBS ajar_ft_sensor_core
  LABELS unit ft_sensor)
# The ATI Net F/T backend (issue 17): RDT bytes, and the driver against the emulated box on
# loopback (hw_emulators/netft; no DDS).
ajar_add_gtest(test_netft_rdt SOURCES netft_rdt_test.cpp LIBS ajar_netft_rdt LABELS unit ft_sensor)
if(TARGET ajar_netft_box)
  ajar_add_gtest(test_netft_loopback SOURCES netft_loopback_test.cpp LIBS ajar_ft_sensor_core ajar_netft_box
    LABELS unit ft_sensor)
endif()

# unit tests of the semantic monitor core (no DDS), scripted inputs.
ajar_add_gtest(monitor_core_test
  SOURCES monitor_core_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_settings_test
  SOURCES monitor_settings_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
# One test per detector (components/monitor/include/ajar/monitor/detectors/).
ajar_add_gtest(monitor_slip_detector_test
  SOURCES slip_detector_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_wrong_direction_detector_test
  SOURCES wrong_direction_detector_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_blocked_detector_test
  SOURCES blocked_detector_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_locked_detector_test
  SOURCES locked_detector_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_sensor_watchdog_test
  SOURCES sensor_watchdog_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_component_watchdog_test
  SOURCES component_watchdog_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_verdict_detector_test
  SOURCES verdict_detector_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
# The composition: what Monitor keeps across detectors.
ajar_add_gtest(monitor_compose_test
  SOURCES monitor_compose_test.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)

# unit tests of the semantic monitor core (no DDS), scripted inputs.
ajar_add_gtest(monitor_core_test
  SOURCES test_monitor_core.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_settings_test
  SOURCES test_monitor_settings.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
# One test per detector (components/monitor/include/ajar/monitor/detectors/).
ajar_add_gtest(monitor_slip_detector_test
  SOURCES test_slip_detector.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_wrong_direction_detector_test
  SOURCES test_wrong_direction_detector.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_blocked_detector_test
  SOURCES test_blocked_detector.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_locked_detector_test
  SOURCES test_locked_detector.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_sensor_watchdog_test
  SOURCES test_sensor_watchdog.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_component_watchdog_test
  SOURCES test_component_watchdog.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
ajar_add_gtest(monitor_verdict_detector_test
  SOURCES test_verdict_detector.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)
# The composition: what Monitor keeps across detectors.
ajar_add_gtest(monitor_compose_test
  SOURCES test_monitor_compose.cpp
  LIBS ajar_monitor_core
  LABELS unit monitor)

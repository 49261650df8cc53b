# Unit tests of ajar_ft_sensor_core (issue 3, seed 000 section V): fixed inputs, hand-computed values.
ajar_add_gtest(test_ft_sensor_core
  SOURCES
    test_ft_filters.cpp
    test_ft_gravity.cpp
    test_ft_processor.cpp
    test_ft_config.cpp
  LIBS ajar_ft_sensor_core
  LABELS unit ft_sensor)

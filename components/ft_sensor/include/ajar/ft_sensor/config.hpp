// ajar.config.FtSensorParameters (idl/config/ft_sensor.proto) -> FtConfig, with the defaults of
// issue 3 applied to fields left at 0 / empty and every value checked. Bad values throw
// std::invalid_argument naming the field, the value and what is expected.
#pragma once

#include "ajar/ft_sensor/processor.hpp"
#include "config/ft_sensor.pb.h"

namespace ajar::ft_sensor {

inline constexpr std::size_t kDefaultMedianWindow = 7;    // seed 000
inline constexpr std::size_t kDefaultAverageWindow = 25;  // seed 000
inline constexpr std::size_t kMaxWindow = 10000;          // 10 s at 1 kHz: beyond is a typo

FtConfig ft_config_from_parameters(const ajar::config::FtSensorParameters& params);

}  // namespace ajar::ft_sensor

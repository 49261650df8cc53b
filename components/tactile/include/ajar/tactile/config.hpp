// ajar.config.TactileParameters (idl/config/tactile.proto) -> TactileConfig, with the defaults of
// issue 3 applied to fields left at 0 and every value checked. Bad values throw
// std::invalid_argument naming the field, the value and what is expected.
#pragma once

#include "ajar/tactile/features.hpp"
#include "config/tactile.pb.h"

namespace ajar::tactile {

inline constexpr double kDefaultGainKpaPerCount = 250.0 / 4095.0;
inline constexpr unsigned kDefaultSaturationCounts = 4095;
inline constexpr double kDefaultPitchMm = 3.8;
inline constexpr double kDefaultContactThresholdN = 0.2;
inline constexpr double kDefaultCellThresholdKpa = 1.0;
inline constexpr double kDefaultRateHz = 100.0;

TactileConfig tactile_config_from_parameters(const ajar::config::TactileParameters& params);

}  // namespace ajar::tactile

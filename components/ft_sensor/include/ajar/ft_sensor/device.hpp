// Hardware backend of the F/T driver, used when the deployment says `source: SOURCE_HARDWARE`
// (with SOURCE_BUS the raw samples come over DDS on hw/ft/raw instead). A real backend, e.g. an
// ATI Net F/T over UDP or a SCHUNK FTC over CAN, implements WrenchDevice and is returned by
// make_wrench_device(). This build has none: the device it returns fails open() with a message
// saying so and what to do, so a deployment asking for hardware stops with that message, never
// a crash.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ajar/ft_sensor/filters.hpp"
#include "config/ft_sensor.pb.h"

namespace ajar::ft_sensor {

struct WrenchReading {
  Vector6 wrench_S{};  // RawWrench units and frame: [N], [N m] in S, uncompensated
  std::uint32_t sequence_number = 0;
};

class WrenchDevice {
 public:
  virtual ~WrenchDevice() = default;
  virtual std::string name() const = 0;
  // false and `error` (what failed, which device, what to do) when the device cannot be used.
  virtual bool open(std::string& error) = 0;
  // One sample; blocks at most one device period. false and `error` on a read failure.
  virtual bool read(WrenchReading& out, std::string& error) = 0;
};

std::unique_ptr<WrenchDevice> make_wrench_device(const ajar::config::FtSensorParameters& params);

}  // namespace ajar::ft_sensor

// Hardware backend of the tactile driver, used when the deployment says `source: SOURCE_HARDWARE`
// (with SOURCE_BUS the raw samples come over DDS on hw/tactile/raw instead). A real backend, e.g.
// Weiss DSA 9335 modules behind their controller, implements TactileDevice and is returned by
// make_tactile_device(). This build has none: the device it returns fails open() with a message
// saying so and what to do, so a deployment asking for hardware stops with that message, never
// a crash.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "ajar/tactile/layout.hpp"
#include "config/tactile.pb.h"

namespace ajar::tactile {

struct TactileReading {
  std::array<std::uint16_t, kCells> counts{};  // TactileRaw layout and units (12-bit counts)
  std::uint32_t sequence_number = 0;
};

class TactileDevice {
 public:
  virtual ~TactileDevice() = default;
  virtual std::string name() const = 0;
  // false and `error` (what failed, which device, what to do) when the device cannot be used.
  virtual bool open(std::string& error) = 0;
  // One frame; blocks at most one device period. false and `error` on a read failure.
  virtual bool read(TactileReading& out, std::string& error) = 0;
};

std::unique_ptr<TactileDevice> make_tactile_device(const ajar::config::TactileParameters& params);

}  // namespace ajar::tactile

#include "ajar/tactile/device.hpp"

namespace ajar::tactile {

namespace {

// Stands in for a driver this build does not have.
class NoTactileDevice final : public TactileDevice {
 public:
  explicit NoTactileDevice(std::string device) : device_(std::move(device)) {}
  std::string name() const override { return "none"; }
  bool open(std::string& error) override {
    error = "tactile hardware source: no tactile device driver is configured in this build" +
            std::string(device_.empty() ? " and no hardware_device is set"
                                        : ", so device '" + device_ + "' was not opened") +
            ". To run without the device, set `source: SOURCE_BUS` for this component and start the "
            "emulated world (ajar_sim) or a bridge that publishes device/TactileRaw on hw/tactile/raw; "
            "to use a real pad, implement ajar::tactile::TactileDevice (components/tactile/src/device.cpp).";
    return false;
  }
  bool read(TactileReading&, std::string& error) override {
    error = "tactile hardware source: no device open";
    return false;
  }

 private:
  std::string device_;
};

}  // namespace

std::unique_ptr<TactileDevice> make_tactile_device(const ajar::config::TactileParameters& params) {
  return std::make_unique<NoTactileDevice>(params.hardware_device());
}

}  // namespace ajar::tactile

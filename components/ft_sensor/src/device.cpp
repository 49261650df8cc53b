#include "ajar/ft_sensor/device.hpp"

namespace ajar::ft_sensor {

namespace {

// Stands in for a driver this build does not have.
class NoWrenchDevice final : public WrenchDevice {
 public:
  explicit NoWrenchDevice(std::string device) : device_(std::move(device)) {}
  std::string name() const override { return "none"; }
  bool open(std::string& error) override {
    error = "F/T hardware source: no force-torque device driver is configured in this build" +
            std::string(device_.empty() ? " and no hardware_device is set"
                                        : ", so device '" + device_ + "' was not found") +
            ". To run without the sensor, set `source: SOURCE_BUS` for this component and start the "
            "emulated world (ajar_sim) or a bridge that publishes device/RawWrench on hw/ft/raw; "
            "to use a real sensor, implement ajar::ft_sensor::WrenchDevice "
            "(components/ft_sensor/src/device.cpp).";
    return false;
  }
  bool read(WrenchReading&, std::string& error) override {
    error = "F/T hardware source: no device open";
    return false;
  }

 private:
  std::string device_;
};

}  // namespace

std::unique_ptr<WrenchDevice> make_wrench_device(const ajar::config::FtSensorParameters& params) {
  return std::make_unique<NoWrenchDevice>(params.hardware_device());
}

}  // namespace ajar::ft_sensor

// Synthetic device emulators: raw device samples of a door or drawer opening, a slip and a locked
// door, written straight into an MCAP trace as the recorder would have stored them (same
// channels, schemas, metadata and QoS). They stand in for the MuJoCo world (hw_emulators/sim)
// until it records the shipped traces, and feed the trace benchmark and interoperability tests.
//
// Topics (sample types in idl/msg/device): /hw/ft/raw RawWrench 1 kHz (sensor frame S: z along
// the tool, bias + gripper weight + contact force + noise), /hw/tactile/raw TactileRaw 100 Hz
// (12-bit counts, an elliptical blob per pad while grasping), /hw/arm/state ArmState 1 kHz
// (7 joints following a smooth pull), /hw/kinect/frame KinectFrame at `kinect_hz` (640x480 depth
// in mm of a door plane with a handle, RGB). Times: sim time from 1 s, log_time = publish_time.
#pragma once

#include <cstdint>
#include <string>

#include "ajar/trace/mcap_records.hpp"

namespace ajar::trace {

enum class Scenario { kDoor, kDrawer, kSlip, kLocked };
const char* scenario_name(Scenario s);
Scenario scenario_from_name(const std::string& name);  // throws std::invalid_argument

struct SynthOptions {
  Scenario scenario = Scenario::kDoor;
  double duration_s = 6;
  double kinect_hz = 2;  // 0 = no Kinect frames
  Compression compression = Compression::kZstd;
  uint32_t seed = 1;
};

struct SynthStats {
  uint64_t messages = 0;
  uint64_t payload_bytes = 0;
  uint64_t file_bytes = 0;
};

SynthStats write_synthetic_trace(const std::string& path, const SynthOptions& options);

}  // namespace ajar::trace

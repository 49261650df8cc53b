// The tactile driver node: binds TactileProcessor (features.hpp) to the bus.
//
// Device side (deployment `source`):
//   SOURCE_BUS / SOURCE_REPLAY
//     in  hw/tactile/raw    device::msg::TactileRaw, 12-bit counts, device rate (>= 100 Hz), QoS "sensor"
//   SOURCE_HARDWARE
//     TactileDevice (device.hpp) polled at rate_hz; this build has no backend, so the node stops
//     at start with the device's message (exit 1).
//   in  hw/gripper/state    device::msg::GripperState, width [m] = finger distance h, QoS "sensor"
// Outputs, one per raw frame, stamped with the raw frame's stamp (the device clock: sim time in
// emulation; the node's Clock when a frame carries no stamp), frame_id "tactile", QoS "sensor":
//   out tactile/frame       ajar::msg::TactileFrame: kPa per cell, saturation flags
//   out tactile/features    ajar::msg::TactileFeatures: moments in N (seed 000 eq. 1-11)
// Topic names and QoS profiles are the defaults; the deployment may remap either.
// Nonsense and floods from the device (README "Faults"), source bus or replay, frames that carry
// a stamp (ajar/runtime/stream_guard.hpp): a frame with a count past the 12-bit range (> 4095: a
// broken bus, no DSA module sends it), stamped before the previous frame by up to 1 s (out of
// order, a clock stepping back), or coming faster than the device rate (rate_hz, default 100 Hz,
// the world's and the shipped traces' rate: of a 10x flood at most 4/3 of it is taken) is dropped: nothing
// is published for it, the last outputs stand, it is counted and logged (the first of each kind,
// then every 1000th, with the cell or the stamps). A stamp further back is a source that started
// again (a looped trace): taken, logged. The IDL's fixed array (counts[112]) leaves no size to get
// wrong: a short payload does not decode. The tactile outputs carry no status field, so the
// count is in the log only.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>

#include "ajar/runtime/node.hpp"
#include "ajar/runtime/sample_hold.hpp"
#include "ajar/runtime/stream_guard.hpp"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TactileFramePubSubTypes.h"
#include "ajar/tactile/device.hpp"
#include "ajar/tactile/features.hpp"
#include "device/GripperStatePubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"

namespace ajar::tactile {

class TactileNode final : public runtime::Node {
 public:
  explicit TactileNode(runtime::NodeContext& ctx);

 private:
  void on_raw(const builtin_interfaces::msg::Time& stamp, std::uint32_t sequence_number,
              const std::array<std::uint16_t, kCells>& counts);

  TactileProcessor processor_;
  std::mutex mutex_;  // raw frames from the DDS listener or the hardware loop, one at a time
  CalibratedFrame frame_;
  Features features_;
  ajar::msg::TactileFrame frame_msg_;
  ajar::msg::TactileFeatures features_msg_;
  // hw/gripper/state widths by stamp [m]: a frame at t uses the width stamped before t, the same
  // in every lockstep run (ajar/runtime/sample_hold.hpp). Under mutex_.
  runtime::SampleHold<double> finger_distances_m_;
  std::atomic<bool> deadline_reported_{false};
  bool first_frame_logged_ = false;
  // Bus and replay frames with a stamp (device time); under mutex_.
  bool guard_frames_ = false;
  runtime::StreamGuard stream_guard_;
  std::uint64_t out_of_range_frames_ = 0;
  bool accept(const builtin_interfaces::msg::Time& stamp, std::uint32_t sequence_number,
              const std::array<std::uint16_t, kCells>& counts);

  std::shared_ptr<runtime::Writer<ajar::msg::TactileFramePubSubType>> frame_writer_;
  std::shared_ptr<runtime::Writer<ajar::msg::TactileFeaturesPubSubType>> features_writer_;
  std::shared_ptr<runtime::Reader<device::msg::TactileRawPubSubType>> raw_reader_;
  std::shared_ptr<runtime::Reader<device::msg::GripperStatePubSubType>> gripper_reader_;
  std::unique_ptr<TactileDevice> device_;
};

}  // namespace ajar::tactile

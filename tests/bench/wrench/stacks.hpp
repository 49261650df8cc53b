// The three middleware stacks bench_wrench_latency compares on the 1 kHz ft/wrench path, behind
// one small interface so the measuring code (bench_wrench_latency.cpp) is the same for all:
//   ajar     components/runtime (Participant, typed Writer/Reader) with the project's QoS for
//            ft/wrench: deployments/qos/ajar_qos.xml "sensor_1khz" (best effort, volatile, keep
//            last 20, deadline 50 ms), as components/ft_sensor/node/ft_sensor_node.hpp states it
//   fastdds  raw Fast DDS 2.9.1 DDS API, same type (fastddsgen geometry_msgs::msg::WrenchStamped)
//            and the same XML profile, a DataReaderListener that take_next_sample()s into a sample
//            of its own: what an application without ajar would write
//   cyclone  Cyclone DDS 0.10 (Debian's cyclonedds-dev) writer to Cyclone reader, the same IDL type
//            (tests/integration/cyclone/ros2_wrench_stamped.idl, ROS 2 names) and the same QoS set
//            in code, a data-available listener that takes loans
// Transports:
//   udp      UDPv4 only (ajar's production participant "ajar_participant"); Cyclone's default
//            (UDP on the host's interface, looped back by the kernel)
//   shm      Fast DDS's shared-memory transport only (tests/bench/bench_wrench_qos.xml). Data
//            sharing does not apply: WrenchStamped has a string (frame_id), so it is not bounded.
//            Cyclone: not applicable (its iceoryx path takes only fixed-size types, and needs a
//            RouDi daemon), so there is no cyclone/shm path.
//   pipe     the floor (floor_stack.cpp): no middleware, a named pipe and a blocked reader thread
//            in the other process, the least a sample that crosses processes costs here
// Sample: header.stamp = the writer's CLOCK_MONOTONIC time just before write() (system-wide, so
// the reader process subtracts it from its own monotonic time), header.frame_id "ft_sensor",
// wrench.torque.z = the sequence number (exact in a double), the other fields plausible forces.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace ajar::bench::wrench {

enum class Stack { kAjar, kFastDds, kCyclone, kFloor };
enum class Transport { kUdp, kShm, kPipe };

std::int64_t monotonic_ns();

/// Where a reader puts what it received; called on the middleware's listener thread, one sample
/// at a time, with the reader's monotonic time taken as soon as the sample was in hand.
class Sink {
 public:
  virtual ~Sink() = default;
  virtual void on_sample(std::uint32_t sequence, std::int64_t stamp_ns, std::int64_t received_ns) = 0;
};

class Writer {
 public:
  virtual ~Writer() = default;
  /// Blocks until a reader is matched, at most timeout_s. False on timeout.
  virtual bool wait_matched(double timeout_s) = 0;
  /// Stamps the sample with monotonic_ns() and writes it. False when the middleware refused.
  virtual bool write(std::uint32_t sequence) = 0;
};

class Reader {
 public:
  virtual ~Reader() = default;
  virtual bool wait_matched(double timeout_s) = 0;
};

/// The topic every path uses ("rt/" prefixed on the wire, as ajar's topics).
inline constexpr char kTopic[] = "bench/ft/wrench";

/// Fast DDS-based stacks (ajar, raw). qos_dir: the source root (deployments/qos/ajar_qos.xml and
/// tests/bench/bench_wrench_qos.xml are read from there). Throws std::runtime_error on failure.
/// endpoint_profile: "sensor_1khz" (ajar_qos.xml, every path's) or a probe's from bench_wrench_qos.xml.
std::unique_ptr<Writer> make_fastdds_writer(Stack s, Transport t, int domain, const std::string& source_root,
                                            const std::string& endpoint_profile);
std::unique_ptr<Reader> make_fastdds_reader(Stack s, Transport t, int domain, const std::string& source_root,
                                            const std::string& endpoint_profile, Sink& sink);
/// Cyclone DDS (udp only). Throws std::runtime_error on failure.
std::unique_ptr<Writer> make_cyclone_writer(int domain);
std::unique_ptr<Reader> make_cyclone_reader(int domain, Sink& sink);
/// The floor: a FIFO in /tmp named after `domain`. Throws std::runtime_error on failure.
std::unique_ptr<Writer> make_floor_writer(int domain);
std::unique_ptr<Reader> make_floor_reader(int domain, Sink& sink);

}  // namespace ajar::bench::wrench

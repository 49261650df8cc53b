// What a component's DDS endpoints have done, as lockstep emulation needs it (no DDS here):
// per writer the samples written and, per matched reader, how many it had written before that
// reader matched; per reader, per matched writer, the last sequence number taken. The world
// (ajar::sim::LockstepBarrier) steps only when every reader has taken every sample written to it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ajar::runtime {

/// A DDS endpoint's GUID: 12 bytes of participant prefix, 4 of entity id.
using Guid = std::array<uint8_t, 16>;

/// WriterProgress::ownership_strength of a writer with SHARED ownership (every reader takes its samples).
constexpr uint32_t kSharedOwnership = std::numeric_limits<uint32_t>::max();

struct WriterProgress {
  std::string topic;
  Guid guid{};
  uint64_t written = 0;  // = the RTPS sequence number of the last sample
  std::vector<std::pair<Guid, uint64_t>> matched_readers;  // reader, samples written before it matched
  // EXCLUSIVE ownership: its strength (readers take only the strongest writer's samples);
  // kSharedOwnership for a SHARED writer.
  uint32_t ownership_strength = kSharedOwnership;
};

struct ReaderProgress {
  std::string topic;
  Guid guid{};
  std::vector<std::pair<Guid, uint64_t>> matched_writers;  // writer, last sequence number taken (0 none)
};

struct EndpointsProgress {
  std::vector<WriterProgress> writers;
  std::vector<ReaderProgress> readers;
};

constexpr int64_t kNoWake = std::numeric_limits<int64_t>::max();

/// One component's report (ajar::msg::LockstepReport without DDS).
struct ComponentProgress {
  std::string component;
  bool active = false;
  int64_t next_wake_ns = kNoWake;  // sim time [ns] of its next periodic step or timer
  uint32_t busy = 0;               // jobs on its worker threads
  EndpointsProgress endpoints;
};

bool operator==(const WriterProgress& a, const WriterProgress& b);
bool operator==(const ReaderProgress& a, const ReaderProgress& b);
bool operator==(const ComponentProgress& a, const ComponentProgress& b);
inline bool operator!=(const ComponentProgress& a, const ComponentProgress& b) { return !(a == b); }

}  // namespace ajar::runtime

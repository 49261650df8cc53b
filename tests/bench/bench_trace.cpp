// build/bin/bench_trace [--seconds S] [--dir DIR] [--verify-crc] [--data-sharing]
//   [--compression none|lz4|zstd]: trace record and replay throughput.
// A trace of S seconds (default 60) with every device topic (hw/ft/raw and hw/arm/state at 1 kHz,
// hw/tactile/raw at 100 Hz, hw/kinect/frame 640x480 depth+RGB at 30 Hz: 2.8 GB of samples for
// 60 s) is written with each compression (record: MB/s and msg/s through McapWriter, payloads
// prepared beforehand, as a recorder receives them), then replayed with `--rate 0` through the
// Player onto DDS (domain kBenchTrace, tests/support/domains.hpp) with a reader on every topic (replay: wall time, MB/s, msg/s).
// Target (issue 5): the 60 s trace replays at --rate 0 in under 3 s. Files go to /dev/shm by
// default so the disk is not what is measured.
#include <unistd.h>

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "../support/domains.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "ajar/trace/player.hpp"
#include "ajar/trace/qos_yaml.hpp"
#include "ajar/trace/raw_type.hpp"
#include "ajar/trace/schemas.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/KinectFramePubSubTypes.h"
#include "device/RawWrenchPubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using namespace ajar::trace;
using Clock = std::chrono::steady_clock;

namespace {

struct Topic {
  std::string name;
  double hz;
  std::vector<std::vector<uint8_t>> samples;  // cycled through
  uint16_t channel = 0;
  std::string dds_type;
  std::string schema;
};

template <class PubSubT, class Fill>
Topic make_topic(const std::string& name, double hz, int variants, Fill fill) {
  Topic t;
  t.name = name;
  t.hz = hz;
  PubSubT type;
  t.dds_type = type.getName();
  t.schema = find_known_schema(t.dds_type)->idl_name;
  auto sample = std::make_unique<typename PubSubT::type>();
  for (int v = 0; v < variants; ++v) {
    fill(*sample, v);
    eprosima::fastrtps::rtps::SerializedPayload_t p(type.m_typeSize + 4);
    type.serialize(sample.get(), &p);
    while (p.length % 4) p.data[p.length++] = 0;  // as received from the wire
    t.samples.emplace_back(p.data, p.data + p.length);
  }
  return t;
}

std::vector<Topic> device_topics() {
  std::vector<Topic> topics;
  topics.push_back(make_topic<device::msg::RawWrenchPubSubType>("/hw/ft/raw", 1000, 64, [](auto& s, int v) {
    for (int i = 0; i < 3; ++i) { s.force_S()[i] = 1.0 + v * 0.01 * i; s.torque_S()[i] = 0.01 * v; }
  }));
  topics.push_back(make_topic<device::msg::ArmStatePubSubType>("/hw/arm/state", 1000, 64, [](auto& s, int v) {
    for (int j = 0; j < 7; ++j) { s.q()[j] = 0.1 * j + 1e-3 * v; s.qdot()[j] = 0.01 * v; s.tau()[j] = j + 0.1 * v; }
  }));
  topics.push_back(make_topic<device::msg::TactileRawPubSubType>("/hw/tactile/raw", 100, 16, [](auto& s, int v) {
    for (size_t i = 0; i < s.counts().size(); ++i) s.counts()[i] = static_cast<uint16_t>((i * 37 + v * 11) % 4096);
  }));
  topics.push_back(make_topic<device::msg::KinectFramePubSubType>("/hw/kinect/frame", 30, 4, [](auto& s, int v) {
    for (size_t i = 0; i < s.depth().size(); ++i) s.depth()[i] = static_cast<uint16_t>(1500 + (i % 640) / 4 + v * 3 + (i * 2654435761u >> 29));
    for (size_t i = 0; i < s.rgb().size(); ++i) s.rgb()[i] = static_cast<uint8_t>((i / 3 % 640) / 3 + v + (i % 3) * 40);
  }));
  return topics;
}

// The readers model zero-copy consumers (a camera driver takes loaned frames): deserialize only
// notes the size, so the figures are the player's and the transport's, not a consumer's memcpy.
struct CountingType : RawPayloadType {
  using RawPayloadType::RawPayloadType;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto* s = static_cast<RawSample*>(data);
    s->data = nullptr;
    s->size = payload->length;
    return true;
  }
};

struct Counter : fdds::DataReaderListener {
  void on_data_available(fdds::DataReader* r) override {
    RawSample& s = sample;
    fdds::SampleInfo info;
    while (r->take_next_sample(&s, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) { ++messages; bytes += s.size; }
    }
  }
  std::atomic<uint64_t> messages{0};
  std::atomic<uint64_t> bytes{0};
  RawSample sample;
};

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 60;
  bool verify_crc = false;
  bool data_sharing = false;
  std::string only;  // --compression none|lz4|zstd: that one only
  std::string dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path().string();
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--dir") && i + 1 < argc) dir = argv[++i];
    else if (!std::strcmp(argv[i], "--verify-crc")) verify_crc = true;
    else if (!std::strcmp(argv[i], "--data-sharing")) data_sharing = true;
    else if (!std::strcmp(argv[i], "--compression") && i + 1 < argc) only = argv[++i];
  }
  auto topics = device_topics();
  std::printf("trace of %.0f s: /hw/ft/raw 1 kHz, /hw/arm/state 1 kHz, /hw/tactile/raw 100 Hz, /hw/kinect/frame 30 Hz (%zu bytes each)\n",
              seconds, topics[3].samples[0].size());
  std::printf("%-6s %10s %10s %12s %10s | %8s %10s %12s %9s\n", "comp", "file MB", "rec MB/s", "rec msg/s", "ratio",
              "play s", "play MB/s", "play msg/s", "received");
  for (Compression c : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    if (!only.empty() && only != (c == Compression::kNone ? "none" : compression_name(c))) continue;
    const std::string path = dir + "/ajar_bench_trace_" + std::to_string(::getpid()) + ".mcap";
    // Record: the writer path from received bytes to disk.
    WriterOptions wo;
    wo.compression = c;
    uint64_t messages = 0;
    uint64_t bytes = 0;
    auto t0 = Clock::now();
    const double cpu0 = cpu_seconds();
    uint64_t file_bytes = 0;
    {
      McapWriter w(path, wo);
      for (Topic& t : topics) {
        OfferedQos q;
        q.reliable = t.name == "/hw/arm/state";
        // --data-sharing: frames as the camera driver's camera_frame profile offers them (best
        // effort: at --rate 0 the writer's 4-deep pool then overwrites frames a reader has not
        // taken yet); default: delivered within the process, every frame arrives.
        q.data_sharing = data_sharing && t.name == "/hw/kinect/frame";
        t.channel = w.add_channel(t.name, "cdr", w.add_schema(t.schema, "omgidl", find_known_schema(t.dds_type)->idl),
                                  {{"offered_qos_profiles", qos_to_yaml({q})}, {"dds_type", t.dds_type}, {"dds_topic", "rt" + t.name}});
      }
      const uint64_t steps = static_cast<uint64_t>(seconds * 1000);
      for (uint64_t k = 0; k < steps; ++k) {  // a 1 ms tick, each topic at its rate
        const uint64_t ns = 1000000000ull + k * 1000000ull;
        for (Topic& t : topics) {
          const uint64_t every = static_cast<uint64_t>(1000 / t.hz);
          if (k % every) continue;
          const auto& s = t.samples[(k / every) % t.samples.size()];
          w.write(t.channel, static_cast<uint32_t>(k / every), ns, ns, s.data(), s.size());
          ++messages;
          bytes += s.size();
        }
      }
      w.close();
      file_bytes = w.stats().file_bytes;
    }
    const double rec_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const double rec_cpu = cpu_seconds() - cpu0;
    double play_cpu = 0;
    PlayStats ps;

    // Replay at --rate 0 onto DDS with a reader of every topic.
    double play_s = 0;
    uint64_t played = 0;
    uint64_t received = 0;
    {
      ReaderOptions ro;
      ro.verify_crc = verify_crc;  // replay skips CRCs unless asked (ajar play --verify-crc)
      McapReader trace(path, ro);
      ajar::runtime::ParticipantOptions po;
      po.domain_id = ajar::test::domain::kBenchTrace;
      po.name = "bench_trace";
      ajar::runtime::Participant participant(po);
      PlayOptions opts;
      opts.rate = 0;
      Player player(participant, trace, opts);
      po.name = "bench_trace_readers";
      ajar::runtime::Participant readers_participant(po);  // readers on a participant of their own
      std::vector<std::unique_ptr<Counter>> counters;
      std::vector<fdds::DataReader*> readers;
      for (const Topic& t : topics) {
        auto counter = std::make_unique<Counter>();
        const bool frame = t.name == "/hw/kinect/frame";
        fdds::TypeSupport support(new CountingType(t.dds_type, frame ? static_cast<uint32_t>(t.samples[0].size()) : 0));
        support.register_type(readers_participant.raw());
        fdds::DataReaderQos rq = readers_participant.subscriber()->get_default_datareader_qos();
        rq.reliability().kind = t.name == "/hw/arm/state" ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
        rq.history().depth = frame ? 4 : 100;
        if (frame && data_sharing) rq.data_sharing().automatic(); else rq.data_sharing().off();
        readers.push_back(readers_participant.subscriber()->create_datareader(
            readers_participant.topic("rt" + t.name, t.dds_type), rq, counter.get()));
        counters.push_back(std::move(counter));
      }
      player.wait_for_readers(std::chrono::seconds(10));
      std::atomic<bool> stop{false};
      const double c0 = cpu_seconds();
      PlayStats s = player.run(stop);
      play_cpu = cpu_seconds() - c0;
      play_s = s.seconds;
      ps = s;
      played = s.messages;
      for (auto* r : readers) readers_participant.subscriber()->delete_datareader(r);
      std::string lost;
      for (size_t i = 0; i < counters.size(); ++i) {
        received += counters[i]->messages;
        const uint64_t sent = s.messages_per_topic.count(topics[i].name) ? s.messages_per_topic.at(topics[i].name) : 0;
        if (counters[i]->messages < sent) lost += " " + topics[i].name + " " + std::to_string(sent - counters[i]->messages);
      }
      if (!lost.empty()) std::printf("       best-effort samples not taken by the readers:%s\n", lost.c_str());
    }
    std::filesystem::remove(path);
    std::printf("%-6s %10.1f %10.0f %12.0f %9.1f%% | %8.2f %10.0f %12.0f %8.1f%%\n",
                c == Compression::kNone ? "none" : compression_name(c), file_bytes / 1e6, bytes / 1e6 / rec_s, messages / rec_s,
                100.0 * file_bytes / bytes, play_s, bytes / 1e6 / play_s, played / play_s, 100.0 * received / played);
    std::printf("       record: %.2f s wall, %.2f s CPU | replay: %.2f s wall, %.2f s CPU (process, readers included), "
                "player thread %.2f s CPU = cursor %.2f s + write %.2f s\n",
                rec_s, rec_cpu, play_s, play_cpu, ps.cpu_seconds, ps.read_seconds, ps.write_seconds);
  }
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("target: %.0f s trace replayed at --rate 0 in under 3 s (CRC %s; load average %.2f %.2f %.2f)\n", seconds,
              verify_crc ? "verified" : "not verified", load[0], load[1], load[2]);
  return 0;
}

// build/bin/bench_trace [--seconds S] [--dir DIR]: trace record and replay throughput.
// A trace of S seconds (default 60) with every device topic (hw/ft/raw and hw/arm/state at 1 kHz,
// hw/tactile/raw at 100 Hz, hw/kinect/frame 640x480 depth+RGB at 30 Hz: 2.8 GB of samples for
// 60 s) is written with each compression (record: MB/s and msg/s through McapWriter, payloads
// prepared beforehand, as a recorder receives them), then replayed with `--rate 0` through the
// Player onto DDS (domain 33) with a reader on every topic (replay: wall time, MB/s, msg/s).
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
  Topic t{name, hz, {}};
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

struct Counter : fdds::DataReaderListener {
  void on_data_available(fdds::DataReader* r) override {
    RawSample& s = sample;
    fdds::SampleInfo info;
    while (r->take_next_sample(&s, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) { ++messages; bytes += s.owned.size(); }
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
  std::string dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path().string();
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--dir") && i + 1 < argc) dir = argv[++i];
  }
  auto topics = device_topics();
  std::printf("trace of %.0f s: /hw/ft/raw 1 kHz, /hw/arm/state 1 kHz, /hw/tactile/raw 100 Hz, /hw/kinect/frame 30 Hz (%zu bytes each)\n",
              seconds, topics[3].samples[0].size());
  std::printf("%-6s %10s %10s %12s %10s | %8s %10s %12s %9s\n", "comp", "file MB", "rec MB/s", "rec msg/s", "ratio",
              "play s", "play MB/s", "play msg/s", "received");
  for (Compression c : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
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

    // Replay at --rate 0 onto DDS with a reader of every topic.
    double play_s = 0;
    uint64_t played = 0;
    uint64_t received = 0;
    {
      McapReader trace(path);
      ajar::runtime::ParticipantOptions po;
      po.domain_id = 33;
      po.name = "bench_trace";
      ajar::runtime::Participant participant(po);
      PlayOptions opts;
      opts.rate = 0;
      Player player(participant, trace, opts);
      std::vector<std::unique_ptr<Counter>> counters;
      std::vector<fdds::DataReader*> readers;
      for (const Topic& t : topics) {
        auto counter = std::make_unique<Counter>();
        fdds::DataReaderQos rq = participant.subscriber()->get_default_datareader_qos();
        rq.reliability().kind = t.name == "/hw/arm/state" ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
        rq.history().depth = t.name == "/hw/kinect/frame" ? 4 : 100;
        readers.push_back(participant.subscriber()->create_datareader(participant.topic("rt" + t.name, t.dds_type), rq,
                                                                       counter.get()));
        counters.push_back(std::move(counter));
      }
      player.wait_for_readers(std::chrono::seconds(10));
      std::atomic<bool> stop{false};
      const double c0 = cpu_seconds();
      PlayStats s = player.run(stop);
      play_cpu = cpu_seconds() - c0;
      play_s = s.seconds;
      played = s.messages;
      for (auto* r : readers) participant.subscriber()->delete_datareader(r);
      for (const auto& cn : counters) received += cn->messages;
    }
    std::filesystem::remove(path);
    std::printf("%-6s %10.1f %10.0f %12.0f %9.1f%% | %8.2f %10.0f %12.0f %8.1f%%   (CPU s: record %.2f, play %.2f)\n",
                c == Compression::kNone ? "none" : compression_name(c), file_bytes / 1e6, bytes / 1e6 / rec_s, messages / rec_s,
                100.0 * file_bytes / bytes, play_s, bytes / 1e6 / play_s, played / play_s, 100.0 * received / played,
                rec_cpu, play_cpu);
  }
  std::printf("target: %.0f s trace replayed at --rate 0 in under 3 s\n", seconds);
  return 0;
}

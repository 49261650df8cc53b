#include "ajar/trace/player.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "ajar/trace/idl.hpp"
#include "ajar/trace/qos_yaml.hpp"
#include "ajar/trace/raw_reader.hpp"
#include "ajar/trace/schemas.hpp"
#include "ajar/trace/topic_names.hpp"

namespace ajar::trace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

namespace {

const char* kClockType = "rosgraph_msgs::msg::dds_::Clock_";

eprosima::fastrtps::Duration_t duration(double s) {
  if (s < 0) return eprosima::fastrtps::c_TimeInfinite;
  const auto sec = static_cast<int32_t>(s);
  return eprosima::fastrtps::Duration_t(sec, static_cast<uint32_t>((s - sec) * 1e9));
}

// Sleeps until `t` on the steady clock: coarse sleep, then a yield-spin for the last 300 us
// (timer slack makes a plain sleep wake up to ~100 us late). Returns false if stopped.
bool wait_until(Clock::time_point t, const std::atomic<bool>& stop) {
  const auto spin = std::chrono::microseconds(300);
  for (;;) {
    if (stop.load()) return false;
    auto now = Clock::now();
    if (now >= t) return true;
    if (t - now > spin) {
      std::this_thread::sleep_for(std::min<Clock::duration>(t - now - spin, std::chrono::milliseconds(50)));
    } else {
      std::this_thread::yield();
    }
  }
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace

bool try_realtime_priority(int priority) {
  sched_param sp{};
  sp.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
}

struct Player::Output : public dds::DataWriterListener {
  ~Output() override {
    if (writer && publisher) {
      writer->set_listener(nullptr);
      publisher->delete_datawriter(writer);
    }
  }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    matched = s.current_count < 0 ? 0 : static_cast<size_t>(s.current_count);
    cv.notify_all();
  }
  std::string topic;  // channel topic
  dds::DataWriter* writer = nullptr;
  dds::Publisher* publisher = nullptr;
  bool reliable = false;
  mutable std::mutex mutex;
  mutable std::condition_variable cv;
  size_t matched = 0;
  uint64_t written = 0;
};

Player::Player(runtime::Participant& participant, const McapReader& trace, PlayOptions options)
    : participant_(participant), trace_(trace), options_(std::move(options)) {
  std::set<std::string> topics;
  std::set<std::string> exclude;
  for (const auto& t : options_.topics) topics.insert(normalize_topic(t));
  for (const auto& t : options_.exclude) exclude.insert(normalize_topic(t));
  if (options_.clock) exclude.insert("/clock");
  dds::Publisher* pub = participant_.publisher();

  for (const auto& [id, ch] : trace_.summary().channels) {
    if (!topics.empty() && !topics.count(ch.topic)) continue;
    if (exclude.count(ch.topic)) continue;
    if (!options_.topic_prefixes.empty()) {
      bool any = false;
      for (const auto& p : options_.topic_prefixes) any = any || ch.topic.rfind(normalize_topic(p), 0) == 0;
      if (!any) continue;
    }
    if (ch.message_encoding != "cdr") {
      throw TraceError("channel " + ch.topic + " has message encoding '" + ch.message_encoding +
                       "'; only cdr channels can be published on DDS (exclude it with --exclude)");
    }
    // The DDS type: recorded by ajar, else derived from an omgidl schema name (ROS 2 convention).
    std::string type;
    if (auto it = ch.metadata.find("dds_type"); it != ch.metadata.end()) type = it->second;
    auto schema = trace_.summary().schemas.find(ch.schema_id);
    if (type.empty() && schema != trace_.summary().schemas.end()) {
      const std::string& n = schema->second.name;
      auto pos = n.rfind("::");
      type = pos == std::string::npos ? n : n.substr(0, pos) + "::dds_::" + n.substr(pos + 2) + "_";
    }
    if (type.empty()) {
      throw TraceError("channel " + ch.topic + " records no DDS type (metadata dds_type) and no schema");
    }
    uint32_t max_size = 0;
    if (schema != trace_.summary().schemas.end() && schema->second.encoding == "omgidl") {
      try {
        int64_t m = idl::max_cdr_size(idl::parse(schema->second.data), schema->second.name);
        if (m > 0 && m < (int64_t{1} << 31)) max_size = static_cast<uint32_t>(m + 4);
      } catch (const idl::IdlError&) {
        // An unparsable schema only costs the size hint.
      }
    }
    std::string wire;
    if (auto r = options_.remap.find(ch.topic); r != options_.remap.end()) {
      wire = wire_topic_from_name(r->second);
    } else if (auto it = ch.metadata.find("dds_topic"); it != ch.metadata.end()) {
      wire = it->second;
    } else {
      wire = wire_topic_from_name(ch.topic);
    }
    OfferedQos q;
    if (auto it = ch.metadata.find("offered_qos_profiles"); it != ch.metadata.end()) {
      try {
        auto profiles = qos_from_yaml(it->second);
        if (!profiles.empty()) q = profiles.front();
      } catch (const std::invalid_argument& e) {
        throw TraceError("channel " + ch.topic + ": " + e.what());
      }
    }
    if (options_.reliable) {
      q.reliable = true;
      q.history = OfferedQos::History::kKeepAll;
    }
    register_raw_type(participant_.raw(), type, max_size);
    dds::Topic* topic = participant_.topic(wire, type);
    dds::DataWriterQos wq = pub->get_default_datawriter_qos();
    wq.reliability().kind = q.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
    wq.reliability().max_blocking_time = duration(1.0);
    wq.durability().kind = q.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
    wq.deadline().period = duration(q.deadline_s);
    wq.lifespan().duration = duration(q.lifespan_s);
    wq.liveliness().kind = q.liveliness == OfferedQos::Liveliness::kManualByParticipant
                               ? dds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS
                           : q.liveliness == OfferedQos::Liveliness::kManualByTopic ? dds::MANUAL_BY_TOPIC_LIVELINESS_QOS
                                                                                     : dds::AUTOMATIC_LIVELINESS_QOS;
    wq.liveliness().lease_duration = duration(q.lease_s);
    if (q.lease_s > 0) wq.liveliness().announcement_period = duration(q.lease_s / 4);
    wq.ownership().kind = q.exclusive ? dds::EXCLUSIVE_OWNERSHIP_QOS : dds::SHARED_OWNERSHIP_QOS;
    wq.ownership_strength().value = static_cast<uint32_t>(q.strength);
    if (q.data_sharing) wq.data_sharing().automatic(); else wq.data_sharing().off();
    if (options_.rate == 0 && q.reliable) {
      // Flow control: write() blocks while readers have not acknowledged `window` samples; a
      // short heartbeat period makes them acknowledge quickly (the default is 3 s).
      const int window = max_size > 256 * 1024 ? 8 : 1000;
      wq.history().kind = dds::KEEP_ALL_HISTORY_QOS;
      wq.resource_limits().max_samples = window;
      wq.resource_limits().max_samples_per_instance = window;
      wq.resource_limits().allocated_samples = std::min(window, 64);
      wq.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 2000000);
    } else {
      wq.history().kind = q.history == OfferedQos::History::kKeepAll ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
      wq.history().depth = q.history == OfferedQos::History::kKeepLast && q.depth > 0 ? q.depth : (q.reliable ? 100 : 10);
      if (max_size > 256 * 1024) wq.history().depth = std::min(wq.history().depth, 4);
      wq.resource_limits().allocated_samples = std::min(wq.history().depth, 16);
    }
    auto out = std::make_unique<Output>();
    out->topic = ch.topic;
    out->reliable = q.reliable;
    out->publisher = pub;
    participant_.confine_data_sharing(wq);  // a multi-host deployment: memory shared on this host only
    out->writer = pub->create_datawriter(topic, wq, out.get(), dds::StatusMask::publication_matched());
    if (out->writer == nullptr) throw TraceError("cannot create a writer on '" + wire + "' of type " + type);
    outputs_[id] = std::move(out);
  }
  if (options_.clock) {
    register_raw_type(participant_.raw(), kClockType, 12);
    dds::DataWriterQos wq = pub->get_default_datawriter_qos();
    wq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    wq.durability().kind = dds::VOLATILE_DURABILITY_QOS;
    wq.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 1;
    clock_ = std::make_unique<Output>();
    clock_->topic = "/clock";
    clock_->publisher = pub;
    participant_.confine_data_sharing(wq);
    clock_->writer = pub->create_datawriter(participant_.topic("rt/clock", kClockType), wq, clock_.get(),
                                            dds::StatusMask::publication_matched());
    if (clock_->writer == nullptr) throw TraceError("cannot create the clock writer on 'rt/clock'");
  }
}

Player::~Player() = default;

std::vector<std::string> Player::topics() const {
  std::vector<std::string> out;
  for (const auto& [id, o] : outputs_) out.push_back(o->topic);
  return out;
}

size_t Player::matched(const std::string& topic) const {
  const std::string t = normalize_topic(topic);
  for (const auto& [id, o] : outputs_) {
    if (o->topic == t) {
      std::lock_guard<std::mutex> lock(o->mutex);
      return o->matched;
    }
  }
  return 0;
}

bool Player::wait_for_acknowledgments(const std::string& topic, std::chrono::milliseconds timeout) const {
  const std::string t = normalize_topic(topic);
  for (const auto& [id, o] : outputs_) {
    if (o->topic == t) return o->writer->wait_for_acknowledgments(duration(timeout.count() * 1e-3)) == ReturnCode_t::RETCODE_OK;
  }
  return false;
}

bool Player::wait_for_readers(std::chrono::milliseconds timeout) const {
  const auto deadline = Clock::now() + timeout;
  for (const auto& [id, o] : outputs_) {
    std::unique_lock<std::mutex> lock(o->mutex);
    if (!o->cv.wait_until(lock, deadline, [&] { return o->matched > 0; })) return false;
  }
  return true;
}

PlayStats Player::run(const std::atomic<bool>& stop) {
  PlayStats stats;
  const TraceSummary& s = trace_.summary();
  MessageFilter filter;
  filter.prefetch = true;  // decompress the next chunk on a second core while this one is published
  filter.start_time = s.statistics.message_start_time + static_cast<uint64_t>(std::max(0.0, options_.start_s) * 1e9);
  const auto wall_start = Clock::now();
  uint8_t clock_bytes[12] = {0x00, 0x01, 0x00, 0x00};  // CDR_LE header, then sec (int32), nanosec (uint32)
  RawSample clock_sample;
  clock_sample.data = clock_bytes;
  clock_sample.size = sizeof(clock_bytes);
  const uint64_t clock_period = options_.clock_rate_hz > 0 ? static_cast<uint64_t>(1e9 / options_.clock_rate_hz) : 0;
  bool first_clock = true;
  uint64_t last_clock = 0;

  const double cpu0 = thread_cpu_seconds();
  while (!stop.load()) {
    MessageCursor cursor = trace_.messages(filter);
    MessageView m;
    bool first = true;
    uint64_t t0 = 0;
    Clock::time_point pass_start = Clock::now();
    for (;;) {
      if (stop.load()) break;
      const auto r0 = Clock::now();
      const bool more = cursor.next(m);
      const auto r1 = Clock::now();
      stats.read_seconds += std::chrono::duration<double>(r1 - r0).count();
      if (!more) break;
      auto out = outputs_.find(m.channel->id);
      if (out == outputs_.end()) continue;
      if (first) {
        t0 = m.log_time;
        first = false;
      }
      if (options_.rate > 0) {
        const auto offset = std::chrono::nanoseconds(static_cast<int64_t>(static_cast<double>(m.log_time - t0) / options_.rate));
        const bool go = wait_until(pass_start + offset, stop);
        stats.wait_seconds += std::chrono::duration<double>(Clock::now() - r1).count();
        if (!go) break;
      }
      const auto w0 = Clock::now();
      if (clock_ && (first_clock || m.log_time >= last_clock + clock_period)) {
        const int32_t sec = static_cast<int32_t>(m.log_time / 1000000000ull);
        const uint32_t nsec = static_cast<uint32_t>(m.log_time % 1000000000ull);
        std::memcpy(clock_bytes + 4, &sec, 4);
        std::memcpy(clock_bytes + 8, &nsec, 4);
        clock_->writer->write(&clock_sample);
        last_clock = m.log_time;
        first_clock = false;
      }
      // The recorded bytes are serialized straight into the writer's payload (one copy; no
      // sample object, no allocation per message).
      RawSample sample;
      sample.data = m.data;
      sample.size = static_cast<uint32_t>(m.size);
      out->second->writer->write(&sample);  // best effort never fails; reliable blocks at most 1 s
      stats.write_seconds += std::chrono::duration<double>(Clock::now() - w0).count();
      if (options_.after_write) options_.after_write(out->second->topic);
      ++stats.messages;
      ++out->second->written;
      stats.bytes += m.size;
    }
    ++stats.passes;
    if (!options_.loop || (options_.max_loops > 0 && stats.passes >= options_.max_loops)) break;
  }
  // Reliable readers get everything before run() returns (or 5 s pass).
  for (auto& [id, o] : outputs_) {
    if (o->reliable) o->writer->wait_for_acknowledgments(duration(5.0));
  }
  stats.seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  stats.cpu_seconds = thread_cpu_seconds() - cpu0;
  for (const auto& [id, o] : outputs_) stats.messages_per_topic[o->topic] = o->written;
  return stats;
}

}  // namespace ajar::trace

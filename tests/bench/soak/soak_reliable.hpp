// Counting reliable samples: did every sample a writer wrote on a reliable topic reach a reader?
//
// The soak's observer (an `external: true` member of the lockstep run, so the world waits until
// its readers have taken every sample) reads each reliable topic with the profile kCountProfile:
// reliable, KEEP_ALL, volatile, no data sharing (a reader whose history never drops a sample and
// which takes it over the RTPS reliable protocol). The runtime's Reader keeps, per matched
// writer, the last RTPS sequence number it took (ReaderBase::progress), and it updates that after
// the callback. So inside the callback of the k-th sample the progress holds exactly the samples
// before it: S_k = the sum over writers of (last sequence taken - the sequence before the first
// one taken from it). Between two checkpoints a and b (the callback states kept as (k, S_k)), the
// writers wrote S_b - S_a samples (RTPS sequence numbers have no holes) and the callback saw
// b - a of them:
//   lost = (S_b - S_a) - (b - a)
// A sample lost (a GAP from the writer, a data-sharing slot reused, a dispose) counts; none is
// counted twice. A writer that joins counts from its first sample taken (what it wrote before the
// reader matched is not owed); one that went between the checkpoints makes the figure unknown
// (`writers_changed`).
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "ajar/runtime/node.hpp"

namespace ajar::soak {

constexpr const char* kCountProfile = "soak_count";

/// The <data_reader> profile kCountProfile, to be added to the deployment's QoS file.
inline std::string count_profile_xml() {
  return std::string("    <data_reader profile_name=\"") + kCountProfile + "\">\n"
         "      <!-- the soak benchmark's counting reader (tests/bench/soak/soak_reliable.hpp) -->\n"
         "      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>\n"
         "        <data_sharing><kind>OFF</kind></data_sharing></qos>\n"
         "      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>\n"
         "    </data_reader>\n";
}

class ReliableCount {
 public:
  struct Mark {
    uint64_t callbacks = 0;           // k: samples handed to the callback before this one
    uint64_t sequence_sum = 0;        // S_k
    std::map<runtime::Guid, uint64_t> writers;  // samples counted per writer then
  };
  struct Figures {
    uint64_t written = 0;   // S_b - S_a
    uint64_t received = 0;  // b - a
    int64_t lost = 0;       // written - received
    bool writers_changed = false;
    size_t writers = 0;
  };

  explicit ReliableCount(std::string topic) : topic_(std::move(topic)) {}
  const std::string& topic() const { return topic_; }

  /// A reader of the topic in a component (the soak's observer), profile kCountProfile.
  template <class PubSubT>
  void subscribe(runtime::NodeContext& ctx) {
    reader_ = ctx.make_reader<PubSubT>(topic_, kCountProfile, [this](const typename PubSubT::type&) { on_sample(); });
  }
  /// A reader on a bare participant with any profile, delivering while `gate` is true (tests).
  template <class PubSubT>
  std::shared_ptr<runtime::ReaderBase> subscribe(runtime::Participant& p, const std::string& profile,
                                                 const std::atomic<bool>* gate) {
    reader_ = p.make_reader<PubSubT>(topic_, profile, [this](const typename PubSubT::type&) { on_sample(); }, gate);
    return reader_;
  }

  /// The state at the latest callback (the samples before it).
  Mark mark() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_;
  }
  /// Samples handed to the callback so far.
  uint64_t received() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return callbacks_;
  }

  static Figures between(const Mark& a, const Mark& b) {
    Figures f;
    f.written = b.sequence_sum - a.sequence_sum;
    f.received = b.callbacks - a.callbacks;
    f.lost = static_cast<int64_t>(f.written) - static_cast<int64_t>(f.received);
    f.writers = b.writers.size();
    for (const auto& entry : a.writers) {
      if (b.writers.count(entry.first) == 0) f.writers_changed = true;
    }
    return f;
  }

 private:
  void on_sample() {
    // The reader is set before the observer becomes active; callbacks come only while active.
    const runtime::ReaderProgress p = reader_->progress();
    std::lock_guard<std::mutex> lock(mutex_);
    latest_.callbacks = callbacks_++;
    latest_.sequence_sum = 0;
    latest_.writers.clear();
    for (const auto& [guid, seq] : p.matched_writers) {
      if (seq == 0) continue;  // matched, nothing taken yet
      // First seen: the sample just before this one was the writer's first taken.
      const uint64_t base = base_.emplace(guid, seq - 1).first->second;
      latest_.sequence_sum += seq - base;
      latest_.writers[guid] = seq - base;
    }
  }

  std::string topic_;
  std::shared_ptr<runtime::ReaderBase> reader_;
  mutable std::mutex mutex_;
  uint64_t callbacks_ = 0;
  Mark latest_;
  std::map<runtime::Guid, uint64_t> base_;  // per writer: the sequence before its first taken
};

}  // namespace ajar::soak

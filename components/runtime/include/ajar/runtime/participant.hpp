// A DDS participant with ajar's conventions, and typed writers/readers on it.
//
// - QoS comes from a Fast DDS XML profile file (deployments/qos/ajar_qos.xml): writers and readers
//   are created from profiles by name, never configured in code.
// - Topic names are given ROS 2 style without prefix ("ft/wrench"); on the wire they carry the
//   ROS 2 "rt/" prefix, types carry ROS 2 names (fastddsgen -typeros2), so ROS 2 tools see ajar.
// - Incompatible QoS between a writer and a reader is logged as an error naming the policy, and
//   counted (incompatible_qos_count()), never silent.
// - Every endpoint keeps its progress (ajar/runtime/progress.hpp: samples written, sequence numbers
//   taken per matched writer) for lockstep emulation; the participant calls its progress hook when
//   one changes (from DDS threads: the hook must only note it and return).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <deque>

#include "ajar/runtime/network.hpp"
#include "ajar/runtime/progress.hpp"

namespace spdlog { class logger; }

namespace ajar::runtime {

class Participant;

namespace dds = eprosima::fastdds::dds;

/// The participant profile a QoS file may define for every participant that names none.
inline constexpr char kDefaultParticipantProfile[] = "ajar_participant";

struct ParticipantOptions {
  uint32_t domain_id = 0;
  std::string qos_file;            // Fast DDS XML profiles; empty = Fast DDS defaults
  // Participant profile name in qos_file; empty = kDefaultParticipantProfile when qos_file has it,
  // else Fast DDS's default participant QoS.
  std::string participant_profile;
  std::string name = "ajar";
  // Transports, data-sharing domain and discovery from the deployment's hosts (network.hpp);
  // applied over the profile. The default changes nothing.
  NetworkPlan network;
  // The strength of every writer whose profile has EXCLUSIVE ownership (the deployment's
  // Component.ownership_strength).
  uint32_t ownership_strength = 0;
};

/// Wire name of a topic: "rt/" + name (ROS 2 convention). Names already prefixed are kept.
std::string wire_topic_name(const std::string& name);

/// Name of a QoS policy id, e.g. "RELIABILITY", for error messages.
std::string qos_policy_name(uint32_t policy_id);

class EndpointStatus {
 public:
  size_t matched() const { return matched_.load(); }
  size_t incompatible_qos_count() const { return incompatible_.load(); }
  /// Waits until at least `count` peers are matched. Returns false on timeout.
  bool wait_for_matched(size_t count, std::chrono::milliseconds timeout) const;

 protected:
  void set_matched(int current);
  std::atomic<size_t> matched_{0};
  std::atomic<size_t> incompatible_{0};
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
};

class WriterBase : public EndpointStatus, protected dds::DataWriterListener {
 public:
  /// Deletes the DDS writer first, so no listener call can reach a destroyed object.
  ~WriterBase() override;
  const std::string& topic() const { return topic_; }
  dds::DataWriter* raw() const { return writer_; }
  uint64_t written() const { return written_.load(); }
  WriterProgress progress() const;
  /// Left out of the lockstep reports (the clock, the reports themselves).
  void set_lockstep_exempt() { exempt_ = true; }
  bool lockstep_exempt() const { return exempt_; }
  /// EXCLUSIVE ownership: its strength now; kSharedOwnership for a SHARED writer.
  uint32_t ownership_strength() const { return strength_.load(); }
  /// A standby taking over (NodeContext): a new strength, sent to the readers with the writer's
  /// QoS (DDS OwnershipStrength is mutable); readers take its samples from the next one on when
  /// it is now the strongest. False for a SHARED writer or when Fast DDS refuses it.
  bool set_ownership_strength(uint32_t strength);

 protected:
  // Counted before the write, so a reader that matches during the write is never owed a sample
  // that was sent before it matched (see matched_readers_); taken back if the write fails.
  bool counted_write(void* sample) {
    ++written_;
    if (write_stamped(sample)) return true;
    --written_;
    return false;
  }
  // On sim time the DDS source timestamp is the writer's sim time (readers hold what a periodic
  // step of theirs at that time must not see yet, see ReaderBase::hold); else Fast DDS's wall time.
  bool write_stamped(void* sample);
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override;
  void on_offered_incompatible_qos(dds::DataWriter*, const dds::OfferedIncompatibleQosStatus& s) override;
  void on_offered_deadline_missed(dds::DataWriter*, const dds::OfferedDeadlineMissedStatus& s) override;
  void on_liveliness_lost(dds::DataWriter*, const dds::LivelinessLostStatus& s) override;
  friend class Participant;
  std::string topic_;
  dds::DataWriter* writer_ = nullptr;
  dds::Publisher* owner_ = nullptr;
  Participant* participant_ = nullptr;
  std::shared_ptr<spdlog::logger> log_;
  Guid guid_{};
  std::atomic<uint64_t> written_{0};
  bool exempt_ = false;
  std::atomic<uint32_t> strength_{kSharedOwnership};
  mutable std::mutex progress_mutex_;
  std::map<Guid, uint64_t> matched_readers_;  // reader -> written_ when it matched
};

template <class PubSubT>
class Writer final : public WriterBase {
 public:
  using Msg = typename PubSubT::type;
  bool publish(const Msg& m) { return counted_write(const_cast<Msg*>(&m)); }
  /// A sample in the writer's own memory (data sharing / shared memory), nullptr when the type or
  /// the QoS does not allow loans. Fill it, then publish_loan(); no copy is made on the way.
  Msg* loan() {
    void* sample = nullptr;
    if (writer_->loan_sample(sample) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return nullptr;
    return static_cast<Msg*>(sample);
  }
  bool publish_loan(Msg* sample) { return counted_write(sample); }
  /// Gives a loan back without publishing it.
  void discard_loan(Msg* sample) {
    void* s = sample;
    writer_->discard_loan(s);
  }
};

class ReaderBase : public EndpointStatus, protected dds::DataReaderListener {
 public:
  /// Deletes the DDS reader first, so no listener call can reach a destroyed object.
  ~ReaderBase() override;
  const std::string& topic() const { return topic_; }
  dds::DataReader* raw() const { return reader_; }
  /// Called (on a DDS thread) when a writer missed the requested deadline.
  void on_deadline_missed(std::function<void()> fn);
  /// Called when the last alive writer lost liveliness (lost = true) or one regained it (false).
  void on_liveliness_changed(std::function<void(bool lost)> fn);
  size_t alive_writers() const { return alive_.load(); }
  /// Deliveries are gated by the owning component's lifecycle (only while active). While the
  /// gate is closed samples stay in the reader's history (up to its depth) instead of being lost;
  /// drain() delivers them once it opens.
  void set_gate(const std::atomic<bool>* active) { gate_ = active; }
  void drain() { if (reader_ != nullptr) on_data_available(reader_); }
  /// Lockstep: delivers the held samples a step no longer waits for (after the step ran).
  void release_held() {
    release_pending_ = true;
    drain();
  }
  ReaderProgress progress() const;
  /// Left out of the lockstep reports (the clock, the reports themselves).
  void set_lockstep_exempt() { exempt_ = true; }
  bool lockstep_exempt() const { return exempt_; }

 protected:
  /// A sample was handed to the callback or dropped: the writer's sequence number is taken.
  void note_taken(const dds::SampleInfo& info);
  /// Tells the participant that this reader's progress changed (`after_callbacks`: see
  /// Participant::set_progress_hook).
  void notify_progress(bool after_callbacks);
  /// Lockstep: a sample written at sim time s while this component has a periodic step or timer
  /// due at or before s is held back (not handed to the callback, not counted as taken) until
  /// that step has run: steps of two components at the same sim time never see each other's
  /// outputs, whichever ran first. Samples with a wall-time stamp (writers not on sim time) pass.
  bool hold(const dds::SampleInfo& info) const;
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override;
  void on_requested_incompatible_qos(dds::DataReader*, const dds::RequestedIncompatibleQosStatus& s) override;
  void on_requested_deadline_missed(dds::DataReader*, const dds::RequestedDeadlineMissedStatus& s) override;
  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& s) override;
  bool gate_open() const { return gate_ == nullptr || gate_->load(); }
  friend class Participant;
  std::string topic_;
  dds::DataReader* reader_ = nullptr;
  dds::Subscriber* owner_ = nullptr;
  std::shared_ptr<spdlog::logger> log_;
  std::mutex callbacks_mutex_;
  std::function<void()> deadline_fn_;
  std::function<void(bool)> liveliness_fn_;
  std::atomic<size_t> alive_{0};
  const std::atomic<bool>* gate_ = nullptr;
  Participant* participant_ = nullptr;
  Guid guid_{};
  bool exempt_ = false;
  std::atomic<bool> release_pending_{false};
  mutable std::mutex progress_mutex_;
  std::map<Guid, uint64_t> matched_writers_;  // writer -> last sequence number taken
};

/// Delivers each valid sample to a callback on the DDS listener thread. Samples are taken as
/// loans, so with data sharing a sample is read in place, never copied.
///
/// Data sharing lends the writer's own memory, and a writer reuses a slot of its pool for a newer
/// sample when the reader lags (its history is only so deep): a loaned sample can change under the
/// reader, which then saw step k + 1 in the slot of step k - 1 and k after it (the clock went back
/// by a step). So a sample whose slot was reused is dropped (DataReader::is_sample_valid), and a
/// small plain sample (<= kCopyBytes, what data sharing carries at 1 kHz) is copied and checked
/// after the copy, so the callback never sees a value change under it. Large samples (camera
/// frames) are checked before the callback and read in place, as before.
template <class PubSubT>
class Reader final : public ReaderBase {
 public:
  using Msg = typename PubSubT::type;
  using Callback = std::function<void(const Msg&)>;
  static constexpr size_t kCopyBytes = 16 * 1024;
  explicit Reader(Callback cb) : callback_(std::move(cb)), copy_small_(sizeof(Msg) <= kCopyBytes && is_plain()) {}
  /// Samples dropped because the writer had reused their data-sharing slot before delivery.
  size_t overwritten_count() const { return overwritten_.load(); }

 private:
  static bool is_plain() {
#ifdef TOPIC_DATA_TYPE_API_HAS_IS_PLAIN
    return PubSubT().is_plain();
#else
    return false;
#endif
  }
  void on_data_available(dds::DataReader* reader) override {
    // Several transports (shared memory, UDP, data sharing) have receive threads of their own and
    // may call this at once, and drain() calls it from the component's thread: taking under one
    // lock keeps callbacks in order, one at a time. Fast DDS calls this listener with the RTPS
    // reader's mutex held, and take() needs that mutex: a listener that waited for take_mutex_
    // while drain() held it and waited in take() deadlocked (seen: ajar_monitor hung in its
    // activation for 15 min). So nobody waits here: a caller that finds the lock taken leaves a
    // note (pending_), and the holder takes again before it leaves, so no sample waits unseen.
    // Progress is told after the callbacks (and what they published), never before.
    pending_.store(true);
    for (;;) {
      std::unique_lock<std::mutex> lock(take_mutex_, std::try_to_lock);
      if (!lock.owns_lock()) return;
      bool took = false;
      while (pending_.exchange(false)) {
        if (release_pending_.exchange(false)) took = deliver_held(reader) || took;
        took = take_all(reader) || took;
      }
      lock.unlock();
      if (took && !exempt_) notify_progress(true);
      if (!pending_.load()) return;  // raised between the last take and the unlock: go again
    }
  }
  bool take_all(dds::DataReader* reader) {
    if (!gate_open()) return false;
    dds::LoanableSequence<Msg> data;
    dds::SampleInfoSeq infos;
    bool took = false;
    while (reader->take(data, infos) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      for (dds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
        if (!held_.empty() || (infos[i].valid_data && hold(infos[i]))) {
          // Held (or behind a held one, to keep the order): a copy waits for deliver_held().
          if (infos[i].valid_data && reader->is_sample_valid(&data[i], &infos[i])) held_.emplace_back(data[i], infos[i]);
          else note_taken(infos[i]);
          took = true;
          continue;
        }
        if (infos[i].valid_data && callback_) deliver(reader, data[i], infos[i]);
        note_taken(infos[i]);
        took = true;
      }
      reader->return_loan(data, infos);
    }
    return took;
  }
  bool deliver_held(dds::DataReader*) {
    if (!gate_open()) return false;
    bool took = false;
    while (!held_.empty() && !hold(held_.front().second)) {
      if (callback_) callback_(held_.front().first);
      note_taken(held_.front().second);
      held_.pop_front();
      took = true;
    }
    return took;
  }
  void deliver(dds::DataReader* reader, const Msg& m, const dds::SampleInfo& info) {
    if (copy_small_) {
      if (!copy_) copy_ = std::make_unique<Msg>();  // once: generated constructors are not free
      *copy_ = m;
      if (!reader->is_sample_valid(&m, &info)) {
        ++overwritten_;
        return;
      }
      callback_(*copy_);
      return;
    }
    if (!reader->is_sample_valid(&m, &info)) {
      ++overwritten_;
      return;
    }
    callback_(m);
  }
  Callback callback_;
  const bool copy_small_;
  std::unique_ptr<Msg> copy_;
  std::atomic<size_t> overwritten_{0};
  std::mutex take_mutex_;
  std::atomic<bool> pending_{false};
  std::deque<std::pair<Msg, dds::SampleInfo>> held_;  // under take_mutex_
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// A writer on `topic` with the data_writer profile `profile` (empty = defaults).
  template <class PubSubT>
  std::shared_ptr<Writer<PubSubT>> make_writer(const std::string& topic, const std::string& profile) {
    auto w = std::shared_ptr<Writer<PubSubT>>(new Writer<PubSubT>());
    attach_writer(*w, topic, register_type(new PubSubT()), profile);
    return w;
  }

  /// A reader on `topic` with the data_reader profile `profile` (empty = defaults).
  template <class PubSubT>
  std::shared_ptr<Reader<PubSubT>> make_reader(const std::string& topic, const std::string& profile,
                                               typename Reader<PubSubT>::Callback callback,
                                               const std::atomic<bool>* gate = nullptr) {
    auto r = std::make_shared<Reader<PubSubT>>(std::move(callback));
    r->set_gate(gate);
    attach_reader(*r, topic, register_type(new PubSubT()), profile);
    return r;
  }

  dds::DomainParticipant* raw() const { return participant_; }
  dds::Publisher* publisher() const { return publisher_; }
  dds::Subscriber* subscriber() const { return subscriber_; }
  /// Finds or creates the Topic for a wire name (one Topic object per name and participant).
  dds::Topic* topic(const std::string& wire_name, const std::string& type_name);
  uint32_t domain_id() const { return domain_id_; }
  const std::string& qos_file() const { return qos_file_; }

  /// Called whenever an endpoint's progress changes, on the thread where it happened: after a
  /// reader's callbacks (`after_callbacks` true: the thread may write to DDS), or when a match came
  /// or went (false: Fast DDS may hold an endpoint's lock there; only note it and return).
  void set_progress_hook(std::function<void(bool after_callbacks)> hook);
  void notify_progress(bool after_callbacks);
  /// Lockstep (sim time): `now` gives the sim time [ns] writers stamp samples with; `next_step`
  /// the sim time of this component's next periodic step or timer (readers hold what is written
  /// at or after it, see ReaderBase::hold). Unset: wall-time stamps, nothing held.
  void set_sim_time(std::function<int64_t()> now, std::function<int64_t()> next_step);
  /// Delivers what readers held for a step that has now run (the component calls it after each).
  void release_held();
  bool sim_stamped() const { return static_cast<bool>(sim_now_); }
  int64_t sim_now() const { return sim_now_(); }
  int64_t next_step() const { return next_step_ ? next_step_() : kNoWake; }
  /// For an endpoint created outside make_writer / make_reader (the trace player): on a
  /// multi-host deployment, memory is shared only with endpoints of this host (network.hpp).
  void confine_data_sharing(dds::DataWriterQos& qos) const;
  void confine_data_sharing(dds::DataReaderQos& qos) const;
  const NetworkPlan& network() const { return network_; }
  /// Every endpoint's progress but the exempt ones.
  EndpointsProgress progress() const;
  /// Every writer of this participant (a standby raises the strength of its exclusive ones).
  std::vector<WriterBase*> writers() const;
  void forget(const WriterBase* w);
  void forget(const ReaderBase* r);

 private:
  std::string register_type(dds::TopicDataType* type);
  void confine(dds::DataSharingQosPolicy& policy) const;
  void attach_writer(WriterBase& w, const std::string& topic, const std::string& type, const std::string& profile);
  void attach_reader(ReaderBase& r, const std::string& topic, const std::string& type, const std::string& profile);

  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, dds::Topic*> topics_;
  mutable std::mutex endpoints_mutex_;
  std::set<const WriterBase*> writers_;
  std::set<const ReaderBase*> readers_;
  std::mutex hook_mutex_;
  std::function<void(bool)> progress_hook_;
  std::function<int64_t()> sim_now_, next_step_;  // set before any endpoint exists
  NetworkPlan network_;
  uint32_t ownership_strength_ = 0;
  std::shared_ptr<spdlog::logger> log_;
  uint32_t domain_id_ = 0;
  std::string qos_file_;
};

}  // namespace ajar::runtime

#include "ajar/runtime/lockstep_reporter.hpp"

#include <algorithm>

#include "ajar/LockstepReportPubSubTypes.h"
#include "ajar/runtime/participant.hpp"

namespace ajar::runtime {
namespace {

template <class Array>
void put_guid(Array& out, const Guid& g) {
  std::copy(g.begin(), g.end(), out.begin());
}

// The bounds of idl/msg/ajar/LockstepReport.idl: a component with more endpoints reports the
// first ones, and the world waits on what it cannot see (its timeout message names them).
constexpr size_t kMaxEndpoints = 48, kMaxMatches = 32, kMaxTopicChars = 96;

template <class Pairs, class Seq>
void put_matches(const Pairs& pairs, Seq& out) {
  for (const auto& [guid, count] : pairs) {
    if (out.size() >= kMaxMatches) break;
    ajar::msg::LockstepMatch match;
    put_guid(match.guid(), guid);
    match.count(count);
    out.push_back(match);
  }
}

void fill_message(const ComponentProgress& p, uint64_t number, ajar::msg::LockstepReport& m) {
  m.name(p.component);
  m.active(p.active);
  m.next_wake_ns(p.next_wake_ns);
  m.busy(p.busy);
  m.report_number(number);
  m.writers().clear();
  m.readers().clear();
  for (const auto& w : p.endpoints.writers) {
    if (m.writers().size() >= kMaxEndpoints) break;
    ajar::msg::LockstepWriter out;
    out.topic(w.topic.substr(0, kMaxTopicChars));
    put_guid(out.guid(), w.guid);
    out.written(w.written);
    out.ownership_strength(w.ownership_strength);
    put_matches(w.matched_readers, out.readers());  // count: written before the match
    m.writers().push_back(std::move(out));
  }
  for (const auto& r : p.endpoints.readers) {
    if (m.readers().size() >= kMaxEndpoints) break;
    ajar::msg::LockstepReader out;
    out.topic(r.topic.substr(0, kMaxTopicChars));
    put_guid(out.guid(), r.guid);
    put_matches(r.matched_writers, out.writers());  // count: last sequence number taken
    m.readers().push_back(std::move(out));
  }
}

}  // namespace

LockstepReporter::LockstepReporter(Participant& participant, std::string component, const std::string& topic,
                                   const std::string& profile, StateFn state)
    : participant_(participant), component_(std::move(component)), state_(std::move(state)) {
  auto writer = participant_.make_writer<ajar::msg::LockstepReportPubSubType>(topic, profile);
  writer->set_lockstep_exempt();
  auto message = std::make_shared<ajar::msg::LockstepReport>();
  publish_ = [writer, message](const ComponentProgress& p, uint64_t number) {
    fill_message(p, number, *message);
    writer->publish(*message);
  };
  writer_ = writer;
  thread_ = std::thread([this] { run(); });
}

LockstepReporter::~LockstepReporter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void LockstepReporter::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    dirty_ = true;
  }
  cv_.notify_one();
}

ComponentProgress LockstepReporter::snapshot() const {
  ComponentProgress p;
  p.component = component_;
  // The state, the endpoints, the state again: if the state changed meanwhile (a loop stepped,
  // a hold came or went), the endpoints may show some of its work and not the rest: read again.
  // A worker publishes before it releases its hold and a loop before it moves its next time, so a
  // consistent pair never shows work done without the samples it wrote.
  for (int attempt = 0;; ++attempt) {
    const State before = state_();
    p.endpoints = participant_.progress();
    const State after = state_();
    p.active = after.active;
    p.next_wake_ns = after.next_wake_ns;
    p.busy = after.busy;
    if (before.generation == after.generation) return p;
    if (attempt > 1000) {
      // Never seen; if it happens the report claims to be busy, so the world waits for the next.
      p.busy = std::max<uint32_t>(p.busy, 1);
      return p;
    }
  }
}

uint64_t LockstepReporter::reports_sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}

void LockstepReporter::report_now() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(publish_mutex_);
  publish_if_changed();
}

void LockstepReporter::disable() { enabled_ = false; }

void LockstepReporter::publish_if_changed() {
  ComponentProgress now = snapshot();
  if (have_last_ && now == last_) return;
  uint64_t number;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    number = ++sent_;
  }
  publish_(now, number);
  last_ = std::move(now);
  have_last_ = true;
}

void LockstepReporter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    cv_.wait(lock, [&] { return stopping_ || dirty_; });
    if (stopping_) return;
    dirty_ = false;
    lock.unlock();
    if (enabled_) {
      std::lock_guard<std::mutex> publish(publish_mutex_);
      publish_if_changed();
    }
    lock.lock();
  }
}

}  // namespace ajar::runtime

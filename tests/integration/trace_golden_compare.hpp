// Support of trace_golden_driver_test.cpp: driver outputs as flat (value, tolerance) fields keyed
// by header stamp, decoded from a trace (expected) or received from the driver (replayed), their
// comparison, and the rewrite of a trace's outputs (AJAR_REGENERATE_GOLDEN=1).
// Tolerances are set per field in flatten(); why each is what it is: see the test's header.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TactileFramePubSubTypes.h"
#include "ajar/WrenchStatusPubSubTypes.h"
#include "ajar/trace/golden_sampling.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::trace::golden {

struct Field {
  double value;
  double tol;  // |expected - replayed| allowed
};

struct Flat {
  uint64_t stamp_ns = 0;
  std::vector<Field> fields;
  std::vector<uint8_t> cdr;  // the sample serialized (replayed samples, for the rewrite)
};

inline uint64_t stamp_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<uint64_t>(t.sec()) * 1000000000ull + t.nanosec();
}

// Pure functions of one raw sample get tight tolerances; anything that also depends on the second
// input (gripper width or pose) or on the tare window gets the looser ones.
constexpr double kPressureKpa = 1e-3, kExact = 0.0, kPure = 1e-6, kAngleRad = 0.02, kDistanceM = 2e-3;
constexpr double kForceN = 0.05, kTorqueNm = 5e-3;
// pose_age is a timing diagnostic (how old the pose was when a raw sample came): it follows the
// arrival order of two topics in the recorded run, which the replay reproduces only up to the
// recorder's reception times.
constexpr double kPoseAgeS = 0.1;

inline void flatten(const ajar::msg::TactileFrame& m, Flat& f) {
  f.stamp_ns = stamp_ns(m.header().stamp());
  for (float p : m.pressure()) f.fields.push_back({p, kPressureKpa});
  for (bool s : m.saturated()) f.fields.push_back({s ? 1.0 : 0.0, kExact});
  f.fields.push_back({m.cell_area(), kPure});
}

inline void flatten(const ajar::msg::TactileFeatures& m, Flat& f) {
  f.stamp_ns = stamp_ns(m.header().stamp());
  for (const auto& d : m.modules()) {  // from the calibrated frame only
    for (double v : {d.m00(), d.x_c(), d.y_c(), d.mu20(), d.mu02(), d.mu11(), d.eccentricity(), d.theta()}) {
      f.fields.push_back({v, kPure + 1e-6 * std::abs(v)});
    }
    f.fields.push_back({d.contact() ? 1.0 : 0.0, kExact});
    f.fields.push_back({d.shape_valid() ? 1.0 : 0.0, kExact});
    f.fields.push_back({static_cast<double>(d.loaded_cells()), kExact});
    f.fields.push_back({static_cast<double>(d.saturated_cells()), kExact});
  }
  for (const auto& p : m.pairs()) {  // phi, rho use the finger distance h
    f.fields.push_back({p.phi(), kAngleRad});
    f.fields.push_back({p.rho(), kAngleRad});
    f.fields.push_back({p.force_difference(), kPure + 1e-6 * std::abs(p.force_difference())});
    f.fields.push_back({p.valid() ? 1.0 : 0.0, kExact});
  }
  f.fields.push_back({m.finger_distance(), kDistanceM});
  f.fields.push_back({m.total_force_a(), kPure + 1e-6 * std::abs(m.total_force_a())});
  f.fields.push_back({m.total_force_b(), kPure + 1e-6 * std::abs(m.total_force_b())});
}

inline void flatten(const geometry_msgs::msg::WrenchStamped& m, Flat& f) {
  f.stamp_ns = stamp_ns(m.header().stamp());
  const auto& w = m.wrench();
  for (double v : {w.force().x(), w.force().y(), w.force().z()}) f.fields.push_back({v, kForceN});
  for (double v : {w.torque().x(), w.torque().y(), w.torque().z()}) f.fields.push_back({v, kTorqueNm});
}

inline void flatten(const ajar::msg::WrenchStatus& m, Flat& f) {
  f.stamp_ns = stamp_ns(m.header().stamp());
  for (bool s : m.saturated()) f.fields.push_back({s ? 1.0 : 0.0, kExact});
  for (bool b : {m.any_saturated(), m.settled(), m.gravity_compensated(), m.tared(), m.tare_pending()}) {
    f.fields.push_back({b ? 1.0 : 0.0, kExact});
  }
  for (size_t i = 0; i < 6; ++i) f.fields.push_back({m.bias_S()[i], i < 3 ? kForceN : kTorqueNm});
  f.fields.push_back({m.pose_age(), kPoseAgeS});
  f.fields.push_back({static_cast<double>(m.rejected_samples()), kExact});
}

// Decodes CDR bytes (encapsulation included) with the compiled type.
template <class PubSubT>
bool decode(const uint8_t* data, uint64_t size, typename PubSubT::type& out) {
  PubSubT type;
  eprosima::fastrtps::rtps::SerializedPayload_t p(static_cast<uint32_t>(size));
  std::memcpy(p.data, data, size);
  p.length = static_cast<uint32_t>(size);
  return type.deserialize(&p, &out);
}

template <class PubSubT>
std::vector<uint8_t> encode(const typename PubSubT::type& m) {
  PubSubT type;
  typename PubSubT::type copy = m;
  eprosima::fastrtps::rtps::SerializedPayload_t p(type.getSerializedSizeProvider(&copy)() + 8);
  type.serialize(&copy, &p);
  return std::vector<uint8_t>(p.data, p.data + p.length);
}

// Replayed outputs, filled by the DDS listener threads.
class Received {
 public:
  template <class Msg>
  void add(const std::string& topic, const Msg& m) {
    Flat f;
    flatten(m, f);
    f.cdr = encode<typename PubSubOf<Msg>::type>(m);
    std::lock_guard<std::mutex> lock(mutex_);
    by_topic_[topic].push_back(std::move(f));
    cv_.notify_all();
  }
  size_t count(const std::string& topic) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = by_topic_.find(topic);
    return it == by_topic_.end() ? 0 : it->second.size();
  }
  bool wait_for_count(const std::string& topic, size_t n, std::chrono::milliseconds timeout) const {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] {
      auto it = by_topic_.find(topic);
      return it != by_topic_.end() && it->second.size() >= n;
    });
  }
  std::vector<Flat> samples(const std::string& topic) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = by_topic_.find(topic);
    return it == by_topic_.end() ? std::vector<Flat>{} : it->second;
  }

 private:
  template <class Msg> struct PubSubOf;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::map<std::string, std::vector<Flat>> by_topic_;
};

template <> struct Received::PubSubOf<ajar::msg::TactileFrame> { using type = ajar::msg::TactileFramePubSubType; };
template <> struct Received::PubSubOf<ajar::msg::TactileFeatures> { using type = ajar::msg::TactileFeaturesPubSubType; };
template <> struct Received::PubSubOf<geometry_msgs::msg::WrenchStamped> {
  using type = geometry_msgs::msg::WrenchStampedPubSubType;
};
template <> struct Received::PubSubOf<ajar::msg::WrenchStatus> { using type = ajar::msg::WrenchStatusPubSubType; };

using Expected = std::map<uint64_t, Flat>;  // by stamp (a raw sample sent twice: the last output)

template <class PubSubT>
void decode_into(const ajar::trace::MessageView& m, Expected& out) {
  typename PubSubT::type msg;
  if (!decode<PubSubT>(m.data, m.size, msg)) return;
  Flat f;
  flatten(msg, f);
  out[f.stamp_ns] = std::move(f);
}

// F/T: the stamps whose recorded and replayed ft/status agree on the pose used (pose_age, field
// 17, and gravity_compensated, field 8): there the wrenches were computed from the same inputs.
// Elsewhere the golden run's driver met a pose earlier or later than its stamp says (a loaded
// machine delays one reader against the other), which a replay cannot know.
inline std::set<uint64_t> same_pose_stamps(const Expected& recorded_status, const Received& received) {
  std::set<uint64_t> out;
  std::map<uint64_t, Flat> got;
  for (auto& f : received.samples("/ft/status")) got[f.stamp_ns] = std::move(f);
  for (const auto& [stamp, e] : recorded_status) {
    auto it = got.find(stamp);
    if (it == got.end() || e.fields.size() < 18 || it->second.fields.size() != e.fields.size()) continue;
    if (std::abs(e.fields[17].value - it->second.fields[17].value) < 1e-6 &&
        e.fields[8].value == it->second.fields[8].value) {
      out.insert(stamp);
    }
  }
  return out;
}

// The stamp (builtin_interfaces/Time, the first member) of a raw device sample.
inline uint64_t raw_stamp_ns(const uint8_t* cdr, uint64_t size) { return ajar::trace::leading_stamp_ns(cdr, size); }

inline std::set<uint64_t> raw_stamps(const ajar::trace::McapReader& r, const std::string& raw_topic) {
  std::set<uint64_t> out;
  ajar::trace::MessageFilter f;
  f.topics = {raw_topic};
  auto c = r.messages(f);
  ajar::trace::MessageView m;
  while (c.next(m)) out.insert(raw_stamp_ns(m.data, m.size));
  return out;
}

// The recorded outputs on `topics` whose stamp is one of `inputs` (outputs of raw samples present).
inline std::map<std::string, Expected> expected_outputs(const ajar::trace::McapReader& r,
                                                        const std::vector<std::string>& topics,
                                                        const std::set<uint64_t>& inputs) {
  std::map<std::string, Expected> out;
  ajar::trace::MessageFilter f;
  f.topics.insert(topics.begin(), topics.end());
  auto cursor = r.messages(f);
  ajar::trace::MessageView m;
  while (cursor.next(m)) {
    const std::string& t = m.channel->topic;
    if (t == "/tactile/frame") decode_into<ajar::msg::TactileFramePubSubType>(m, out[t]);
    else if (t == "/tactile/features") decode_into<ajar::msg::TactileFeaturesPubSubType>(m, out[t]);
    else if (t == "/ft/wrench" || t == "/ft/wrench_world") decode_into<geometry_msgs::msg::WrenchStampedPubSubType>(m, out[t]);
    else if (t == "/ft/status") decode_into<ajar::msg::WrenchStatusPubSubType>(m, out[t]);
  }
  for (auto& [t, e] : out) {
    for (auto it = e.begin(); it != e.end();) it = inputs.count(it->first) ? std::next(it) : e.erase(it);
  }
  return out;
}

struct Report {
  size_t recorded = 0;
  size_t matched = 0;
  size_t other_input = 0;  // recorded samples left out: computed from another pose than replayed
  size_t over = 0;
  std::string worst = "-";
  std::map<size_t, size_t> over_by_field;  // field index -> samples over its tolerance
  std::string over_fields() const {
    std::string o;
    for (const auto& [f, n] : over_by_field) o += " f" + std::to_string(f) + "x" + std::to_string(n);
    return o.empty() ? " none" : o;
  }
};

// `only`: when given, just the stamps in it are compared (the others count as other_input).
inline Report compare(const std::string& topic, const Expected& expected, const Received& received,
                      const std::set<uint64_t>* only = nullptr) {
  Report r;
  Expected got;
  for (auto& f : received.samples(topic)) got[f.stamp_ns] = std::move(f);
  r.recorded = expected.size();
  double worst_ratio = 0;
  for (const auto& [stamp, e] : expected) {
    if (only && !only->count(stamp)) {
      ++r.other_input;
      continue;
    }
    auto it = got.find(stamp);
    if (it == got.end() || it->second.fields.size() != e.fields.size()) continue;
    ++r.matched;
    bool over = false;
    for (size_t i = 0; i < e.fields.size(); ++i) {
      const double d = std::abs(e.fields[i].value - it->second.fields[i].value);
      const double tol = e.fields[i].tol + 1e-12;
      if (d > tol) {
        over = true;
        ++r.over_by_field[i];
      }
      if (d / tol > worst_ratio) {
        worst_ratio = d / tol;
        char buf[200];
        std::snprintf(buf, sizeof buf, "field %zu at stamp %.3f s: recorded %.6g, replayed %.6g (tolerance %.3g)", i,
                      stamp * 1e-9, e.fields[i].value, it->second.fields[i].value, e.fields[i].tol);
        r.worst = buf;
      }
    }
    r.over += over;
  }
  return r;
}

// Writes the `inputs` channels of `r` to `out` with each message's log_time set to its stamp (the
// first member of every driver input: raw samples, gripper state, std_msgs/Header of the pose),
// in stamp order, the raw topic first on equal stamps. The golden run's recorder took each topic
// on its own reader thread, so their reception times can be far apart (a pose burst 0.7 s late
// was seen); the stamps say what the driver had when (sim time of the run).
inline void retime_inputs(const ajar::trace::McapReader& r, const std::vector<std::string>& inputs,
                          const std::string& out) {
  struct Msg { uint64_t stamp; size_t rank; uint16_t channel; uint32_t seq; uint64_t publish; std::vector<uint8_t> data; };
  std::vector<Msg> msgs;
  ajar::trace::WriterOptions wo;
  wo.compression = ajar::trace::Compression::kNone;
  ajar::trace::McapWriter w(out, wo);
  std::map<uint16_t, uint16_t> schemas, channels;
  std::map<uint16_t, size_t> rank;
  for (const auto& [id, s] : r.summary().schemas) schemas[id] = w.add_schema(s.name, s.encoding, s.data);
  for (const auto& [id, ch] : r.summary().channels) {
    auto pos = std::find(inputs.begin(), inputs.end(), ch.topic);
    if (pos == inputs.end()) continue;
    channels[id] = w.add_channel(ch.topic, ch.message_encoding, ch.schema_id ? schemas.at(ch.schema_id) : 0, ch.metadata);
    rank[id] = static_cast<size_t>(pos - inputs.begin());
  }
  ajar::trace::MessageFilter f;
  f.topics.insert(inputs.begin(), inputs.end());
  auto c = r.messages(f);
  ajar::trace::MessageView m;
  while (c.next(m)) {
    const uint64_t st = raw_stamp_ns(m.data, m.size);
    msgs.push_back({st ? st : m.log_time, rank[m.channel->id], channels.at(m.channel->id), m.sequence, m.publish_time,
                    std::vector<uint8_t>(m.data, m.data + m.size)});
  }
  std::stable_sort(msgs.begin(), msgs.end(), [](const Msg& a, const Msg& b) {
    return a.stamp != b.stamp ? a.stamp < b.stamp : a.rank < b.rank;
  });
  for (const Msg& x : msgs) w.write(x.channel, x.seq, x.stamp, x.publish, x.data.data(), x.data.size());
  w.close();
}

// Writes `path` again with the replayed outputs in place of the recorded ones on `topics`; every
// other channel and message is kept. An output's log_time is that of the raw sample it came from.
inline void rewrite_outputs(const std::string& path, const ajar::trace::McapReader& r, const std::string& raw_topic,
                            const Received& received, const std::vector<std::string>& topics) {
  std::map<uint64_t, uint64_t> log_of_stamp;
  {
    ajar::trace::MessageFilter f;
    f.topics = {raw_topic};
    auto c = r.messages(f);
    ajar::trace::MessageView m;
    while (c.next(m)) log_of_stamp.emplace(raw_stamp_ns(m.data, m.size), m.log_time);
  }
  const std::string tmp = path + ".regenerating";
  ajar::trace::WriterOptions wo;
  wo.compression_level = 19;
  wo.chunk_size = 8u << 20;
  {
    ajar::trace::McapWriter w(tmp, wo);
    std::map<uint16_t, uint16_t> schemas, channels;
    std::map<std::string, uint16_t> out_channel;
    for (const auto& [id, s] : r.summary().schemas) schemas[id] = w.add_schema(s.name, s.encoding, s.data);
    for (const auto& [id, ch] : r.summary().channels) {
      channels[id] = w.add_channel(ch.topic, ch.message_encoding, ch.schema_id ? schemas.at(ch.schema_id) : 0, ch.metadata);
      out_channel[ch.topic] = channels[id];
    }
    struct Out { uint64_t log_time; uint16_t channel; uint32_t seq; const Flat* f; };
    std::vector<Out> outs;
    std::map<std::string, std::vector<Flat>> keep;
    for (const auto& t : topics) {
      if (!out_channel.count(t)) continue;
      // The shipped sampling (golden_sampling.hpp): the F/T outputs at 100 Hz.
      for (Flat& f : received.samples(t)) {
        if (ajar::trace::golden_keeps(t, f.stamp_ns)) keep[t].push_back(std::move(f));
      }
      uint32_t seq = 0;
      for (const Flat& f : keep[t]) {
        auto it = log_of_stamp.lower_bound(f.stamp_ns);
        const uint64_t lt = it != log_of_stamp.end() ? it->second : (log_of_stamp.empty() ? 0 : log_of_stamp.rbegin()->second);
        outs.push_back({lt, out_channel[t], ++seq, &f});
      }
    }
    std::stable_sort(outs.begin(), outs.end(), [](const Out& a, const Out& b) { return a.log_time < b.log_time; });
    const std::set<std::string> replaced(topics.begin(), topics.end());
    size_t next = 0;
    auto c = r.messages();
    ajar::trace::MessageView m;
    while (c.next(m)) {
      for (; next < outs.size() && outs[next].log_time <= m.log_time; ++next) {
        w.write(outs[next].channel, outs[next].seq, outs[next].log_time, outs[next].log_time, outs[next].f->cdr.data(),
                outs[next].f->cdr.size());
      }
      if (replaced.count(m.channel->topic)) continue;
      w.write(channels.at(m.channel->id), m.sequence, m.log_time, m.publish_time, m.data, m.size);
    }
    for (; next < outs.size(); ++next) {
      w.write(outs[next].channel, outs[next].seq, outs[next].log_time, outs[next].log_time, outs[next].f->cdr.data(),
              outs[next].f->cdr.size());
    }
    w.close();
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace ajar::trace::golden

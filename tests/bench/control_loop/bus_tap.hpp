// A passive reader of one topic of a running deployment that records, per sample, its header
// stamp, the DDS source timestamp (the writer's wall clock when it wrote: Fast DDS sets it on a
// CLOCK_WALL deployment), when this process took it, and the writer's sequence number
// (analysis.hpp says what is made of them). Raw Fast DDS readers on the ajar Participant, so the
// sequence numbers and source timestamps of SampleInfo are at hand (ajar's Reader gives only the
// sample); QoS from the same XML profiles as the components' readers, so they match the same way.
#pragma once

#include <chrono>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "ajar/runtime/participant.hpp"
#include "analysis.hpp"

namespace ajar::bench::control_loop {

namespace dds = eprosima::fastdds::dds;

inline int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

template <class Stamp>
int64_t stamp_ns(const Stamp& t) {
  return static_cast<int64_t>(t.sec()) * 1'000'000'000 + static_cast<int64_t>(t.nanosec());
}

// `fill(msg, sample)` sets stamp (and step) from the message; the rest comes from SampleInfo.
template <class PubSubT>
class BusTap final : public dds::DataReaderListener {
 public:
  using Msg = typename PubSubT::type;
  using Fill = std::function<void(const Msg&, Sample&)>;

  BusTap(ajar::runtime::Participant& p, const std::string& topic, const std::string& profile, Fill fill)
      : fill_(std::move(fill)), subscriber_(p.subscriber()) {
    dds::TypeSupport type(new PubSubT());
    type.register_type(p.raw());
    dds::Topic* t = p.topic(ajar::runtime::wire_topic_name(topic), type.get_type_name());
    reader_ = subscriber_->create_datareader_with_profile(t, profile, this);
    if (reader_ == nullptr) {
      throw std::runtime_error("bench_control_loop: cannot read '" + topic + "' with QoS profile '" + profile + "'");
    }
    samples_.reserve(1 << 17);
  }
  ~BusTap() override { subscriber_->delete_datareader(reader_); }
  BusTap(const BusTap&) = delete;
  BusTap& operator=(const BusTap&) = delete;

  // Samples are kept only while recording; every sample is counted.
  void set_recording(bool on) {
    std::lock_guard<std::mutex> lock(mutex_);
    recording_ = on;
  }
  size_t seen() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }
  std::vector<Sample> take_recording() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(samples_);
  }

 private:
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&msg_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      Sample s;
      s.received = wall_ns();
      s.written = info.source_timestamp.to_ns();
      s.sequence = static_cast<uint64_t>(info.sample_identity.sequence_number().to64long());
      fill_(msg_, s);
      std::lock_guard<std::mutex> lock(mutex_);
      ++seen_;
      if (recording_) samples_.push_back(s);
    }
  }

  Fill fill_;
  dds::Subscriber* subscriber_;
  dds::DataReader* reader_ = nullptr;
  Msg msg_;  // DDS listener thread only
  mutable std::mutex mutex_;
  bool recording_ = false;
  size_t seen_ = 0;
  std::vector<Sample> samples_;
};

}  // namespace ajar::bench::control_loop

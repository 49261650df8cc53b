// `ajar echo TOPIC`: the samples of a live topic, one JSON line each, decoded exactly as
// `ajar trace cat` decodes recorded ones (ajar/trace/sample_json.hpp). The reader takes the
// serialized CDR bytes (RawPayloadType, the recorder's type) under the type name and QoS the
// first writer announced in discovery, and the IDL schema of that type (ajar/trace/schemas.hpp,
// every type of idl/msg) decodes them: no compiled type, no TypeObject.
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>
#include <mutex>
#include <thread>

#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/cdr.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/raw_type.hpp"
#include "ajar/trace/sample_json.hpp"
#include "ajar/trace/schemas.hpp"
#include "ajar/trace/topic_names.hpp"
#include "inspect.hpp"

namespace ajar::cli {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  if (t.seconds() < 0) return 0;
  return static_cast<uint64_t>(t.seconds()) * 1000000000ull + t.nanosec();
}

// Prints each sample as its JSON line (stdout); a sample whose bytes do not decode is reported
// on stderr (the decoder's CdrError: the byte and what is wrong) and skipped.
class EchoListener final : public dds::DataReaderListener {
 public:
  EchoListener(const std::string& wire, const trace::SampleDecoder& decoder, const EchoOptions& o)
      : wire_(wire), channel_(trace::channel_topic_from_wire(wire)), decoder_(decoder), options_(o) {}

  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(mutex_);  // one listener call at a time: sample_ is reused
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++received_;
      if (options_.hz || (options_.count > 0 && printed_ >= options_.count)) continue;
      // The meta fields as the recorder stores them (recorder.cpp), so a line matches trace cat's.
      const trace::SampleMeta meta{channel_, to_ns(info.reception_timestamp), to_ns(info.source_timestamp),
                                   info.sample_identity.sequence_number().low};
      std::string json;
      try {
        json = decoder_.decode(sample_.owned.data(), sample_.owned.size(), static_cast<uint32_t>(std::max(0, options_.max_items)));
      } catch (const trace::cdr::CdrError& e) {
        ++skipped_;
        std::cerr << "ajar echo: " << wire_ << ": sample " << meta.sequence << " (" << sample_.owned.size()
                  << " bytes) does not decode as " << decoder_.root() << ": " << e.what()
                  << "; skipped (is the writer's type really this one?)" << std::endl;
        continue;
      }
      std::cout << trace::sample_json_line_with_data(meta, json) << std::endl;
      ++printed_;
    }
  }

  std::atomic<int> received_{0};  // every valid sample, printed or not
  std::atomic<int> printed_{0};
  std::atomic<int> skipped_{0};   // bytes that did not decode

 private:
  std::string wire_;
  std::string channel_;
  const trace::SampleDecoder& decoder_;
  EchoOptions options_;
  std::mutex mutex_;
  trace::RawSample sample_;
};

// The reader's QoS from what the writer offers: reliable, transient local and exclusive where it
// is, so late samples of latched topics (observations, events) are shown too.
dds::DataReaderQos reader_qos(const runtime::EndpointInfo& writer) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = writer.reliability == "RELIABLE" ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = writer.durability == "TRANSIENT_LOCAL" ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.ownership().kind = writer.ownership == "EXCLUSIVE" ? dds::EXCLUSIVE_OWNERSHIP_QOS : dds::SHARED_OWNERSHIP_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 50;
  return qos;
}

}  // namespace

int echo(const BusOptions& bus_options, const EchoOptions& options) {
  const std::string wire = runtime::wire_topic_name(options.topic);
  BusOptions bus = bus_options;
  runtime::NetworkPlan plan;
  if (const int error = join_plan(bus, plan); error != 0) return error;
  runtime::GraphMonitor graph(static_cast<uint32_t>(bus.domain), "ajar_echo", plan);
  if (!graph.wait_for_writer(wire, std::chrono::milliseconds(static_cast<int>(bus.wait_s * 1000)))) {
    std::cerr << "no writer on '" << wire << "' (domain " << bus.domain << ") within " << bus.wait_s
              << " s: is the component running, on this domain? (`ajar topics` lists what is there)\n";
    return 1;
  }
  const auto writer = *graph.first_writer(wire);
  const trace::KnownSchema* known = trace::find_known_schema(writer.type);
  if (known == nullptr) {
    std::cerr << "ajar echo: type '" << writer.type << "' of '" << wire << "' has no IDL schema in ajar "
              << "(ajar knows the types of idl/msg), so its samples cannot be decoded: add its .idl to idl/msg "
              << "and idl/CMakeLists.txt and rebuild, or `ajar record` the topic (it stores any type's bytes) "
              << "and look at them with `ajar trace cat`\n";
    return 1;
  }
  const trace::SampleDecoder decoder(known->idl_name, known->idl);
  if (!decoder.has_schema()) {  // the schema table is generated from idl/msg: a build problem
    std::cerr << "ajar echo: the built-in schema of '" << known->idl_name << "' does not parse: "
              << decoder.schema_error() << " (a bug of components/trace/tools/schema_bundle.cpp?)\n";
    return 1;
  }
  // The largest sample when the type is bounded, as the recorder does (data sharing needs it).
  uint32_t max_size = 0;
  const int64_t bound = trace::idl::max_cdr_size(*decoder.schema(), known->idl_name);
  if (bound > 0 && bound < (int64_t{1} << 31)) max_size = static_cast<uint32_t>(bound + 4);

  auto* p = graph.raw();
  dds::TypeSupport support(new trace::RawPayloadType(writer.type, max_size));
  if (support.register_type(p) != ReturnCode_t::RETCODE_OK) {
    std::cerr << "ajar echo: cannot register type '" << writer.type << "' for '" << wire << "'\n";
    return 1;
  }
  dds::Topic* topic = p->create_topic(wire, writer.type, dds::TOPIC_QOS_DEFAULT);
  dds::Subscriber* sub = p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  EchoListener listener(wire, decoder, options);
  dds::DataReader* reader = topic && sub ? sub->create_datareader(topic, reader_qos(writer), &listener) : nullptr;
  if (reader == nullptr) {
    std::cerr << "ajar echo: cannot subscribe to '" << wire << "' (type " << writer.type << ")\n";
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  int last_count = 0;
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // Ctrl-C, --count and --hz are polled
    const int n = listener.received_.load();
    if (!options.hz && options.count > 0 && listener.printed_.load() >= options.count) break;
    const auto now = std::chrono::steady_clock::now();
    if (options.hz && now - last >= std::chrono::seconds(1)) {
      const double dt = std::chrono::duration<double>(now - last).count();
      std::cout << wire << ": " << (n - last_count) / dt << " Hz (" << n << " samples)" << std::endl;
      last = now;
      last_count = n;
    }
    if (options.duration_s > 0 && now - start >= std::chrono::duration<double>(options.duration_s)) break;
  }
  reader->set_listener(nullptr);
  sub->delete_datareader(reader);
  p->delete_subscriber(sub);
  p->delete_topic(topic);
  if (const int skipped = listener.skipped_.load()) {
    std::cerr << "ajar echo: " << skipped << " of " << listener.received_.load() << " samples on '" << wire
              << "' did not decode (above)\n";
  }
  return 0;
}

}  // namespace ajar::cli

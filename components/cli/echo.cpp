#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "inspect.hpp"

namespace ajar::msgs { void register_all_type_objects(); }

namespace ajar::cli {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;
using types::DynamicData;
using types::DynamicType_ptr;
using types::MemberId;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

/// Prints DynamicData as indented YAML-like text; long arrays are elided after `max_items`.
class Printer {
 public:
  explicit Printer(int max_items) : max_items_(max_items) {}

  void struct_fields(DynamicData* d, const DynamicType_ptr& t, int indent, std::ostream& out) const {
    std::map<MemberId, types::DynamicTypeMember*> members;
    t->get_all_members(members);
    for (const auto& [id, m] : members) {
      out << std::string(indent, ' ') << m->get_name() << ':';
      value(d, id, m->get_descriptor()->get_type(), indent, out);
    }
  }

 private:
  static DynamicType_ptr resolve(DynamicType_ptr t) {
    while (t && t->get_kind() == types::TK_ALIAS) t = t->get_descriptor()->get_base_type();
    return t;
  }

  void value(DynamicData* d, MemberId id, DynamicType_ptr t, int indent, std::ostream& out) const {
    t = resolve(t);
    switch (t->get_kind()) {
      case types::TK_STRUCTURE: {
        out << '\n';
        DynamicData* inner = d->loan_value(id);
        if (inner) {
          struct_fields(inner, t, indent + 2, out);
          d->return_loaned_value(inner);
        }
        return;
      }
      case types::TK_ARRAY:
      case types::TK_SEQUENCE: {
        DynamicData* seq = d->loan_value(id);
        if (!seq) { out << " ?\n"; return; }
        const DynamicType_ptr elem = resolve(t->get_descriptor()->get_element_type());
        const uint32_t n = seq->get_item_count();
        const bool scalar = elem->get_kind() != types::TK_STRUCTURE;
        if (scalar) {
          out << " [";
          for (uint32_t i = 0; i < n && static_cast<int>(i) < max_items_; ++i) out << (i ? ", " : "") << scalar_text(seq, i, elem);
          if (static_cast<int>(n) > max_items_) out << ", ... (" << n << " items)";
          out << "]\n";
        } else {
          out << '\n';
          for (uint32_t i = 0; i < n && static_cast<int>(i) < max_items_; ++i) {
            out << std::string(indent + 2, ' ') << "- #" << i << '\n';
            DynamicData* item = seq->loan_value(i);
            if (item) {
              struct_fields(item, elem, indent + 4, out);
              seq->return_loaned_value(item);
            }
          }
          if (static_cast<int>(n) > max_items_) out << std::string(indent + 2, ' ') << "... (" << n << " items)\n";
        }
        d->return_loaned_value(seq);
        return;
      }
      default:
        out << ' ' << scalar_text(d, id, t) << '\n';
    }
  }

  static std::string scalar_text(DynamicData* d, MemberId id, const DynamicType_ptr& t) {
    std::ostringstream s;
    switch (t->get_kind()) {
      case types::TK_BOOLEAN: s << (d->get_bool_value(id) ? "true" : "false"); break;
      case types::TK_BYTE: s << static_cast<int>(d->get_byte_value(id)); break;
      case types::TK_INT16: s << d->get_int16_value(id); break;
      case types::TK_INT32: s << d->get_int32_value(id); break;
      case types::TK_INT64: s << d->get_int64_value(id); break;
      case types::TK_UINT16: s << d->get_uint16_value(id); break;
      case types::TK_UINT32: s << d->get_uint32_value(id); break;
      case types::TK_UINT64: s << d->get_uint64_value(id); break;
      case types::TK_FLOAT32: s << d->get_float32_value(id); break;
      case types::TK_FLOAT64: s << d->get_float64_value(id); break;
      case types::TK_CHAR8: s << d->get_char8_value(id); break;
      case types::TK_STRING8: s << '"' << d->get_string_value(id) << '"'; break;
      case types::TK_ENUM: s << d->get_enum_value(id); break;
      default: s << "<kind " << static_cast<int>(t->get_kind()) << '>';
    }
    return s.str();
  }

  int max_items_;
};

class EchoListener final : public dds::DataReaderListener {
 public:
  EchoListener(DynamicType_ptr type, const EchoOptions& o) : type_(std::move(type)), options_(o), printer_(o.max_items) {}
  void on_data_available(dds::DataReader* reader) override {
    DynamicData* data = types::DynamicDataFactory::get_instance()->create_data(type_);
    dds::SampleInfo info;
    while (reader->take_next_sample(data, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const int n = ++received_;
      if (!options_.hz && (options_.count == 0 || n <= options_.count)) {
        std::ostringstream out;
        printer_.struct_fields(data, type_, 0, out);
        std::cout << out.str() << "---" << std::endl;
      }
    }
    types::DynamicDataFactory::get_instance()->delete_data(data);
  }
  std::atomic<int> received_{0};

 private:
  DynamicType_ptr type_;
  EchoOptions options_;
  Printer printer_;
};

}  // namespace

int echo(const BusOptions& bus, const EchoOptions& options) {
  ajar::msgs::register_all_type_objects();
  const std::string wire = runtime::wire_topic_name(options.topic);
  runtime::GraphMonitor graph(static_cast<uint32_t>(bus.domain), "ajar_echo");
  if (!graph.wait_for_writer(wire, std::chrono::milliseconds(static_cast<int>(bus.wait_s * 1000)))) {
    std::cerr << "no writer on '" << wire << "' (domain " << bus.domain << ") within " << bus.wait_s
              << " s: is the component running, on this domain? (`ajar topics` lists what is there)\n";
    return 1;
  }
  const auto writer = *graph.first_writer(wire);
  auto* factory = types::TypeObjectFactory::get_instance();
  // fastddsgen registers TypeObjects under the IDL name (pkg::msg::Name); -typeros2 only renames
  // the wire type (pkg::msg::dds_::Name_).
  std::string idl_name = writer.type;
  if (const auto pos = idl_name.find("::dds_::"); pos != std::string::npos) {
    idl_name.erase(pos, 6);
    if (!idl_name.empty() && idl_name.back() == '_') idl_name.pop_back();
  }
  const types::TypeIdentifier* id = factory->get_type_identifier(idl_name, true);
  const types::TypeObject* obj = factory->get_type_object(idl_name, true);
  if (id == nullptr || obj == nullptr) {
    std::cerr << "type '" << writer.type << "' of '" << wire << "' is not one ajar was built with; "
              << "`ajar record` can still store it\n";
    return 1;
  }
  DynamicType_ptr type = factory->build_dynamic_type(writer.type, id, obj);
  dds::TypeSupport support(new types::DynamicPubSubType(type));
  auto* p = graph.raw();
  support.register_type(p, writer.type);
  dds::Topic* topic = p->create_topic(wire, writer.type, dds::TOPIC_QOS_DEFAULT);
  dds::Subscriber* sub = p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  // Match what the writer offers: reliable and transient-local where it does, so late samples of
  // latched topics (observations, events) are shown too.
  qos.reliability().kind = writer.reliability == "RELIABLE" ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = writer.durability == "TRANSIENT_LOCAL" ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 50;
  EchoListener listener(type, options);
  dds::DataReader* reader = sub->create_datareader(topic, qos, &listener);
  if (reader == nullptr) {
    std::cerr << "cannot subscribe to '" << wire << "'\n";
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  int last_count = 0;
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const int n = listener.received_.load();
    if (!options.hz && options.count > 0 && n >= options.count) break;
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
  return 0;
}

}  // namespace ajar::cli

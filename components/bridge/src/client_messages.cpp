// What a Foxglove client sends the bridge: subscriptions, client channels and their samples, and
// the status messages that answer bad input and refusals (bridge.hpp says the rules).
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "ajar/trace/cdr.hpp"
#include "ajar/trace/topic_names.hpp"
#include "bridge_impl.hpp"

namespace ajar::bridge {

namespace {

// A visitor that only walks: decoding a client's sample in full is the check that it is one.
class Walk final : public trace::cdr::Visitor {
  bool primitive_block(trace::idl::Prim, const uint8_t*, uint32_t, bool) override { return true; }
};

}  // namespace

void Bridge::Impl::on_message(Handle h, Server::message_ptr m) {
  auto it = clients_.find(h);
  if (it == clients_.end()) return;
  // Nothing a client sends may end the bridge: whatever throws is said back to it.
  try {
    if (m->get_opcode() == websocketpp::frame::opcode::text) {
      on_text(h, it->second, m->get_payload());
    } else {
      on_binary(h, it->second, m->get_payload());
    }
  } catch (const std::exception& e) {
    bad_input(h, it->second, e.what());
  }
}

void Bridge::Impl::on_text(Handle h, Client& c, const std::string& text) {
  ws::ClientText m;
  try {
    m = ws::parse_client_text(text);
  } catch (const ws::ProtocolError& e) {
    bad_input(h, c, e.what());
    return;
  }
  for (const auto& e : m.errors) bad_input(h, c, e);
  switch (m.op) {
    case ws::ClientText::Op::kSubscribe:
      for (const auto& s : m.subscriptions) subscribe(h, c, s);
      break;
    case ws::ClientText::Op::kUnsubscribe:
      for (uint32_t id : m.ids) unsubscribe(h, c, id);
      break;
    case ws::ClientText::Op::kAdvertise:
      for (const auto& ch : m.channels) advertise_from_client(h, c, ch);
      break;
    case ws::ClientText::Op::kUnadvertise:
      for (uint32_t id : m.ids) {
        if (c.publication_of_channel.erase(id) == 0) bad_input(h, c, "unadvertise: no client channel " + std::to_string(id));
      }
      break;
    case ws::ClientText::Op::kUnsupported:
      bad_input(h, c, "op '" + m.op_name + "' is not supported by this server (capabilities: clientPublish)");
      break;
  }
}

void Bridge::Impl::subscribe(Handle h, Client& c, const ws::Subscription& s) {
  auto ch = channels_.find(s.channel_id);
  if (ch == channels_.end()) {
    bad_input(h, c, "subscribe: no channel " + std::to_string(s.channel_id) + " (see the advertise messages)");
    return;
  }
  if (c.channel_of_subscription.count(s.id)) {
    bad_input(h, c, "subscribe: subscription id " + std::to_string(s.id) + " is in use");
    return;
  }
  if (c.subscription_of_channel.count(s.channel_id)) {
    bad_input(h, c, "subscribe: channel " + std::to_string(s.channel_id) + " is already subscribed");
    return;
  }
  Source* src = source_of(s.channel_id);
  try {
    retain(*src);
  } catch (const std::exception& e) {
    status(h, ws::StatusLevel::kError, "cannot read " + ch->second->info.topic + ": " + e.what());
    return;
  }
  c.channel_of_subscription[s.id] = s.channel_id;
  c.subscription_of_channel[s.channel_id] = s.id;
  ch->second->subscribers += 1;
}

void Bridge::Impl::unsubscribe(Handle h, Client& c, uint32_t subscription_id) {
  auto it = c.channel_of_subscription.find(subscription_id);
  if (it == c.channel_of_subscription.end()) {
    bad_input(h, c, "unsubscribe: no subscription " + std::to_string(subscription_id));
    return;
  }
  const uint32_t channel = it->second;
  c.channel_of_subscription.erase(it);
  c.subscription_of_channel.erase(channel);
  channels_[channel]->subscribers -= 1;
  if (Source* s = source_of(channel)) release(*s);
}

void Bridge::Impl::advertise_from_client(Handle h, Client& c, const ws::Channel& ch) {
  const std::string topic = trace::normalize_topic(ch.topic);
  if (const std::string why = policy_.refusal(topic); !why.empty()) {
    refuse(h, c, why);
    return;
  }
  if (ch.encoding != "cdr") {
    refuse(h, c, "client channel on " + topic + ": encoding '" + ch.encoding + "' is not supported (supportedEncodings: cdr)");
    return;
  }
  if (c.publication_of_channel.count(ch.id)) {
    bad_input(h, c, "advertise: client channel id " + std::to_string(ch.id) + " is in use");
    return;
  }
  const trace::KnownSchema* k = trace::find_known_schema(ch.schema_name);
  const std::string wire = trace::wire_topic_from_name(topic);
  if (k == nullptr) {
    refuse(h, c, "client channel on " + topic + ": schema '" + ch.schema_name +
                     "' is not an ajar type (give the IDL name, e.g. ajar::msg::TaskGoal)");
    return;
  }
  if (auto bus = graph_->type_of(wire); bus && *bus != k->dds_name) {
    refuse(h, c, "client channel on " + topic + ": the bus carries " + *bus + " there, not " + k->idl_name);
    return;
  }
  Publication* p = publication_for(wire, *k);
  if (p == nullptr) {
    refuse(h, c, "client channel on " + topic + ": the bridge could not create its writer");
    return;
  }
  c.publication_of_channel[ch.id] = wire;
  log("client " + c.peer + " may publish " + topic + " (" + k->idl_name + ")");
}

Bridge::Impl::Publication* Bridge::Impl::publication_for(const std::string& wire, const trace::KnownSchema& k) {
  auto it = publications_.find(wire);
  if (it != publications_.end()) return it->second.type == k.dds_name ? &it->second : nullptr;
  Publication p;
  p.topic = trace::channel_topic_from_wire(wire);
  p.type = k.dds_name;
  p.root = k.idl_name;
  p.schema = trace::idl::parse(k.idl);
  trace::register_raw_type(participant_->raw(), p.type, trace::max_serialized_size(p.type));
  dds::Publisher* pub = participant_->publisher();
  dds::DataWriterQos q = pub->get_default_datawriter_qos();
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;  // a late reader gets the newest sample only (bridge.hpp)
  participant_->confine_data_sharing(q);
  p.writer = pub->create_datawriter(participant_->topic(wire, p.type), q);
  if (p.writer == nullptr) return nullptr;
  return &(publications_[wire] = std::move(p));
}

void Bridge::Impl::on_binary(Handle h, Client& c, const std::string& bytes) {
  ws::ClientBinary b;
  try {
    b = ws::parse_client_binary(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  } catch (const ws::ProtocolError& e) {
    bad_input(h, c, e.what());
    return;
  }
  auto it = c.publication_of_channel.find(b.channel_id);
  if (it == c.publication_of_channel.end()) {
    refuse(h, c, "Client Message Data on channel " + std::to_string(b.channel_id) +
                     ", which this client has not advertised (or which was refused): nothing published");
    return;
  }
  Publication& p = publications_.at(it->second);
  try {
    Walk walk;
    trace::cdr::decode(p.schema, p.root, b.payload, b.size, walk);
  } catch (const std::exception& e) {
    refuse(h, c, "sample on " + p.topic + " is not a " + p.root + " in CDR (" + e.what() + "): nothing published");
    return;
  }
  trace::RawSample s;
  s.data = b.payload;
  s.size = static_cast<uint32_t>(b.size);
  if (!p.writer->write(&s)) {  // DataWriter::write(void*) answers bool in Fast DDS 2.9
    status(h, ws::StatusLevel::kError, "writing " + p.topic + " to DDS failed");
    return;
  }
  count([](BridgeStats& st) { ++st.published; });
  log("client " + c.peer + " published " + p.topic + " (" + std::to_string(b.size) + " bytes)");
}

void Bridge::Impl::send_text(Handle h, const std::string& text) {
  websocketpp::lib::error_code ec;
  server_.send(h, text, websocketpp::frame::opcode::text, ec);
}

void Bridge::Impl::status(Handle h, ws::StatusLevel level, const std::string& message) {
  send_text(h, ws::status_json(level, message));
}

void Bridge::Impl::refuse(Handle h, Client& c, const std::string& message) {
  count([](BridgeStats& s) { ++s.refused; });
  log("client " + c.peer + ": " + message);
  status(h, ws::StatusLevel::kError, message);
}

void Bridge::Impl::bad_input(Handle h, Client& c, const std::string& message) {
  count([](BridgeStats& s) { ++s.bad_input; });
  log("client " + c.peer + ": " + message);
  status(h, ws::StatusLevel::kError, message);
}

}  // namespace ajar::bridge

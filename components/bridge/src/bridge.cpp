#include "ajar/bridge/bridge.hpp"

#include <chrono>
#include <map>
#include <mutex>
#include <set>

// websocketpp on Debian's standalone asio (libasio-dev), not Boost.
#define ASIO_STANDALONE
#include <asio.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "ajar/bridge/protocol.hpp"
#include "ajar/bridge/publish_policy.hpp"
#include "ajar/bridge/views.hpp"
#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/cdr.hpp"
#include "ajar/trace/error.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/raw_reader.hpp"
#include "ajar/trace/schemas.hpp"
#include "ajar/trace/topic_names.hpp"

namespace ajar::bridge {

namespace dds = eprosima::fastdds::dds;
using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

namespace {

// A client's text message larger than this is refused by websocketpp (closes with 1009): the
// bridge reads only small JSON and task samples.
constexpr size_t kMaxClientMessage = 1u << 20;
// Samples handed from DDS threads to the socket thread and not yet sent: beyond it the newest are
// dropped at the source (a socket thread that cannot keep up must not grow memory without bound).
constexpr size_t kMaxPendingBytes = 64u << 20;

uint64_t wall_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

// A visitor that only walks: decoding a client's sample in full is the check that it is one.
class Walk final : public trace::cdr::Visitor {
  bool primitive_block(trace::idl::Prim, const uint8_t*, uint32_t, bool) override { return true; }
};

}  // namespace

class Bridge::Impl {
 public:
  explicit Impl(BridgeOptions o);
  ~Impl();
  void run(const std::atomic<bool>& stop);
  uint16_t port() const { return port_; }
  BridgeStats stats() const {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    return stats_;
  }

 private:
  enum class View { kRaw, kImage, kCloud, kMarkers };
  struct Channel {
    ws::Channel info;
    View view = View::kRaw;
    std::atomic<int> subscribers{0};
  };
  // One DDS topic, read while a client subscribes to one of its channels (the topic or a view).
  struct Source {
    std::string wire;
    std::string type;
    std::vector<std::shared_ptr<Channel>> channels;  // fixed once made: DDS threads read it
    std::unique_ptr<trace::RawTopicReader> reader;
    views::CameraFrameViews camera;  // used on the reader's thread only
    bool reported_bad = false;
  };
  struct Client {
    std::string peer;
    std::map<uint32_t, uint32_t> channel_of_subscription;
    std::map<uint32_t, uint32_t> subscription_of_channel;
    std::map<uint32_t, std::string> publication_of_channel;  // client channel id -> wire topic
  };
  struct Publication {
    std::string topic;  // "/task/goal"
    std::string type;   // DDS type name
    std::string root;   // IDL struct
    trace::idl::Schema schema;
    dds::DataWriter* writer = nullptr;
  };

  void log(const std::string& line) const {
    if (options_.log) options_.log(line);
  }
  template <class F>
  void count(F f) {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    f(stats_);
  }
  void tick(const std::atomic<bool>& stop);
  void discover();
  Source* add_source(const std::string& wire, const std::string& type);
  void on_sample(Source& s, const uint8_t* data, size_t size, const trace::RawSampleInfo& info);
  void deliver(uint32_t channel_id, const std::shared_ptr<const std::string>& payload, uint64_t stamp_ns);
  void retain(Source& s);
  void release(Source& s);
  Source* source_of(uint32_t channel_id);

  bool on_validate(Handle h);
  void on_open(Handle h);
  void on_close(Handle h);
  void on_message(Handle h, Server::message_ptr m);
  void on_text(Handle h, Client& c, const std::string& text);
  void on_binary(Handle h, Client& c, const std::string& bytes);
  void subscribe(Handle h, Client& c, const ws::Subscription& s);
  void unsubscribe(Handle h, Client& c, uint32_t subscription_id);
  void advertise_from_client(Handle h, Client& c, const ws::Channel& ch);
  Publication* publication_for(const std::string& wire, const trace::KnownSchema& k);
  void send_text(Handle h, const std::string& text);
  void status(Handle h, ws::StatusLevel level, const std::string& message);
  void refuse(Handle h, Client& c, const std::string& message);
  void bad_input(Handle h, Client& c, const std::string& message);

  BridgeOptions options_;
  PublishPolicy policy_;
  std::set<std::string> wanted_;  // channel topics; empty = all
  std::unique_ptr<runtime::Participant> participant_;
  std::unique_ptr<runtime::GraphMonitor> graph_;

  asio::io_service io_;
  Server server_;
  asio::steady_timer timer_{io_};
  uint16_t port_ = 0;
  std::string session_id_;

  // Socket-thread state.
  std::map<Handle, Client, std::owner_less<Handle>> clients_;
  std::map<std::string, std::unique_ptr<Source>> sources_;  // by wire topic
  std::map<uint32_t, std::shared_ptr<Channel>> channels_;   // by channel id
  std::map<uint32_t, Source*> source_of_channel_;
  std::set<std::string> skipped_types_;
  std::map<std::string, Publication> publications_;  // by wire topic
  uint32_t next_channel_id_ = 1;
  bool stopping_ = false;

  std::atomic<size_t> pending_bytes_{0};
  mutable std::mutex stats_mutex_;
  BridgeStats stats_;
};

Bridge::Impl::Impl(BridgeOptions o) : options_(std::move(o)), policy_(options_.publish) {
  for (const auto& t : options_.topics) wanted_.insert(trace::normalize_topic(t));
  std::error_code ec;
  const asio::ip::address address = asio::ip::make_address(options_.address, ec);
  if (ec) throw BridgeError("'" + options_.address + "' is not an IP address to listen on (e.g. 127.0.0.1, or 0.0.0.0 for every interface)");

  server_.clear_access_channels(websocketpp::log::alevel::all);
  server_.clear_error_channels(websocketpp::log::elevel::all);
  server_.init_asio(&io_);
  server_.set_reuse_addr(true);
  server_.set_max_message_size(kMaxClientMessage);
  server_.set_validate_handler([this](Handle h) { return on_validate(h); });
  server_.set_open_handler([this](Handle h) { on_open(h); });
  server_.set_close_handler([this](Handle h) { on_close(h); });
  server_.set_fail_handler([this](Handle h) { on_close(h); });
  server_.set_message_handler([this](Handle h, Server::message_ptr m) { on_message(h, m); });
  websocketpp::lib::error_code wec;
  server_.listen(asio::ip::tcp::endpoint(address, options_.port), wec);
  if (wec) {
    throw BridgeError("cannot listen on " + options_.address + ":" + std::to_string(options_.port) + ": " +
                      wec.message() + " (another bridge there? choose another --port)");
  }
  server_.start_accept(wec);
  if (wec) throw BridgeError("cannot accept connections: " + wec.message());
  port_ = server_.get_local_endpoint(wec).port();
  session_id_ = std::to_string(wall_ns());
  // On the bus only once listening: a participant named like the bridge means its port is open.
  runtime::ParticipantOptions po;
  po.domain_id = options_.domain_id;
  po.qos_file = options_.qos_file;
  po.name = options_.name;
  po.network = options_.network;
  participant_ = std::make_unique<runtime::Participant>(po);
  graph_ = std::make_unique<runtime::GraphMonitor>(options_.domain_id, options_.name + "_graph", options_.network);
}

Bridge::Impl::~Impl() {
  // Readers first: no DDS callback may post to a socket thread that is gone.
  for (auto& [wire, s] : sources_) s->reader.reset();
  for (auto& [wire, p] : publications_) {
    if (p.writer != nullptr) participant_->publisher()->delete_datawriter(p.writer);
  }
}

void Bridge::Impl::run(const std::atomic<bool>& stop) {
  log("listening on ws://" + options_.address + ":" + std::to_string(port_) + " (" + ws::kSubprotocol +
      "), domain " + std::to_string(options_.domain_id));
  tick(stop);
  server_.run();
}

void Bridge::Impl::tick(const std::atomic<bool>& stop) {
  if (stop.load()) {
    stopping_ = true;
    websocketpp::lib::error_code ec;
    server_.stop_listening(ec);
    for (auto& [h, c] : clients_) server_.close(h, websocketpp::close::status::going_away, "bridge stopping", ec);
    for (auto& [wire, s] : sources_) s->reader.reset();
    // Give the close handshakes a moment, then end the loop whatever is left.
    timer_.expires_after(std::chrono::milliseconds(200));
    timer_.async_wait([this](const std::error_code&) { io_.stop(); });
    return;
  }
  try {
    discover();
  } catch (const std::exception& e) {
    log(std::string("discovery: ") + e.what());
  }
  timer_.expires_after(std::chrono::milliseconds(100));
  timer_.async_wait([this, &stop](const std::error_code& ec) {
    if (!ec) tick(stop);
  });
}

void Bridge::Impl::discover() {
  std::map<std::string, std::string> found;  // wire -> type of its first writer
  for (const runtime::EndpointInfo& e : graph_->endpoints()) {
    if (trace::is_internal_topic(e.topic) || sources_.count(e.topic)) continue;
    const std::string topic = trace::channel_topic_from_wire(e.topic);
    // A topic clients may publish is advertised as soon as it has a reader (the planner's
    // task/goal), so Foxglove has its schema to publish with before anyone wrote one.
    if (!e.is_writer && !policy_.allowed().count(topic)) continue;
    if (!wanted_.empty() && !wanted_.count(topic) && !policy_.allowed().count(topic)) continue;
    found.emplace(e.topic, e.type);
  }
  std::vector<ws::Channel> added;
  for (const auto& [wire, type] : found) {
    if (trace::find_known_schema(type) == nullptr) {
      if (skipped_types_.insert(wire).second) log("not advertised: " + wire + " of type " + type + " (no schema in idl/msg)");
      continue;
    }
    for (const auto& c : add_source(wire, type)->channels) added.push_back(c->info);
  }
  if (added.empty()) return;
  count([&](BridgeStats& s) { s.channels = channels_.size(); });
  const std::string text = ws::advertise_json(added);
  for (auto& [h, c] : clients_) send_text(h, text);
  for (const auto& c : added) log("advertised " + c.topic + " (" + c.schema_name + ")");
}

Bridge::Impl::Source* Bridge::Impl::add_source(const std::string& wire, const std::string& type) {
  const trace::KnownSchema* k = trace::find_known_schema(type);
  auto s = std::make_unique<Source>();
  s->wire = wire;
  s->type = type;
  auto channel = [&](const std::string& topic, const std::string& schema_name, const std::string& schema, View v) {
    auto c = std::make_shared<Channel>();
    c->info.id = next_channel_id_++;
    c->info.topic = topic;
    c->info.encoding = "cdr";
    c->info.schema_name = schema_name;
    c->info.schema = schema;
    c->info.schema_encoding = "omgidl";
    c->view = v;
    s->channels.push_back(c);
    channels_[c->info.id] = c;
    source_of_channel_[c->info.id] = s.get();
  };
  const std::string topic = trace::channel_topic_from_wire(wire);
  channel(topic, k->idl_name, k->idl, View::kRaw);
  if (options_.views && std::string(k->idl_name) == "ajar::msg::CameraFrame") {
    channel("/camera/image", "foxglove::RawImage", views::raw_image_idl(), View::kImage);
    channel("/camera/cloud", "foxglove::PointCloud", views::point_cloud_idl(), View::kCloud);
  }
  if (options_.views && std::string(k->idl_name) == "ajar::msg::DoorObservation") {
    channel("/door/markers", "foxglove::SceneUpdate", views::scene_update_idl(), View::kMarkers);
  }
  Source* raw = s.get();
  sources_[wire] = std::move(s);
  return raw;
}

Bridge::Impl::Source* Bridge::Impl::source_of(uint32_t channel_id) {
  auto it = source_of_channel_.find(channel_id);
  return it == source_of_channel_.end() ? nullptr : it->second;
}

void Bridge::Impl::retain(Source& s) {
  if (s.reader) return;
  std::vector<runtime::EndpointInfo> writers;
  for (const auto& e : graph_->endpoints()) {
    if (e.is_writer && e.topic == s.wire && e.type == s.type) writers.push_back(e);
  }
  Source* src = &s;
  s.reader = std::make_unique<trace::RawTopicReader>(
      *participant_, s.wire, s.type, writers,
      [this, src](const uint8_t* data, size_t size, const trace::RawSampleInfo& info) { on_sample(*src, data, size, info); });
  log("reading " + s.wire);
}

void Bridge::Impl::release(Source& s) {
  for (const auto& c : s.channels) {
    if (c->subscribers.load() > 0) return;
  }
  if (!s.reader) return;
  s.reader.reset();
  log("stopped reading " + s.wire + " (no subscriber left)");
}

// On a DDS thread: make each subscribed channel's payload and hand it to the socket thread.
void Bridge::Impl::on_sample(Source& s, const uint8_t* data, size_t size, const trace::RawSampleInfo& info) {
  const uint64_t stamp = info.reception_ns != 0 ? info.reception_ns : wall_ns();
  bool camera_decoded = false;
  for (const auto& c : s.channels) {
    if (c->subscribers.load() <= 0) continue;
    std::string error;
    auto payload = std::make_shared<std::string>();
    switch (c->view) {
      case View::kRaw:
        payload->assign(reinterpret_cast<const char*>(data), size);
        break;
      case View::kImage:
      case View::kCloud:
        if (!camera_decoded && !s.camera.decode(data, size, error)) break;
        camera_decoded = true;
        *payload = c->view == View::kImage ? s.camera.image() : s.camera.cloud();
        break;
      case View::kMarkers:
        views::door_markers(data, size, *payload, error);
        break;
    }
    if (!error.empty()) {
      if (!s.reported_bad) log(s.wire + ": a sample was not drawn (" + error + ")");
      s.reported_bad = true;
      continue;
    }
    if (pending_bytes_.load() + payload->size() > kMaxPendingBytes) {
      count([](BridgeStats& st) { ++st.dropped; });
      continue;
    }
    pending_bytes_ += payload->size();
    const uint32_t id = c->info.id;
    asio::post(io_, [this, id, payload, stamp] {
      pending_bytes_ -= payload->size();
      deliver(id, payload, stamp);
    });
  }
}

void Bridge::Impl::deliver(uint32_t channel_id, const std::shared_ptr<const std::string>& payload, uint64_t stamp_ns) {
  if (stopping_) return;
  uint64_t sent = 0;
  uint64_t dropped = 0;
  for (auto& [h, c] : clients_) {
    auto it = c.subscription_of_channel.find(channel_id);
    if (it == c.subscription_of_channel.end()) continue;
    websocketpp::lib::error_code ec;
    Server::connection_ptr con = server_.get_con_from_hdl(h, ec);
    if (ec || con->get_state() != websocketpp::session::state::open) continue;
    if (con->get_buffered_amount() > options_.max_queued_bytes) {
      ++dropped;
      continue;
    }
    const std::string frame = ws::message_data(it->second, stamp_ns, reinterpret_cast<const uint8_t*>(payload->data()),
                                               payload->size());
    ec = con->send(frame.data(), frame.size(), websocketpp::frame::opcode::binary);
    if (!ec) ++sent;
  }
  if (sent || dropped) {
    count([&](BridgeStats& s) {
      s.forwarded += sent;
      s.dropped += dropped;
    });
  }
}

bool Bridge::Impl::on_validate(Handle h) {
  Server::connection_ptr con = server_.get_con_from_hdl(h);
  for (const std::string& p : con->get_requested_subprotocols()) {
    if (p == ws::kSubprotocol) {
      con->select_subprotocol(p);
      return true;
    }
  }
  con->set_body(std::string("this server speaks the ") + ws::kSubprotocol + " subprotocol only\n");
  log("refused a connection from " + con->get_remote_endpoint() + ": no " + ws::kSubprotocol + " subprotocol");
  return false;
}

void Bridge::Impl::on_open(Handle h) {
  Server::connection_ptr con = server_.get_con_from_hdl(h);
  Client& c = clients_[h];
  c.peer = con->get_remote_endpoint();
  count([&](BridgeStats& s) { s.clients = clients_.size(); });
  log("client " + c.peer + " connected");
  send_text(h, ws::server_info_json(options_.name, {"clientPublish"}, {"cdr"}, session_id_));
  std::vector<ws::Channel> all;
  for (const auto& [id, ch] : channels_) all.push_back(ch->info);
  send_text(h, ws::advertise_json(all));
}

void Bridge::Impl::on_close(Handle h) {
  auto it = clients_.find(h);
  if (it == clients_.end()) return;
  for (const auto& [channel, sub] : it->second.subscription_of_channel) {
    auto ch = channels_.find(channel);
    if (ch != channels_.end()) ch->second->subscribers -= 1;
    if (Source* s = source_of(channel); s != nullptr && !stopping_) release(*s);
  }
  log("client " + it->second.peer + " left");
  clients_.erase(it);
  count([&](BridgeStats& s) { s.clients = clients_.size(); });
}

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

Bridge::Bridge(BridgeOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Bridge::~Bridge() = default;
uint16_t Bridge::port() const { return impl_->port(); }
void Bridge::run(const std::atomic<bool>& stop) { impl_->run(stop); }
BridgeStats Bridge::stats() const { return impl_->stats(); }

}  // namespace ajar::bridge

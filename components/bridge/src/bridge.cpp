#include <chrono>

#include <fastdds/dds/publisher/Publisher.hpp>

#include "ajar/trace/topic_names.hpp"
#include "bridge_impl.hpp"

// The bus side of the bridge (discovery, raw readers, forwarding) and its connections; what
// clients send is in client_messages.cpp.
namespace ajar::bridge {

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

Bridge::Bridge(BridgeOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Bridge::~Bridge() = default;
uint16_t Bridge::port() const { return impl_->port(); }
void Bridge::run(const std::atomic<bool>& stop) { impl_->run(stop); }
BridgeStats Bridge::stats() const { return impl_->stats(); }

}  // namespace ajar::bridge

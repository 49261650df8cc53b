// Private to components/bridge: the Bridge's implementation, shared by bridge.cpp (the bus side:
// discovery, raw readers, forwarding; connections) and client_messages.cpp (what a client sends:
// subscriptions, client channels, published samples, refusals). Keeps websocketpp and asio out
// of bridge.hpp.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

// websocketpp on Debian's standalone asio (libasio-dev), not Boost.
#define ASIO_STANDALONE
#include <asio.hpp>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "ajar/bridge/bridge.hpp"
#include "ajar/bridge/protocol.hpp"
#include "ajar/bridge/publish_policy.hpp"
#include "ajar/bridge/views.hpp"
#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/raw_reader.hpp"
#include "ajar/trace/schemas.hpp"

namespace ajar::bridge {

namespace dds = eprosima::fastdds::dds;
using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

// A client's text message larger than this is refused by websocketpp (closes with 1009): the
// bridge reads only small JSON and task samples.
inline constexpr size_t kMaxClientMessage = 1u << 20;
// Samples handed from DDS threads to the socket thread and not yet sent: beyond it the newest are
// dropped at the source (a socket thread that cannot keep up must not grow memory without bound).
inline constexpr size_t kMaxPendingBytes = 64u << 20;

inline uint64_t wall_ns() {
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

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

}  // namespace ajar::bridge

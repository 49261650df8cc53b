// The Foxglove WebSocket protocol v1 (subprotocol `foxglove.websocket.v1`), the messages the
// bridge sends and the client messages it reads, without any network or DDS: unit-testable.
// JSON messages carry an `op` field; binary ones start with a 1-byte opcode, integers
// little-endian. Spec: github.com/foxglove/ws-protocol docs/spec.md.
//
// Sent: serverInfo, status, advertise, unadvertise (JSON); Message Data (binary, opcode 0x01:
// uint32 subscription id, uint64 receive time [ns], payload).
// Read: subscribe, unsubscribe, advertise (client channels), unadvertise (JSON); Client Message
// Data (binary, opcode 0x01: uint32 channel id, payload). Anything malformed is a ProtocolError
// whose text says what and where, for a status message back to the client.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ajar::bridge::ws {

inline constexpr char kSubprotocol[] = "foxglove.websocket.v1";

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class StatusLevel : int { kInfo = 0, kWarning = 1, kError = 2 };

// A server channel (Advertise) or a client channel (Client Advertise).
struct Channel {
  uint32_t id = 0;
  std::string topic;            // "/ft/wrench"
  std::string encoding;         // "cdr"
  std::string schema_name;      // "geometry_msgs::msg::WrenchStamped"
  std::string schema;           // self-contained OMG IDL text
  std::string schema_encoding;  // "omgidl"; empty = not sent (client channels may omit it)
};

std::string server_info_json(const std::string& name, const std::vector<std::string>& capabilities,
                             const std::vector<std::string>& supported_encodings, const std::string& session_id);
std::string status_json(StatusLevel level, const std::string& message);
std::string advertise_json(const std::vector<Channel>& channels);
std::string unadvertise_json(const std::vector<uint32_t>& channel_ids);

struct Subscription {
  uint32_t id = 0;
  uint32_t channel_id = 0;
};

// One JSON message from a client. Entries of an array that are malformed are left out and said
// in `errors` (the rest of the message still counts, as the spec's per-entry semantics allow).
struct ClientText {
  enum class Op { kSubscribe, kUnsubscribe, kAdvertise, kUnadvertise, kUnsupported };
  Op op = Op::kUnsupported;
  std::string op_name;
  std::vector<Subscription> subscriptions;  // subscribe
  std::vector<uint32_t> ids;                // unsubscribe: subscription ids; unadvertise: channel ids
  std::vector<Channel> channels;            // advertise
  std::vector<std::string> errors;
};
// Throws ProtocolError for text that is not a JSON object with a string `op`, or a known op
// without its array.
ClientText parse_client_text(const std::string& text);

inline constexpr uint8_t kMessageDataOpcode = 0x01;        // server -> client
inline constexpr uint8_t kClientMessageDataOpcode = 0x01;  // client -> server
inline constexpr size_t kMessageDataHeader = 1 + 4 + 8;
inline constexpr size_t kClientMessageDataHeader = 1 + 4;

// Message Data: opcode, subscription id, receive time [ns], payload.
std::string message_data(uint32_t subscription_id, uint64_t receive_ns, const uint8_t* payload, size_t size);

struct ClientBinary {
  uint32_t channel_id = 0;
  const uint8_t* payload = nullptr;  // into the frame given to parse_client_binary
  size_t size = 0;
};
// Client Message Data. Throws ProtocolError for a frame shorter than its header or with another
// opcode (0x02 service call requests: this server offers no services).
ClientBinary parse_client_binary(const uint8_t* data, size_t size);

}  // namespace ajar::bridge::ws

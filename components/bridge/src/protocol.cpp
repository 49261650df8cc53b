#include "ajar/bridge/protocol.hpp"

#include <cstring>
#include <memory>
#include <sstream>

#include <json/json.h>

namespace ajar::bridge::ws {

namespace {

std::string to_text(const Json::Value& v) {
  Json::StreamWriterBuilder b;
  b["indentation"] = "";
  b["emitUTF8"] = true;
  return Json::writeString(b, v);
}

Json::Value string_array(const std::vector<std::string>& items) {
  Json::Value a(Json::arrayValue);
  for (const auto& s : items) a.append(s);
  return a;
}

// A uint32 field of `entry` (the spec's ids are JSON numbers that fit 32 bits).
bool uint32_field(const Json::Value& entry, const char* name, uint32_t& out) {
  const Json::Value& v = entry[name];
  if (!v.isIntegral() || !v.isUInt()) return false;
  const Json::UInt64 u = v.asUInt64();
  if (u > 0xffffffffull) return false;
  out = static_cast<uint32_t>(u);
  return true;
}

const Json::Value& required_array(const Json::Value& root, const char* name, const std::string& op) {
  const Json::Value& a = root[name];
  if (!a.isArray()) throw ProtocolError("'" + op + "' needs an array '" + name + "'");
  return a;
}

std::string entry_name(const std::string& op, Json::ArrayIndex i) {
  return "'" + op + "' entry " + std::to_string(i);
}

void put_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
void put_u64(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t get_u32(const uint8_t* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

}  // namespace

std::string server_info_json(const std::string& name, const std::vector<std::string>& capabilities,
                             const std::vector<std::string>& supported_encodings, const std::string& session_id) {
  Json::Value v(Json::objectValue);
  v["op"] = "serverInfo";
  v["name"] = name;
  v["capabilities"] = string_array(capabilities);
  if (!supported_encodings.empty()) v["supportedEncodings"] = string_array(supported_encodings);
  v["sessionId"] = session_id;
  return to_text(v);
}

std::string status_json(StatusLevel level, const std::string& message) {
  Json::Value v(Json::objectValue);
  v["op"] = "status";
  v["level"] = static_cast<int>(level);
  v["message"] = message;
  return to_text(v);
}

std::string advertise_json(const std::vector<Channel>& channels) {
  Json::Value v(Json::objectValue);
  v["op"] = "advertise";
  Json::Value a(Json::arrayValue);
  for (const Channel& c : channels) {
    Json::Value e(Json::objectValue);
    e["id"] = c.id;
    e["topic"] = c.topic;
    e["encoding"] = c.encoding;
    e["schemaName"] = c.schema_name;
    e["schema"] = c.schema;
    if (!c.schema_encoding.empty()) e["schemaEncoding"] = c.schema_encoding;
    a.append(e);
  }
  v["channels"] = a;
  return to_text(v);
}

std::string unadvertise_json(const std::vector<uint32_t>& channel_ids) {
  Json::Value v(Json::objectValue);
  v["op"] = "unadvertise";
  Json::Value a(Json::arrayValue);
  for (uint32_t id : channel_ids) a.append(id);
  v["channelIds"] = a;
  return to_text(v);
}

ClientText parse_client_text(const std::string& text) {
  Json::CharReaderBuilder b;
  b["collectComments"] = false;
  b["strictRoot"] = true;
  b["stackLimit"] = 64;  // a deeply nested document is refused, not a stack overflow
  b["rejectDupKeys"] = true;
  std::unique_ptr<Json::CharReader> reader(b.newCharReader());
  Json::Value root;
  std::string errs;
  bool parsed = false;
  try {
    parsed = reader->parse(text.data(), text.data() + text.size(), &root, &errs);
  } catch (const std::exception& e) {  // jsoncpp throws past its stackLimit instead of failing
    errs = e.what();
  }
  if (!parsed) {
    std::string first = errs.substr(0, errs.find('\n'));
    throw ProtocolError("malformed JSON (" + first + ")");
  }
  if (!root.isObject()) throw ProtocolError("a text message must be a JSON object");
  if (!root["op"].isString()) throw ProtocolError("a text message needs a string field 'op'");
  ClientText m;
  m.op_name = root["op"].asString();
  if (m.op_name == "subscribe") {
    m.op = ClientText::Op::kSubscribe;
    const Json::Value& a = required_array(root, "subscriptions", m.op_name);
    for (Json::ArrayIndex i = 0; i < a.size(); ++i) {
      Subscription s;
      if (!a[i].isObject() || !uint32_field(a[i], "id", s.id) || !uint32_field(a[i], "channelId", s.channel_id)) {
        m.errors.push_back(entry_name(m.op_name, i) + " needs unsigned 32-bit 'id' and 'channelId'");
        continue;
      }
      m.subscriptions.push_back(s);
    }
  } else if (m.op_name == "unsubscribe" || m.op_name == "unadvertise") {
    m.op = m.op_name == "unsubscribe" ? ClientText::Op::kUnsubscribe : ClientText::Op::kUnadvertise;
    const char* key = m.op_name == "unsubscribe" ? "subscriptionIds" : "channelIds";
    const Json::Value& a = required_array(root, key, m.op_name);
    for (Json::ArrayIndex i = 0; i < a.size(); ++i) {
      if (!a[i].isIntegral() || !a[i].isUInt() || a[i].asUInt64() > 0xffffffffull) {
        m.errors.push_back(entry_name(m.op_name, i) + " of '" + key + "' is not an unsigned 32-bit number");
        continue;
      }
      m.ids.push_back(static_cast<uint32_t>(a[i].asUInt64()));
    }
  } else if (m.op_name == "advertise") {
    m.op = ClientText::Op::kAdvertise;
    const Json::Value& a = required_array(root, "channels", m.op_name);
    for (Json::ArrayIndex i = 0; i < a.size(); ++i) {
      const Json::Value& e = a[i];
      Channel c;
      if (!e.isObject() || !uint32_field(e, "id", c.id) || !e["topic"].isString() || !e["encoding"].isString() ||
          !e["schemaName"].isString()) {
        m.errors.push_back(entry_name(m.op_name, i) + " needs 'id' (unsigned 32-bit), 'topic', 'encoding' and 'schemaName' (strings)");
        continue;
      }
      c.topic = e["topic"].asString();
      c.encoding = e["encoding"].asString();
      c.schema_name = e["schemaName"].asString();
      if (e["schema"].isString()) c.schema = e["schema"].asString();
      if (e["schemaEncoding"].isString()) c.schema_encoding = e["schemaEncoding"].asString();
      m.channels.push_back(std::move(c));
    }
  }
  return m;
}

std::string message_data(uint32_t subscription_id, uint64_t receive_ns, const uint8_t* payload, size_t size) {
  std::string out(kMessageDataHeader + size, '\0');
  auto* p = reinterpret_cast<uint8_t*>(out.data());
  p[0] = kMessageDataOpcode;
  put_u32(p + 1, subscription_id);
  put_u64(p + 5, receive_ns);
  if (size > 0) std::memcpy(p + kMessageDataHeader, payload, size);
  return out;
}

ClientBinary parse_client_binary(const uint8_t* data, size_t size) {
  if (size < 1) throw ProtocolError("empty binary message (a binary message starts with a 1-byte opcode)");
  if (data[0] != kClientMessageDataOpcode) {
    std::ostringstream s;
    s << "binary opcode 0x" << std::hex << static_cast<int>(data[0])
      << " is not supported (only 0x01 Client Message Data; this server offers no services)";
    throw ProtocolError(s.str());
  }
  if (size < kClientMessageDataHeader) {
    throw ProtocolError("Client Message Data of " + std::to_string(size) + " bytes is shorter than its " +
                        std::to_string(kClientMessageDataHeader) + "-byte header (opcode, uint32 channel id)");
  }
  ClientBinary b;
  b.channel_id = get_u32(data + 1);
  b.payload = data + kClientMessageDataHeader;
  b.size = size - kClientMessageDataHeader;
  return b;
}

}  // namespace ajar::bridge::ws

// libFuzzer target for what a Foxglove client sends the bridge (components/bridge): its JSON text
// messages (protocol.cpp, jsoncpp), its binary frames, and what the bridge draws from bus samples
// (views.cpp: camera/frame and door/observation decoded by the generated types). Anything must
// give a result or a ProtocolError / a refused view, never a crash, a hang or unbounded memory.
// First byte: 0 text message, 1 binary frame, 2 door/observation sample, 3 camera/frame sample.
// Seeds: the client messages of the spec and of bridge_npm/client.cjs, and samples of both types.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "ajar/CameraFrame.h"
#include "ajar/DoorObservation.h"
#include "ajar/bridge/protocol.hpp"
#include "ajar/bridge/publish_policy.hpp"
#include "ajar/bridge/views.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace ws = ajar::bridge::ws;
  if (size < 1) return 0;
  const uint8_t* p = data + 1;
  const size_t n = size - 1;
  std::string error;
  switch (data[0] % 4) {
    case 0:
      try {
        const ws::ClientText m = ws::parse_client_text(std::string(reinterpret_cast<const char*>(p), n));
        static const ajar::bridge::PublishPolicy policy({"task/goal"});
        for (const auto& c : m.channels) (void)policy.refusal(c.topic);
      } catch (const ws::ProtocolError&) {
      }
      break;
    case 1:
      try {
        (void)ws::parse_client_binary(p, n);
      } catch (const ws::ProtocolError&) {
      }
      break;
    case 2: {
      std::string out;
      (void)ajar::bridge::views::door_markers(p, n, out, error);
      break;
    }
    case 3: {
      static ajar::bridge::views::CameraFrameViews views;
      if (views.decode(p, n, error)) {
        (void)views.image();
        (void)views.cloud();
      }
      break;
    }
  }
  return 0;
}

namespace {

std::vector<uint8_t> tagged(uint8_t tag, const std::string& body) {
  std::vector<uint8_t> v{tag};
  v.insert(v.end(), body.begin(), body.end());
  return v;
}

template <class Msg>
std::vector<uint8_t> sample(uint8_t tag, const Msg& m) {
  std::vector<uint8_t> buf(Msg::getMaxCdrSerializedSize() + 64);
  eprosima::fastcdr::FastBuffer fb(reinterpret_cast<char*>(buf.data()), buf.size());
  eprosima::fastcdr::Cdr c(fb, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  c.serialize_encapsulation();
  m.serialize(c);
  buf.resize(c.getSerializedDataLength());
  buf.insert(buf.begin(), tag);
  return buf;
}

}  // namespace

std::vector<std::vector<uint8_t>> ajar_fuzz_seeds() {
  std::vector<std::vector<uint8_t>> out;
  for (const char* text : {
           R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})",
           R"({"op":"unsubscribe","subscriptionIds":[0,1]})",
           R"({"op":"advertise","channels":[{"id":1,"topic":"/task/goal","encoding":"cdr","schemaName":"ajar::msg::TaskGoal","schemaEncoding":"omgidl","schema":"module a { struct B { string c; }; };"}]})",
           R"({"op":"advertise","channels":[{"id":2,"topic":"/arm/equilibrium_point","encoding":"cdr","schemaName":"ajar::msg::EquilibriumPoint"}]})",
           R"({"op":"unadvertise","channelIds":[1]})",
           R"({"op":"getParameters","parameterNames":[],"id":"x"})",
       }) {
    out.push_back(tagged(0, text));
  }
  out.push_back({1, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00});
  ajar::msg::DoorObservation o;
  o.door_normal_W().x(-1);
  o.door_offset(1.2);
  o.X_WH().orientation().w(1);
  o.approach_W().x(1);
  o.handle_type("lever");
  out.push_back(sample(2, o));
  auto f = std::make_unique<ajar::msg::CameraFrame>();
  f->width(16);
  f->height(8);
  f->fx(10);
  f->fy(10);
  for (size_t i = 0; i < 128; ++i) f->depth_mm()[i] = 1000;
  out.push_back(sample(3, *f));
  return out;
}

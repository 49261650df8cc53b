// The Foxglove WebSocket v1 messages the bridge writes and reads (components/bridge protocol.hpp),
// and which topics a client may publish (publish_policy.hpp).
#include <gtest/gtest.h>

#include "ajar/bridge/protocol.hpp"
#include "ajar/bridge/publish_policy.hpp"

namespace ws = ajar::bridge::ws;

TEST(BridgeProtocol, MessageDataIsOpcodeSubscriptionTimeThenPayloadLittleEndian) {
  const uint8_t payload[] = {0x00, 0x01, 0x00, 0x00, 0xaa};
  const std::string f = ws::message_data(0x04030201u, 0x0807060504030201ull, payload, sizeof payload);
  ASSERT_EQ(f.size(), 13u + sizeof payload);
  const auto* b = reinterpret_cast<const uint8_t*>(f.data());
  EXPECT_EQ(b[0], 0x01);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(b[1 + i], i + 1);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(b[5 + i], i + 1);
  EXPECT_EQ(b[13 + 4], 0xaa);
}

TEST(BridgeProtocol, ClientMessageDataShortOrOfAnotherOpcodeIsAnError) {
  const uint8_t good[] = {0x01, 0x05, 0x00, 0x00, 0x00, 0x00, 0x01};
  const ws::ClientBinary b = ws::parse_client_binary(good, sizeof good);
  EXPECT_EQ(b.channel_id, 5u);
  EXPECT_EQ(b.size, 2u);
  EXPECT_THROW(ws::parse_client_binary(good, 0), ws::ProtocolError);
  EXPECT_THROW(ws::parse_client_binary(good, 4), ws::ProtocolError);
  const uint8_t service[] = {0x02, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_THROW(ws::parse_client_binary(service, sizeof service), ws::ProtocolError);
}

TEST(BridgeProtocol, SubscribeAndAdvertiseAreParsedAndBadEntriesSaid) {
  ws::ClientText s = ws::parse_client_text(
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":7},{"id":-1,"channelId":2},{"id":2}]})");
  EXPECT_EQ(s.op, ws::ClientText::Op::kSubscribe);
  ASSERT_EQ(s.subscriptions.size(), 1u);
  EXPECT_EQ(s.subscriptions[0].channel_id, 7u);
  EXPECT_EQ(s.errors.size(), 2u);
  ws::ClientText a = ws::parse_client_text(
      R"({"op":"advertise","channels":[{"id":3,"topic":"/task/goal","encoding":"cdr","schemaName":"ajar::msg::TaskGoal"}]})");
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].topic, "/task/goal");
  EXPECT_EQ(ws::parse_client_text(R"({"op":"getParameters","parameterNames":[]})").op, ws::ClientText::Op::kUnsupported);
}

TEST(BridgeProtocol, MalformedJsonIsAProtocolErrorNeverACrash) {
  for (const char* bad : {"", "{", "not json", "[1,2]", "{\"op\":3}", "{\"op\":\"subscribe\"}",
                          "{\"op\":\"unsubscribe\",\"subscriptionIds\":7}", "{\"op\":\"a\",\"op\":\"b\"}"}) {
    EXPECT_THROW(ws::parse_client_text(bad), ws::ProtocolError) << bad;
  }
  std::string deep(100000, '[');
  EXPECT_THROW(ws::parse_client_text(deep), ws::ProtocolError);
}

TEST(BridgeProtocol, ServerJsonCarriesTheSpecFields) {
  const std::string info = ws::server_info_json("ajar", {"clientPublish"}, {"cdr"}, "1");
  EXPECT_NE(info.find(R"("op":"serverInfo")"), std::string::npos);
  EXPECT_NE(info.find(R"("supportedEncodings":["cdr"])"), std::string::npos);
  ws::Channel c;
  c.id = 4;
  c.topic = "/ft/wrench";
  c.encoding = "cdr";
  c.schema_name = "geometry_msgs::msg::WrenchStamped";
  c.schema = "module m { struct S { \"q\"; }; };";
  c.schema_encoding = "omgidl";
  const std::string adv = ws::advertise_json({c});
  EXPECT_NE(adv.find(R"("schemaEncoding":"omgidl")"), std::string::npos);
  EXPECT_NE(adv.find(R"(\"q\")"), std::string::npos);  // escaped
  EXPECT_NE(ws::status_json(ws::StatusLevel::kError, "x").find(R"("level":2)"), std::string::npos);
}

TEST(BridgePublishPolicy, OnlyListedTopicsAndNeverTheRobotsCommands) {
  ajar::bridge::PublishPolicy p({"task/goal"});
  EXPECT_EQ(p.refusal("task/goal"), "");
  EXPECT_EQ(p.refusal("/task/goal"), "");
  EXPECT_EQ(p.refusal("rt/task/goal"), "");
  for (const char* t : {"arm/equilibrium_point", "/gripper/cmd", "hw/arm/torque_cmd", "sim/truth", "clock", "task/status"}) {
    EXPECT_NE(p.refusal(t), "") << t;
  }
  EXPECT_NE(p.refusal("/arm/equilibrium_point").find("refused"), std::string::npos);
  EXPECT_THROW(ajar::bridge::PublishPolicy({"task/goal", "arm/equilibrium_point"}), std::invalid_argument);
  EXPECT_THROW(ajar::bridge::PublishPolicy({"rt/gripper/cmd"}), std::invalid_argument);
  EXPECT_NE(ajar::bridge::PublishPolicy({}).refusal("task/goal"), "");
}

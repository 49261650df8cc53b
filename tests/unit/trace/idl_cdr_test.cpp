// The IDL parser and CDR decoder against fastddsgen's generated serialisers: a sample serialised
// by the compiled type decodes, from the self-contained schema alone, to the same values.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "ajar/trace/cdr.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/schemas.hpp"
#include "device/KinectFramePubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"
#include "sensor_msgs/JointStatePubSubTypes.h"
#include "sensor_msgs/PointCloud2PubSubTypes.h"

namespace ajar::trace {
namespace {

template <class PubSubT>
std::vector<uint8_t> serialize(typename PubSubT::type& sample) {
  PubSubT type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

idl::Schema schema_of(const std::string& dds_name) {
  const KnownSchema* k = find_known_schema(dds_name);
  EXPECT_NE(k, nullptr) << dds_name;
  return idl::parse(k ? k->idl : "");
}

TEST(KnownSchemas, EveryTypeInIdlMsgIsThereAndParses) {
  ASSERT_GE(known_schemas().size(), 30u);
  for (const KnownSchema& k : known_schemas()) {
    idl::Schema s = idl::parse(k.idl);
    EXPECT_NE(s.find(k.idl_name), nullptr) << k.idl_name;
    EXPECT_EQ(idl_name_from_dds_name(k.dds_name), k.idl_name);
    EXPECT_EQ(std::string(k.idl).find("#include"), std::string::npos) << k.idl_name;
  }
  EXPECT_NE(find_known_schema("device::msg::dds_::RawWrench_"), nullptr);
  EXPECT_NE(find_known_schema("sensor_msgs/msg/PointCloud2"), nullptr);
  EXPECT_EQ(find_known_schema("nope::msg::dds_::Nope_"), nullptr);
}

TEST(CdrDecoder, WrenchStampedMatchesTheCompiledType) {
  geometry_msgs::msg::WrenchStamped w;
  w.header().stamp().sec(12);
  w.header().stamp().nanosec(345);
  w.header().frame_id("ft_sensor");
  w.wrench().force().x(1.5);
  w.wrench().force().z(-9.81);
  w.wrench().torque().y(0.25);
  auto bytes = serialize<geometry_msgs::msg::WrenchStampedPubSubType>(w);
  idl::Schema s = schema_of("geometry_msgs::msg::dds_::WrenchStamped_");
  auto values = cdr::flatten_numbers(s, "geometry_msgs::msg::WrenchStamped", bytes.data(), bytes.size());
  EXPECT_EQ(values.at("header.stamp.sec"), 12);
  EXPECT_EQ(values.at("header.stamp.nanosec"), 345);
  EXPECT_EQ(values.at("wrench.force.x"), 1.5);
  EXPECT_EQ(values.at("wrench.force.z"), -9.81);
  EXPECT_EQ(values.at("wrench.torque.y"), 0.25);
  std::string json = cdr::to_json(s, "geometry_msgs::msg::WrenchStamped", bytes.data(), bytes.size());
  EXPECT_EQ(json,
            "{\"header\":{\"stamp\":{\"sec\":12,\"nanosec\":345},\"frame_id\":\"ft_sensor\"},"
            "\"wrench\":{\"force\":{\"x\":1.5,\"y\":0,\"z\":-9.8100000000000005},"
            "\"torque\":{\"x\":0,\"y\":0.25,\"z\":0}}}");
}

TEST(CdrDecoder, SequencesOfStringsDoublesAndStructs) {
  sensor_msgs::msg::JointState js;
  js.name({"a1", "a2", "a3"});
  js.position({0.1, 0.2, 0.3});
  js.effort({5.0});
  auto bytes = serialize<sensor_msgs::msg::JointStatePubSubType>(js);
  idl::Schema s = schema_of("sensor_msgs::msg::dds_::JointState_");
  auto v = cdr::flatten_numbers(s, "sensor_msgs::msg::JointState", bytes.data(), bytes.size());
  EXPECT_EQ(v.at("position[2]"), 0.3);
  EXPECT_EQ(v.at("effort[0]"), 5.0);
  EXPECT_EQ(v.count("velocity[0]"), 0u);
  std::string json = cdr::to_json(s, "sensor_msgs::msg::JointState", bytes.data(), bytes.size());
  EXPECT_NE(json.find("\"name\":[\"a1\",\"a2\",\"a3\"]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"velocity\":[]"), std::string::npos) << json;

  sensor_msgs::msg::PointCloud2 pc;
  pc.height(1);
  pc.width(2);
  sensor_msgs::msg::PointField f;
  f.name("x");
  f.offset(0);
  f.datatype(7);
  f.count(1);
  pc.fields({f, f});
  pc.point_step(4);
  pc.data(std::vector<uint8_t>(8, 9));
  pc.is_dense(true);
  bytes = serialize<sensor_msgs::msg::PointCloud2PubSubType>(pc);
  s = schema_of("sensor_msgs::msg::dds_::PointCloud2_");
  v = cdr::flatten_numbers(s, "sensor_msgs::msg::PointCloud2", bytes.data(), bytes.size());
  EXPECT_EQ(v.at("fields[1].datatype"), 7);
  EXPECT_EQ(v.at("data[7]"), 9);
  EXPECT_EQ(v.at("is_dense"), 1);
}

TEST(CdrDecoder, LargeFixedArraysArePrintedShortAndSizesMatchFastddsgen) {
  device::msg::TactileRaw t;
  t.sequence_number(7);
  for (size_t i = 0; i < t.counts().size(); ++i) t.counts()[i] = static_cast<uint16_t>(i * 3);
  auto bytes = serialize<device::msg::TactileRawPubSubType>(t);
  idl::Schema s = schema_of("device::msg::dds_::TactileRaw_");
  auto v = cdr::flatten_numbers(s, "device::msg::TactileRaw", bytes.data(), bytes.size());
  EXPECT_EQ(v.at("counts[111]"), 333);
  std::string json = cdr::to_json(s, "device::msg::TactileRaw", bytes.data(), bytes.size(), 4);
  EXPECT_NE(json.find("\"counts\":[0,3,6,9,{\"...\":108}]"), std::string::npos) << json;

  EXPECT_EQ(idl::max_cdr_size(s, "device::msg::TactileRaw") + 4, static_cast<int64_t>(bytes.size()));
  device::msg::KinectFramePubSubType kinect;
  idl::Schema ks = schema_of("device::msg::dds_::KinectFrame_");
  // fastddsgen rounds its type size up to a multiple of 4.
  EXPECT_EQ((idl::max_cdr_size(ks, "device::msg::KinectFrame") + 4 + 3) / 4 * 4, static_cast<int64_t>(kinect.m_typeSize));
  EXPECT_EQ(idl::max_cdr_size(schema_of("sensor_msgs::msg::dds_::JointState_"), "sensor_msgs::msg::JointState"), -1);
}

TEST(CdrDecoder, TruncatedAndForeignSamplesAreErrorsWithAnOffset) {
  geometry_msgs::msg::WrenchStamped w;
  w.header().frame_id("x");
  auto bytes = serialize<geometry_msgs::msg::WrenchStampedPubSubType>(w);
  idl::Schema s = schema_of("geometry_msgs::msg::dds_::WrenchStamped_");
  for (size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(cdr::to_json(s, "geometry_msgs::msg::WrenchStamped", bytes.data(), n), cdr::CdrError) << n;
  }
  auto xcdr2 = bytes;
  xcdr2[1] = 0x07;
  EXPECT_THROW(cdr::to_json(s, "geometry_msgs::msg::WrenchStamped", xcdr2.data(), xcdr2.size()), cdr::CdrError);
  // A string length far past the end.
  auto huge = bytes;
  huge[12] = 0xFF;
  huge[13] = 0xFF;
  huge[14] = 0xFF;
  try {
    cdr::to_json(s, "geometry_msgs::msg::WrenchStamped", huge.data(), huge.size());
    FAIL();
  } catch (const cdr::CdrError& e) {
    EXPECT_EQ(e.offset(), 16u) << e.what();
  }
}

TEST(IdlParser, ErrorsNameLineAndColumn) {
  try {
    idl::parse("module a {\n  struct B {\n    Unknown x;\n  };\n};\n");
    FAIL();
  } catch (const idl::IdlError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 5);
  }
  EXPECT_THROW(idl::parse("struct A { long x[0]; };"), idl::IdlError);
  EXPECT_THROW(idl::parse("struct A { long x "), idl::IdlError);
  idl::Schema s = idl::parse(
      "module m { enum Color { RED, GREEN }; typedef double Vec3[3]; const uint32 N = 2;\n"
      "@final struct P { @key Color c; Vec3 v; string<8> name; sequence<int16, 4> k; unsigned long long big; long arr[N]; }; };");
  const idl::Struct* p = s.find("m::P");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->members.size(), 6u);
  EXPECT_EQ(p->members[1].type.dims, std::vector<uint32_t>{3});
  EXPECT_EQ(p->members[3].type.sequence_bound, 4u);
  EXPECT_EQ(p->members[4].type.base, idl::Prim::kUint64);
  EXPECT_EQ(p->members[5].type.dims, std::vector<uint32_t>{2});
  // enum 4 + 4 pad + 3 doubles 24 + string 4+9 + pad 3 + seq 4 + 8 + pad 4 + 8 + 8 = 80
  EXPECT_EQ(idl::max_cdr_size(s, "m::P"), 80);
}

}  // namespace
}  // namespace ajar::trace

// The bridge's views (components/bridge views.hpp): what they encode decodes with their own IDL
// schemas (trace's schema-driven CDR decoder, the same classic CDR Foxglove's reader expects), with
// the values of the sample they were made from.
#include <gtest/gtest.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "ajar/CameraFrame.h"
#include "ajar/DoorObservation.h"
#include "ajar/bridge/views.hpp"
#include "ajar/trace/cdr.hpp"
#include "ajar/trace/idl.hpp"

namespace {

namespace views = ajar::bridge::views;
namespace cdr = ajar::trace::cdr;

template <class Msg>
std::vector<uint8_t> serialize(const Msg& m) {
  std::vector<uint8_t> buf(Msg::getMaxCdrSerializedSize() + 64);
  eprosima::fastcdr::FastBuffer fb(reinterpret_cast<char*>(buf.data()), buf.size());
  eprosima::fastcdr::Cdr c(fb, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  c.serialize_encapsulation();
  m.serialize(c);
  buf.resize(c.getSerializedDataLength());
  return buf;
}

std::map<std::string, double> numbers(const std::string& idl, const std::string& root, const std::string& bytes) {
  return cdr::flatten_numbers(ajar::trace::idl::parse(idl), root, reinterpret_cast<const uint8_t*>(bytes.data()),
                              bytes.size(), 64);
}

TEST(BridgeViews, CameraFrameBecomesARawImageAndAPointCloudThatDecode) {
  auto frame = std::make_unique<ajar::msg::CameraFrame>();
  frame->width(8);
  frame->height(4);
  frame->fx(4);
  frame->fy(4);
  frame->cx(4);
  frame->cy(2);
  frame->stamp().sec(12);
  frame->X_WC().position().z(1.5);
  frame->X_WC().orientation().w(1);
  frame->depth_mm()[0] = 2000;  // pixel (0, 0) at 2 m: the one point of row 0 on the stride
  frame->rgb()[0] = 200;
  const std::vector<uint8_t> bytes = serialize(*frame);
  views::CameraFrameViews v;
  std::string error;
  ASSERT_TRUE(v.decode(bytes.data(), bytes.size(), error)) << error;
  const auto image = numbers(views::raw_image_idl(), "foxglove::RawImage", v.image());
  EXPECT_EQ(image.at("width"), 8);
  EXPECT_EQ(image.at("step"), 24);
  EXPECT_EQ(image.at("timestamp.sec"), 12);
  const std::string cloud_bytes = v.cloud();
  const auto cloud = numbers(views::point_cloud_idl(), "foxglove::PointCloud", cloud_bytes);
  EXPECT_EQ(cloud.at("point_stride"), 16);
  EXPECT_EQ(cloud.at("pose.position.z"), 1.5);
  // One valid pixel of the 2 x 1 on the stride: 16 bytes of point data, x = (0 - 4) * 2 / 4.
  const std::string json = cdr::to_json(ajar::trace::idl::parse(views::point_cloud_idl()), "foxglove::PointCloud",
                                        reinterpret_cast<const uint8_t*>(cloud_bytes.data()), cloud_bytes.size(), 64);
  EXPECT_NE(json.find("\"red\""), std::string::npos) << json;
  float x = 0;
  std::memcpy(&x, cloud_bytes.data() + cloud_bytes.size() - 16, 4);
  EXPECT_FLOAT_EQ(x, -2.0f);
}

TEST(BridgeViews, BytesThatAreNotACameraFrameAreRefusedNotDrawn) {
  views::CameraFrameViews v;
  std::string error;
  const uint8_t junk[] = {0x00, 0x01, 0x00, 0x00, 1, 2, 3};
  EXPECT_FALSE(v.decode(junk, sizeof junk, error));
  EXPECT_FALSE(error.empty());
  std::string out;
  EXPECT_FALSE(views::door_markers(junk, sizeof junk, out, error));
}

TEST(BridgeViews, DoorObservationBecomesASceneUpdateWithPlaneHandleAndGraspPoint) {
  ajar::msg::DoorObservation o;
  o.status(0);
  o.door_normal_W().x(-1);
  o.door_offset(1.2);  // the plane x = 1.2
  o.X_WH().position().x(1.15);
  o.X_WH().position().z(1.0);
  o.X_WH().orientation().w(1);
  o.grasp_point_W().x(1.15);
  o.grasp_point_W().z(1.0);
  o.approach_W().x(1);
  o.handle_length(0.12);
  o.handle_type("lever");
  o.confidence(0.9);
  const std::vector<uint8_t> bytes = serialize(o);
  std::string out, error;
  ASSERT_TRUE(views::door_markers(bytes.data(), bytes.size(), out, error)) << error;
  const auto n = numbers(views::scene_update_idl(), "foxglove::SceneUpdate", out);
  EXPECT_EQ(n.at("entities[0].cubes[0].pose.position.x"), 1.2);  // the handle projected on the plane
  EXPECT_EQ(n.at("entities[0].cubes[1].size.x"), 0.12);
  EXPECT_EQ(n.at("entities[0].spheres[0].pose.position.z"), 1.0);
  EXPECT_NEAR(n.at("entities[0].arrows[0].pose.position.x"), 1.0, 1e-12);  // 0.15 m before the grasp point
  o.status(1);
  const std::vector<uint8_t> lost = serialize(o);
  ASSERT_TRUE(views::door_markers(lost.data(), lost.size(), out, error));
  const auto d = numbers(views::scene_update_idl(), "foxglove::SceneUpdate", out);
  EXPECT_EQ(d.at("deletions[0].type"), 1);  // ALL
}

}  // namespace

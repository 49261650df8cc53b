// Interop with another DDS vendor: a Cyclone DDS reader using the ROS 2 type name receives the
// geometry_msgs/WrenchStamped an ajar (Fast DDS) writer publishes on rt/ft/wrench, values intact.
#include <gtest/gtest.h>

#include <dds/dds.h>

#include <chrono>
#include <cstdlib>

#include "ajar/runtime/participant.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"
#include "ros2_wrench_stamped.h"
#include "../support/domains.hpp"

namespace {

constexpr uint32_t kDomain = ajar::test::domain::kCycloneInterop;

geometry_msgs::msg::WrenchStamped make_sample(uint32_t i) {
  geometry_msgs::msg::WrenchStamped m;
  m.header().stamp().sec(1700000000 + static_cast<int32_t>(i));
  m.header().stamp().nanosec(123456789);
  m.header().frame_id("ft_sensor");
  m.wrench().force().x(1.5);
  m.wrench().force().y(-2.25);
  m.wrench().force().z(9.81);
  m.wrench().torque().x(0.125);
  m.wrench().torque().y(-0.5);
  m.wrench().torque().z(static_cast<double>(i));
  return m;
}

}  // namespace

TEST(CycloneInterop, CycloneReaderReceivesAjarWrenchStamped) {
  // Both vendors with their default discovery (SPDP multicast on the host's interface, looped
  // back locally): what two unconfigured ROS 2 nodes of different vendors would do. Restricting
  // Cyclone to `lo` does not work, as Fast DDS announces only non-loopback unicast locators.
  ajar::test::domain::Claim claim(ajar::test::domain::kCycloneInterop);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const dds_entity_t participant = dds_create_participant(kDomain, nullptr, nullptr);
  ASSERT_GT(participant, 0) << dds_strretcode(participant);
  const dds_entity_t topic = dds_create_topic(participant, &geometry_msgs_msg_dds__WrenchStamped__desc,
                                              "rt/ft/wrench", nullptr, nullptr);
  ASSERT_GT(topic, 0) << dds_strretcode(topic);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(reader, 0) << dds_strretcode(reader);

  {
    ajar::runtime::ParticipantOptions options;
    options.domain_id = kDomain;
    options.name = "ajar_interop_writer";
    options.qos_file = std::string(AJAR_SOURCE_DIR_DEFAULT) + "/deployments/qos/ajar_qos.xml";
    ajar::runtime::Participant ajar_participant(options);
    // "event": reliable with a history deep enough for all samples, so none is overwritten before
    // Cyclone acknowledges it (Fast DDS's default writer keeps only the last one).
    auto writer = ajar_participant.make_writer<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench", "event");
    ASSERT_TRUE(writer->wait_for_matched(1, std::chrono::seconds(30))) << "Cyclone reader never matched";
    // Matching is seen by each side on its own: a sample written before Cyclone has matched the
    // writer is dropped by its volatile reader (seen under load: 9 of 10). Wait for both sides.
    {
      dds_set_status_mask(reader, DDS_SUBSCRIPTION_MATCHED_STATUS);
      const dds_entity_t matched_ws = dds_create_waitset(participant);
      dds_waitset_attach(matched_ws, reader, 0);
      dds_subscription_matched_status_t st{};
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (dds_get_subscription_matched_status(reader, &st) == DDS_RETCODE_OK && st.current_count < 1 &&
             std::chrono::steady_clock::now() < until) {
        dds_waitset_wait(matched_ws, nullptr, 0, DDS_MSECS(200));
      }
      dds_delete(matched_ws);
      ASSERT_GE(st.current_count, 1u) << "Cyclone's reader never matched the Fast DDS writer";
      dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS);
    }

    const dds_entity_t waitset = dds_create_waitset(participant);
    const dds_entity_t cond = dds_create_readcondition(reader, DDS_ANY_STATE);
    dds_waitset_attach(waitset, cond, 0);

    constexpr uint32_t kSamples = 10;
    for (uint32_t i = 0; i < kSamples; ++i) ASSERT_TRUE(writer->publish(make_sample(i)));

    uint32_t received = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (received < kSamples && std::chrono::steady_clock::now() < deadline) {
      dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(200));
      void* samples[1] = {nullptr};
      dds_sample_info_t infos[1];
      while (dds_take(reader, samples, infos, 1, 1) > 0) {
        if (infos[0].valid_data) {
          const auto* s = static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[0]);
          EXPECT_EQ(s->header.stamp.sec, 1700000000 + static_cast<int32_t>(received));
          EXPECT_EQ(s->header.stamp.nanosec, 123456789u);
          EXPECT_STREQ(s->header.frame_id, "ft_sensor");
          EXPECT_DOUBLE_EQ(s->wrench.force.x, 1.5);
          EXPECT_DOUBLE_EQ(s->wrench.force.y, -2.25);
          EXPECT_DOUBLE_EQ(s->wrench.force.z, 9.81);
          EXPECT_DOUBLE_EQ(s->wrench.torque.x, 0.125);
          EXPECT_DOUBLE_EQ(s->wrench.torque.y, -0.5);
          EXPECT_DOUBLE_EQ(s->wrench.torque.z, static_cast<double>(received));
          ++received;
        }
        dds_return_loan(reader, samples, 1);
      }
    }
    EXPECT_EQ(received, kSamples);
    writer.reset();
  }
  dds_delete(participant);
}

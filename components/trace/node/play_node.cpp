#include "play_node.hpp"

#include <spdlog/spdlog.h>

#include "ajar/runtime/config.hpp"
#include "ajar/trace/topic_names.hpp"

namespace ajar::trace {

std::vector<std::string> replay_topics_for_kind(const std::string& kind) {
  if (kind == "ft_sensor") return {"hw/ft/raw"};
  if (kind == "tactile") return {"hw/tactile/raw"};
  if (kind == "camera") return {"hw/kinect/frame"};
  if (kind == "arm") return {"hw/arm/state", "hw/gripper/state"};
  return {};
}

PlayNode::PlayNode(runtime::NodeContext& ctx) : Node(ctx) {
  const config::Component& c = ctx.component();
  const bool driver_replay = c.kind() != "play";
  if (driver_replay && c.source() != config::SOURCE_REPLAY) {
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() + "' is a " + c.kind() +
                               " without `source: SOURCE_REPLAY`; ajar_play replays only for drivers that say so");
  }
  const config::PlayParameters p = c.has_play() ? c.play() : config::PlayParameters{};
  std::string file = !p.trace().empty() && !driver_replay ? p.trace() : c.trace();
  if (file.empty()) {
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() +
                               "' names no trace (`trace: FILE` or `play { trace: FILE }`)");
  }
  const std::string path = ctx.resolve_path(file);
  ReaderOptions ro;
  ro.verify_crc = false;  // replay trusts the file (`ajar trace check` verifies it): CRCs cost a pass over every byte
  trace_ = std::make_unique<McapReader>(path, ro);
  if (trace_->summary().recovered) ctx.log().warn("{}", trace_->summary().recovery_note);

  PlayOptions o;
  if (driver_replay) {
    o.rate = 1.0;
    std::vector<std::string> topics = replay_topics_for_kind(c.kind());
    if (topics.empty()) {
      o.topic_prefixes = {"/hw/"};
      o.exclude = {"/hw/arm/torque_cmd", "/hw/gripper/cmd", "/hw/base/cmd_vel"};
    }
    for (const auto& t : topics) {
      o.topics.insert(normalize_topic(t));
      o.remap[normalize_topic(t)] = ctx.topic(t);  // the driver's binding of its device topic
    }
    wait_for_readers_s_ = 10;
  } else {
    o.rate = p.as_fast_as_possible() ? 0.0 : (p.rate() > 0 ? p.rate() : 1.0);
    o.loop = p.loop();
    o.start_s = p.start();
    for (const auto& t : p.topics()) o.topics.insert(t);
    for (const auto& t : p.exclude()) o.exclude.insert(t);
    for (const auto& b : c.topics()) {
      if (!b.remap().empty()) o.remap[normalize_topic(b.name())] = b.remap();
    }
    o.clock = p.clock();
    o.clock_rate_hz = p.clock_rate() > 0 ? p.clock_rate() : 1000;
    wait_for_readers_s_ = p.wait_for_readers();
  }
  runtime::ParticipantOptions po;
  po.domain_id = ctx.participant().domain_id();
  po.qos_file = ctx.participant().qos_file();
  po.name = c.name() + (driver_replay ? "_replay" : "");
  po.network = ctx.participant().network();  // on the host of the component it replays for
  participant_ = std::make_unique<runtime::Participant>(po);
  player_ = std::make_unique<Player>(*participant_, *trace_, o);
  if (player_->topics().empty()) {
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() + "': trace " + path +
                               " has none of the topics to replay");
  }
  std::string list;
  for (const auto& t : player_->topics()) list += " " + t;
  ctx.log().info("replaying {} ({:.1f} s):{}", path,
                 (trace_->summary().statistics.message_end_time - trace_->summary().statistics.message_start_time) * 1e-9,
                 list);
}

PlayNode::~PlayNode() { on_deactivate(); }

void PlayNode::on_activate() {
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void PlayNode::on_deactivate() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void PlayNode::run() {
  try {
    if (wait_for_readers_s_ > 0 &&
        !player_->wait_for_readers(std::chrono::milliseconds(static_cast<int64_t>(wait_for_readers_s_ * 1000)))) {
      ctx_.log().warn("not every replayed topic has a reader after {} s; playing anyway", wait_for_readers_s_);
    }
    PlayStats s = player_->run(stop_);
    ctx_.log().info("played {} messages in {:.2f} s", s.messages, s.seconds);
    if (!stop_) ctx_.request_exit(0);
  } catch (const std::exception& e) {
    ctx_.log().error("replay failed: {}", e.what());
    ctx_.request_exit(1);
  }
}

}  // namespace ajar::trace

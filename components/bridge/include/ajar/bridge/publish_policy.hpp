// Which topics a Foxglove client may publish on the bus through the bridge.
//
// Only the topics the deployment or command line lists (`task/goal` by default: a person starts a
// task from Foxglove). The commands that move the robot are never publishable, whatever the list
// says: the arm's and the gripper's (`arm/*`, `gripper/*`), the raw device bus (`hw/*`), the
// emulated world's and the lockstep's (`sim/*`, `clock`). A list naming one of them is refused
// at start (check_publish_topics), a client advertising one is refused with a status message.
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace ajar::bridge {

class PublishPolicy {
 public:
  // `topics` in any spelling ("task/goal", "/task/goal", "rt/task/goal"). Throws
  // std::invalid_argument naming the first topic that may never be published.
  explicit PublishPolicy(const std::vector<std::string>& topics);

  // Why a client may not publish `topic` (any spelling), or "" when it may.
  std::string refusal(const std::string& topic) const;
  // The allowed topics, channel style ("/task/goal").
  const std::set<std::string>& allowed() const { return allowed_; }

  // "/arm/equilibrium_point" and the like: commands to the robot's actuators, world or clock.
  static bool moves_the_robot(const std::string& channel_topic);

 private:
  std::set<std::string> allowed_;
};

}  // namespace ajar::bridge

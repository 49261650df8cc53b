#include "ajar/bridge/publish_policy.hpp"

#include "ajar/trace/topic_names.hpp"

namespace ajar::bridge {

bool PublishPolicy::moves_the_robot(const std::string& t) {
  for (const char* prefix : {"/arm/", "/gripper/", "/hw/", "/sim/"}) {
    if (t.rfind(prefix, 0) == 0) return true;
  }
  return t == "/arm" || t == "/gripper" || t == "/clock";
}

PublishPolicy::PublishPolicy(const std::vector<std::string>& topics) {
  for (const auto& t : topics) {
    const std::string n = trace::normalize_topic(t);
    if (moves_the_robot(n)) {
      throw std::invalid_argument("'" + t + "' may not be published from a Foxglove client: the arm's, the "
                                  "gripper's, the device bus (hw/*), the world's (sim/*) and the clock never are");
    }
    allowed_.insert(n);
  }
}

std::string PublishPolicy::refusal(const std::string& topic) const {
  const std::string n = trace::normalize_topic(topic);
  if (moves_the_robot(n)) {
    return "client publish on " + n + " refused: commands to the arm, gripper, devices, world or clock never "
           "come from a Foxglove client";
  }
  if (allowed_.count(n)) return "";
  std::string list;
  for (const auto& a : allowed_) list += (list.empty() ? "" : ", ") + a;
  return "client publish on " + n + " refused: this bridge lets clients publish only " +
         (list.empty() ? std::string("nothing") : list) + " (ajar bridge --publish, or the deployment's bridge { publish })";
}

}  // namespace ajar::bridge

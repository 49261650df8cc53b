#include "ajar/bridge/options.hpp"

namespace ajar::bridge {

void apply_parameters(const config::BridgeParameters& p, BridgeOptions& o) {
  if (!p.address().empty()) o.address = p.address();
  if (p.port() != 0) o.port = static_cast<uint16_t>(p.port());
  o.topics.assign(p.topics().begin(), p.topics().end());
  if (p.no_client_publish()) {
    o.publish.clear();
  } else if (p.publish_size() > 0) {
    o.publish.assign(p.publish().begin(), p.publish().end());
  }
  o.views = !p.no_views();
}

}  // namespace ajar::bridge

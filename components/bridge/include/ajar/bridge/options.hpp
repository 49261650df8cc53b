// BridgeOptions from a deployment's `bridge { }` parameters (idl/config/bridge.proto), shared by
// the `bridge` component and `ajar bridge --deployment`.
#pragma once

#include "ajar/bridge/bridge.hpp"
#include "config/bridge.pb.h"

namespace ajar::bridge {

// Fills address, port, topics, publish and views of `o` from `p` (the proto's defaults applied).
void apply_parameters(const config::BridgeParameters& p, BridgeOptions& o);

}  // namespace ajar::bridge

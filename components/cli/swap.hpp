// `ajar swap NAME --with NAME2 --deployment FILE [--host H] [--domain N] [--timeout S]`: asks the
// running `ajar launch` of FILE that runs NAME to replace it by the deployment entry NAME2 (a
// spare: listed with `spare: true`, not started at launch), while the rest keeps running.
//
// Over the bus (launch_bus.hpp): a SWAP_REQUEST on launch/control once a launch's reader is
// matched, then waits for the launch's answer on launch/events with the same request_id: SWAP
// (done: NAME2 started, NAME stopped; exit 0) or SWAP_REFUSED (its reason; exit 1). No launch
// within --timeout, or no answer: exit 1, saying so. A bad deployment: exit 2.
// Why the bus and not a FIFO or a signal: the launch that runs NAME may be on another host (a
// multi-host deployment), the world and the monitor must hear of the swap anyway (they read
// launch/events), and the answer comes back on the same path.
#pragma once

#include <string>

namespace ajar::cli {

struct SwapOptions {
  std::string name;        // the running component
  std::string with;        // the deployment entry that replaces it
  std::string deployment;  // the deployment file the launch runs
  std::string host;        // on a multi-host deployment: the host this runs on (its transports)
  int domain = -1;         // >= 0: the launch's --domain
  double timeout_s = 30.0;
};

int swap(const SwapOptions& options);

}  // namespace ajar::cli

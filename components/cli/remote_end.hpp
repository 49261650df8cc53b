// `ajar launch --host H` of a multi-host deployment: the components of until_exit_of that run
// on other hosts, watched over DDS (a participant of this host's network plan, named
// "launch@H"). When one's participant leaves the domain (deleted: the component ended, whatever
// its exit code, which its own host's launch reports), the run is over here too. One that is
// lost (its lease expired: it died, or the network between is cut) is only reported: it may come
// back (a restart, the link returning).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "ajar/runtime/graph.hpp"
#include "config/deployment.pb.h"
#include "launcher.hpp"

namespace ajar::cli {

class RemoteEnd {
 public:
  /// Watches nothing on a single-host launch or when until_exit_of is all on this host.
  RemoteEnd(const ajar::config::Deployment& d, const LaunchOptions& options);
  /// "NAME on host H" of a watched component that has ended, or "".
  std::string ended();

 private:
  struct Watched {
    std::string host;
    bool lost_reported = false;
  };
  std::map<std::string, Watched> watched_;
  std::unique_ptr<ajar::runtime::GraphMonitor> graph_;
};

}  // namespace ajar::cli

// `ajar launch`: runs one host's share of a deployment as child processes.
//
// Each component runs as build/bin/ajar_<kind> --deployment FILE --component NAME. Its stdout and
// stderr lines are printed prefixed with "[name] ". Children are restarted per their restart
// policy; all stop (SIGTERM, then SIGKILL after a grace period) on Ctrl-C, SIGTERM, at the end of
// --duration, when a required component fails for good, or when a component listed in
// until_exit_of exits.
//
// Restarts (RestartPolicy: mode, max_restarts, backoff_seconds): a child that ends and whose policy
// wants it (ON_FAILURE: a non-zero exit or a signal) is started again after backoff_seconds, with
// AJAR_RESTARTS=N in its environment (NodeContext::restarts()), at most max_restarts times (0 =
// unlimited); when it may not, a required component's failure stops all. An until_exit_of
// component that exits ends the run whatever its code; one killed by a signal is restarted first
// when its policy allows (the run did not end, it was interrupted). README "Faults" says what each
// restarted component does about the work it lost.
//
// Hosts (issue 15): with --host only the components of that host start (a component without a
// host runs on the only host; on a deployment of two or more hosts every component must name one,
// and --host is required). When the deployment's discovery is a Discovery Server on this host
// (discovery { mode: SERVER server_host: ... }), the launch starts Debian's fast-discovery-server
// first, as the child "discovery_server", listening on that host's address.
//
// Exit code: 0 clean stop (signal, duration, all components done), the code of the
// until_exit_of component that ended the run, 1 when a required component failed, 2 for a bad
// deployment file (its errors name FILE:LINE:COLUMN).
#pragma once

#include <string>

namespace ajar::cli {

struct LaunchOptions {
  std::string deployment;
  std::string host;         // empty = every component (refused on a multi-host deployment)
  double duration_s = 0;    // 0 = the deployment's duration_seconds, else until stopped
  int domain = -1;          // >= 0 overrides the deployment's domain (tests)
  double grace_s = 5.0;     // SIGTERM to SIGKILL
};

int launch(const LaunchOptions& options);

}  // namespace ajar::cli

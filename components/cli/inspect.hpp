// `ajar topics` and `ajar echo`: look at what is on the bus.
//
// topics: every topic discovered within --wait seconds, with type, writers and readers (by
//   participant name) and the writers' QoS.
// echo: subscribes to a topic under the type name and QoS its writer announced, takes the CDR
//   bytes (trace::RawPayloadType) and prints each sample as one JSON line, decoded from the type's
//   IDL schema exactly as `ajar trace cat` prints a recorded one (ajar/trace/sample_json.hpp; any
//   type of idl/msg; arrays longer than --max-items elided), or with --hz only measures the rate.
//   A type without a schema is refused (exit 1, naming it); a sample that does not decode is
//   reported on stderr and skipped.
#pragma once

#include <string>

#include "ajar/runtime/network.hpp"

namespace ajar::cli {

struct BusOptions {
  int domain = 0;
  double wait_s = 2.0;   // discovery time
  // topics: join as a participant of this deployment's host (its transports and discovery: over
  // a Discovery Server as a super client, which sees every participant); domain from the file
  // unless --domain is given.
  std::string deployment;
  std::string host;
  bool domain_given = false;
};

/// With bus.deployment: the plan of a participant joining that deployment (its host's
/// transports and discovery, DDS-Security as runtime::kToolsIdentity when it has a security block)
/// and its domain unless one was given. 0, or 2 after saying what is wrong on stderr.
int join_plan(BusOptions& bus, runtime::NetworkPlan& plan);

int list_topics(const BusOptions& bus);

struct EchoOptions {
  std::string topic;     // with or without the rt/ prefix
  int count = 0;         // samples to print, then exit; 0 = until Ctrl-C
  bool hz = false;       // print the rate every second instead of samples
  double duration_s = 0; // with --hz: stop after this long
  int max_items = 8;     // array elements printed before eliding (trace cat's --max-array)
};

int echo(const BusOptions& bus, const EchoOptions& options);

}  // namespace ajar::cli

// `ajar topics` and `ajar echo`: look at what is on the bus.
//
// topics: every topic discovered within --wait seconds, with type, writers and readers (by
//   participant name) and the writers' QoS.
// echo: subscribes to a topic with the type its writer announced, decodes samples through the
//   type's TypeObject (any type ajar was built with), prints them (arrays longer than --max-items
//   elided), or with --hz only measures the rate.
#pragma once

#include <string>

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

int list_topics(const BusOptions& bus);

struct EchoOptions {
  std::string topic;     // with or without the rt/ prefix
  int count = 0;         // 0 = until Ctrl-C
  bool hz = false;       // print the rate every second instead of samples
  double duration_s = 0; // with --hz: stop after this long
  int max_items = 8;
};

int echo(const BusOptions& bus, const EchoOptions& options);

}  // namespace ajar::cli

// build/bin/ajar: the one command for running and looking at ajar.
//   ajar launch FILE      run a deployment        ajar topics / echo TOPIC   look at the bus
// Verbs of other parts (record, play, trace, world, kb) are added by their libraries when built.
#include <CLI/CLI.hpp>

#include <cstdlib>

#include "inspect.hpp"
#include "launcher.hpp"
#include "swap.hpp"
#include "verbs.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ajar: door and drawer opening over Fast DDS.\nVerbs:"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help of every verb");

  ajar::cli::LaunchOptions launch;
  auto* l = app.add_subcommand("launch", "run a deployment's components (one host's share with --host)");
  l->add_option("file", launch.deployment, "deployment file (.pbtxt)")->required();
  l->add_option("--host", launch.host, "run only the components of this host");
  l->add_option("--duration", launch.duration_s, "stop after this many seconds");
  l->add_option("--domain", launch.domain, "DDS domain, overriding the deployment's");

  ajar::cli::SwapOptions swap;
  auto* s = app.add_subcommand("swap", "replace a running component of `ajar launch` by another deployment entry (a spare)");
  s->add_option("name", swap.name, "the running component")->required();
  s->add_option("--with", swap.with, "the deployment entry that takes its place")->required();
  s->add_option("--deployment", swap.deployment, "the deployment file the launch runs")->required();
  s->add_option("--host", swap.host, "multi-host deployment: the host this runs on");
  s->add_option("--domain", swap.domain, "DDS domain, as given to ajar launch --domain");
  s->add_option("--timeout", swap.timeout_s, "seconds to wait for the launch and its answer");

  ajar::cli::BusOptions bus;
  if (const char* d = std::getenv("AJAR_DOMAIN")) bus.domain = std::atoi(d);
  auto* t = app.add_subcommand("topics", "list topics on the bus: type, writers, readers, QoS");
  auto* topics_domain = t->add_option("--domain", bus.domain, "DDS domain (default $AJAR_DOMAIN or 0)");
  t->add_option("--wait", bus.wait_s, "seconds to listen for discovery");
  t->add_option("--deployment", bus.deployment,
                "join as a host of this deployment (its transports, discovery and DDS-Security as ajar_tools)");
  t->add_option("--host", bus.host, "with --deployment: the host this runs on");

  ajar::cli::EchoOptions echo;
  auto* e = app.add_subcommand("echo", "print the samples of a topic, one JSON line each as `ajar trace cat` (any type of idl/msg)");
  e->add_option("topic", echo.topic, "topic, e.g. ft/wrench")->required();
  e->add_option("--count", echo.count, "exit after N samples");
  e->add_flag("--hz", echo.hz, "print the rate every second instead of the samples");
  e->add_option("--duration", echo.duration_s, "stop after this many seconds");
  e->add_option("--max-items", echo.max_items, "array items to print before eliding");
  auto* echo_domain = e->add_option("--domain", bus.domain, "DDS domain (default $AJAR_DOMAIN or 0)");
  e->add_option("--wait", bus.wait_s, "seconds to wait for a writer");
  e->add_option("--deployment", bus.deployment,
                "join as a host of this deployment (its transports, discovery and DDS-Security as ajar_tools)");
  e->add_option("--host", bus.host, "with --deployment: the host this runs on");

  ajar::cli::add_part_verbs(app);

  CLI11_PARSE(app, argc, argv);
  if (l->parsed()) return ajar::cli::launch(launch);
  if (s->parsed()) return ajar::cli::swap(swap);
  if (t->parsed()) {
    bus.domain_given = topics_domain->count() > 0 || std::getenv("AJAR_DOMAIN") != nullptr;
    return ajar::cli::list_topics(bus);
  }
  if (e->parsed()) {
    bus.domain_given = echo_domain->count() > 0 || std::getenv("AJAR_DOMAIN") != nullptr;
    return ajar::cli::echo(bus, echo);
  }
  return ajar::cli::run_part_verb(app);
}

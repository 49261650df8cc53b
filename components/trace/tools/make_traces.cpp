// ajar_trace_synth: writes synthetic device traces (see ajar/trace/synth.hpp).
//   ajar_trace_synth -o FILE [--scenario door|drawer|slip|locked] [--duration S] [--kinect-hz HZ]
//                    [--compression zstd|lz4|none] [--seed N]
// The shipped traces in hw_emulators/traces/ are made by hw_emulators/traces/regenerate.sh.
#include <CLI/CLI.hpp>

#include <iostream>

#include "ajar/trace/synth.hpp"

int main(int argc, char** argv) {
  CLI::App app{"write a synthetic device trace (door, drawer, slip, locked)"};
  std::string out;
  std::string scenario = "door";
  std::string compression = "zstd";
  ajar::trace::SynthOptions o;
  app.add_option("-o,--output", out, "trace to write (.mcap)")->required();
  app.add_option("--scenario", scenario, "door, drawer, slip or locked")->check(CLI::IsMember({"door", "drawer", "slip", "locked"}));
  app.add_option("--duration", o.duration_s, "seconds of data");
  app.add_option("--kinect-hz", o.kinect_hz, "Kinect frames per second (0 = none)");
  app.add_option("--compression", compression, "zstd, lz4 or none")->check(CLI::IsMember({"zstd", "lz4", "none"}));
  app.add_option("--seed", o.seed, "noise seed");
  CLI11_PARSE(app, argc, argv);
  o.scenario = ajar::trace::scenario_from_name(scenario);
  o.compression = ajar::trace::compression_from_name(compression == "none" ? "" : compression);
  try {
    auto s = ajar::trace::write_synthetic_trace(out, o);
    std::cout << out << ": " << s.messages << " messages, " << s.payload_bytes << " payload bytes, " << s.file_bytes
              << " bytes on disk\n";
  } catch (const std::exception& e) {
    std::cerr << "ajar_trace_synth: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

// `ajar report TRACE.mcap -o OUT.html`: one self-contained page (inline SVG, no script, no network)
// for one run, seed 000's figures 9 to 11: the door angle or drawer travel against the goal's
// threshold, F/T forces and torques, commanded (equilibrium) and measured gripper position, the
// phase timeline and the monitor's events as markers, tactile pressure images at key moments.
#pragma once

#include <string>

#include "ajar/eval/trace_series.hpp"

namespace ajar::eval {

std::string trace_page(const TraceSeries& series, const std::string& title);

/// Reads the trace and writes the page; throws std::runtime_error naming the file.
void write_trace_page(const std::string& trace, const std::string& html, const std::string& title = "");

}  // namespace ajar::eval

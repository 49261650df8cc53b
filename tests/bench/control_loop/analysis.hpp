// What bench_control_loop computes from the samples it saw on the bus (no DDS here: plain records
// in, figures out, so the rules below can be read and checked on their own).
//
// Every time is wall time [ns] (CLOCK_REALTIME, one machine): `written` is the DDS source
// timestamp, set by the writer's process when it wrote the sample (Fast DDS on a CLOCK_WALL
// deployment); `received` is when the bench's own reader took it. `stamp` is the sample's header
// stamp: the world's step time for hw/ft/raw, ft/wrench_world (the F/T driver keeps the raw
// stamp) and hw/arm/torque_cmd (the arm keeps the state's stamp, the same step time); for
// arm/equilibrium_point the planner's Clock at the start of its step (NodeContext::run_periodic).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ajar::bench::control_loop {

struct Sample {
  int64_t stamp = 0;     // header stamp [ns]
  int64_t written = 0;   // DDS source timestamp [ns]
  int64_t received = 0;  // taken by the bench [ns]
  uint64_t sequence = 0; // the writer's RTPS sequence number
  uint64_t step = 0;     // hw/arm/torque_cmd: the world step it answers
};

struct Recording {
  std::vector<Sample> raw;     // hw/ft/raw (world, 1 kHz)
  std::vector<Sample> wrench;  // ft/wrench_world (ft_sensor, 1 kHz)
  std::vector<Sample> ep;      // arm/equilibrium_point (planner, its loop rate)
  std::vector<Sample> torque;  // hw/arm/torque_cmd (arm, one per world step)
};

struct Percentiles {
  size_t count = 0;
  double p50 = 0, p99 = 0, max = 0;  // [ms]
};
Percentiles percentiles(std::vector<double> ms);

// The control loop, per raw F/T sample i: the wrench the F/T driver made of it (same stamp); the
// first planner step that began (its EP's stamp) after that wrench had arrived; the first torque
// command the arm wrote after that EP had arrived; latency = the torque's write - the raw's write.
// "Arrived": the bench's own reception of the same sample stands for the planner's and the arm's
// (each a remote reader of the same writer on the same host); `*_at_write` are the same figures
// with the write time as the arrival (no transit at all), the bound on what that choice moves.
struct ControlLoop {
  Percentiles per_sample;          // every raw sample: includes the wait for the planner's next step
  Percentiles per_sample_at_write;
  Percentiles freshest;            // per planner step: its newest raw sample to the torque
  Percentiles freshest_at_write;
  // Medians of the stages [ms] over the per-sample chains.
  double ft_sensor_ms = 0;       // raw written -> wrench written
  double to_planner_step_ms = 0; // wrench written -> the planner's step begins
  double planner_step_ms = 0;    // step begins -> EP written
  double to_arm_torque_ms = 0;   // EP written -> torque written
  size_t raw_without_wrench = 0; // raw samples whose wrench the bench did not see
  size_t unresolved = 0;         // no EP or torque after it within the recording
  double ep_rate_hz = 0, raw_rate_hz = 0;
};
ControlLoop control_loop(const Recording& r);

// The arm's EPC loop on wall time: the intervals between its torque commands' writes (where the
// arm runs its control step: in its hw/arm/state callback, once per world step), for writes the
// bench saw back to back (consecutive sequence numbers). A world step is missed when the arm
// wrote no answer for it (its step number skipped) or wrote it late: after the world had published
// the next step's samples, when the world applies the newest command it has (so that step ran on
// the command before). The world's own pacing (hw/ft/raw writes) is given beside it.
struct EpcLoop {
  Percentiles period;            // [ms]
  Percentiles jitter;            // |period - nominal| [ms]
  Percentiles world_jitter;      // |world step interval - nominal| [ms]
  size_t world_steps = 0;        // steps in the window (from the answered step numbers)
  size_t unanswered = 0, late = 0;
  double missed_percent = 0;     // (unanswered + late) / world_steps
  size_t bench_lost = 0;         // torque commands the bench did not see (sequence gaps), left out
};
EpcLoop epc_loop(const Recording& r, double nominal_ms);

}  // namespace ajar::bench::control_loop

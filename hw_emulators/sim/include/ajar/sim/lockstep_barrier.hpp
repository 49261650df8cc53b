// When may the lockstep world step? The judge of the components' progress reports
// (ajar::msg::LockstepReport on `sim/lockstep`, see ajar/runtime/lockstep_reporter.hpp). No DDS.
//
// The world runs each step k (sim time t = k * dt) in two halves:
//   1. it publishes the clock t; components whose periodic steps or timers are due at t run them;
//      the world waits until ready(t, loops = true): none is due at or before t any more;
//   2. it publishes the samples of step k; drivers answer them (the arm its torque command); the
//      world waits until ready(t, loops = false), then applies the commands and steps.
// and in both halves ready() also asks that every sample any component (the world included) has
// written has been taken by every component that reads its topic: each reader has taken, of each
// writer it has matched, the writer's last sequence number (samples written before a pair matched
// are not owed). So every sample is handled in the half-step it was written in, and a periodic
// step at t sees the samples up to step k - 1 and their consequences, on a loaded machine or an
// idle one. Every pair of a component's writer and another's reader on one topic must be matched
// (both ways) too, so the run cannot begin before discovery has ended.
//
// Exclusive ownership (README "Swapping components and standby drivers"): a reader takes only the
// samples of the strongest writer on a topic whose writers have EXCLUSIVE ownership. A member each
// of whose exclusive writers has a stronger writer of another member on its topic is *outranked*
// (a hot standby while its primary lives; a dead primary once its standby has raised its
// strength): it is not waited for at all (its steps, its readers, its samples), since nobody takes
// its samples and it may be dead. A member that stops being outranked (a standby that took over)
// owes only the samples it writes from then on (what it wrote while outranked was never taken),
// and to each reader only once that reader has taken one of them: until a reader's DDS owner has
// changed (the raised strength comes by discovery traffic) it drops the new owner's samples, and
// a dropped sample would stall the world for good.
// So the world that waits for a dead primary goes on once its standby has taken over, and a
// hot standby is not on the critical path of every step.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ajar/runtime/progress.hpp"

namespace ajar::sim {

class LockstepBarrier {
 public:
  /// `components`: the names the world waits for (the deployment's sim-time components).
  explicit LockstepBarrier(std::vector<std::string> components);

  /// Keeps the latest report of a component; a report from any other is kept aside (it may be
  /// swapped in, replace()) and not waited for (returns false).
  /// One report per name: a restarted component (a new process, new endpoints) replaces the
  /// report of the one that died, so the world, which waited for the dead one's samples and
  /// steps, rejoins it as soon as the new endpoints are matched (README "Faults").
  bool update(runtime::ComponentProgress report);

  /// May the world go on at sim time t_ns? `world` is the world's own endpoints (named "world").
  /// `loops`: also ask that no component's periodic step or timer is due at or before t_ns.
  bool ready(int64_t t_ns, const runtime::EndpointsProgress& world, bool loops) const;

  /// What ready() waits for, one line per reason (names, topics, sim times), for the log and the
  /// timeout's error message; empty when ready.
  std::vector<std::string> waiting_for(int64_t t_ns, const runtime::EndpointsProgress& world, bool loops) const;

  /// The earliest periodic step or timer of any component [ns], runtime::kNoWake when none.
  int64_t earliest_wake() const;

  const std::vector<std::string>& components() const { return names_; }

  /// A swap (`ajar swap FROM --with TO`, launch/events SWAP): the world waits for TO from now on,
  /// no longer for FROM. False when FROM is not a member (then nothing changes).
  bool replace(const std::string& from, const std::string& to);

  /// Members outranked by a stronger exclusive writer of another member (see the header): not
  /// waited for.
  std::vector<std::string> outranked() const;

 private:
  bool is_outranked(const std::string& name) const;
  // Walks every condition; stops at the first failure when `why` is null.
  bool check(int64_t t_ns, const runtime::EndpointsProgress& world, bool loops, std::vector<std::string>* why) const;

  std::vector<std::string> names_;
  std::map<std::string, runtime::ComponentProgress> latest_;  // members and others (swap candidates)
  // An exclusive writer of a member that was outranked and is no longer: the samples it had
  // written then (never taken by anyone) are not owed.
  std::map<runtime::Guid, uint64_t> owed_after_;
};

}  // namespace ajar::sim

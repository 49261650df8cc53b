// Perception against the truth, without DDS or rendering: one observation of a world's closed
// door or drawer scored against the world file's geometry (ajar/sim/world_truth.hpp), and the
// figures of a set of scored rows (config/perception_eval.proto).
// Units: m, degrees where a name says _deg, ms for wall_*. Frame: W (the robot base at start).
#pragma once

#include <string>
#include <vector>

#include "ajar/perception/observation.hpp"
#include "config/perception_eval.pb.h"
#include "config/world.pb.h"

namespace ajar::eval {

/// Fills the truth fields of `row` (fixture, handle type, hinge, distance and view angle from
/// the camera at p_WC / looking along forward_W) from `world` (defaults applied).
void describe_truth(const ajar::config::World& world, const Eigen::Vector3d& p_WC, const Eigen::Vector3d& forward_W,
                    ajar::config::PerceptionRow& row);

/// Fills what perception reported and how right it was: found, type, grip error (grasp point to
/// the true grip segment, as `ajar eval` measures it), normal error, hinge side (doors), door vs
/// drawer. `row` must have its truth fields (describe_truth).
void score_observation(const ajar::config::World& world, const ajar::perception::Observation& obs,
                       ajar::config::PerceptionRow& row);

/// Perception's handle type names against the world's ("pull" is a "pull_handle").
bool same_handle_type(const std::string& world_type, const std::string& seen);

/// Figures of `rows` (rates, p95 of the errors over the found frames, median wall time). With
/// `breakdown`, also per handle type ("door/lever", ...) and per distance band.
ajar::config::PerceptionStats summarize_rows(const std::vector<const ajar::config::PerceptionRow*>& rows,
                                             bool breakdown);

/// The distance band a row falls in ("0.75-1.00 m", ...), for the per-distance table.
std::string distance_band(double distance_m);

}  // namespace ajar::eval

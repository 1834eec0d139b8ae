#pragma once
// Whether a valid scene can be simulated, checked before anything is built: every key is in its
// range (core/scene.cpp), but some combinations of in-range values cannot run (a box too small
// for the neighbour grid once compacted, a restitution no underdamped contact gives, more memory
// than the machine has, more steps than a run can count). Each refusal is one InputError naming
// the scene file and the keys to change.
#include "core/scene.h"

namespace nlgran::dem {

/// The memory a run of `scene` needs at its peak, in bytes (engine, list, measurement, MSD
/// snapshots of the live origins, trajectory frames): an estimate, within a factor ~1.5.
double estimated_run_bytes(const Scene& scene);

/// Throws InputError if `scene` cannot be simulated on this machine.
void check_feasible(const Scene& scene);

}  // namespace nlgran::dem

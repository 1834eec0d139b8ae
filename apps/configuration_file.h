#pragma once
// Configurations in and out (run.initial, nlgran export-config): read one from an nlgran run file
// (a frame of its trajectory, written with measure.trajectory_every > 0) or a LAMMPS data file;
// write one as a LAMMPS data file or as extended XYZ (OVITO, ASE).
#include <string>

#include "core/scene.h"
#include "dem/configuration.h"
#include "dem/simulation.h"

namespace nlgran::apps {

/// The configuration in `path`: an nlgran run file's trajectory frame `frame` (negative: from the
/// end, -1 the last) or, for any other file, a LAMMPS data file (lammps_bridge.h). Every refusal
/// names the file (no trajectory, a frame out of range, a malformed data file).
dem::Configuration read_configuration(const std::string& path, long frame = -1);

/// The configuration a scene starts from (run.initial, relative to the scene file's folder);
/// InputError naming the scene and the key when it cannot be read.
dem::Configuration initial_configuration(const Scene& scene);

/// Start `sim` from the scene's run.initial when it has one (a no-op otherwise): read, then
/// start_from; every refusal names the scene and the key.
void start_from_initial(dem::Simulation& sim, const Scene& scene);

/// Extended XYZ of a configuration: one frame, Lattice (L x the y extent), pbc, Time, and per grain
/// type (0 flowing, 1 bottom wall, 2 top wall), radius, position, velocity and spin.
std::string extended_xyz(const dem::Configuration& c, bool periodic_y);

}  // namespace nlgran::apps

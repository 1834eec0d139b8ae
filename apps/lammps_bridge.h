#pragma once
// The LAMMPS bridge. export_lammps writes a LAMMPS case of a scene (every geometry, the linear and
// the Hertz-Mindlin law) that starts from nlgran's own compacted packing at the start of the drive; import_lammps
// replays the case's dumps through nlgran's own measurement (dem::Simulation::replay: the same
// strips, stresses, MSD, series and results as a run) into a run file that predict, compare and
// study accept (/run attribute engine = "lammps").
//
// The case (DIR): data.lammps (the configuration: id = place + 1, type 1 flowing, 2 bottom wall or
// base, 3 top wall; diameters; velocities), in.lammps, steps.txt (the measurement steps at which
// nlgran samples the profiles and the MSD, so that LAMMPS dumps exactly those: dump_modify every
// v_next), scene.toml (the effective scene), job.slurm (a batch template). LAMMPS writes atoms.dump
// (id x y vx vy omegaz iy) and contacts.dump (per touching pair: ids, force on the first, branch
// x_1 - x_2) at those steps.
//
// The contact law: pair granular hooke with damping tsuji (eta_n = alpha sqrt(m_eff k_n), the same
// form as nlgran's linear law, so e is the same for every pair), alpha(e') = 2 zeta(e) where zeta(e)
// is nlgran's clamped-dashpot ratio (limit_damping: no attraction), tangential linear_history with
// k_t, mu_g and no tangential damping; or hertz + tangential mindlin with nlgran's Hertz alpha.
// Grains are disks (nve/sphere disc, set density/disc). PS: fix nph/sphere on y at P = 1 (nlgran: an affine servo
// of the height) and fix deform xy erate I with remap v (Lees-Edwards). Walled flows: a fixed wall
// is fix freeze, a pressure-controlled wall a fix rigid body free in y only, loaded by fix addforce
// (P_w L over its grains); gravity or the PF drive is fix gravity on the flowing grains.
#include <string>
#include <vector>

#include "core/scene.h"
#include "dem/configuration.h"

namespace nlgran::apps {

struct LammpsExport {
  std::size_t grains = 0;
  double dt = 0;
  std::int64_t warmup_steps = 0, measured_steps = 0, dump_steps = 0;
  double lammps_restitution = 0;  ///< the e' passed to damping tsuji
};

/// Pack and compact the scene with nlgran, start the drive, then write the case into `dir`
/// (created); from the scene's run.initial when it has one. Refuses (InputError) an inclined
/// plane's start_angle.
LammpsExport export_lammps(const Scene& scene, const std::string& dir, int threads);

/// The e' whose Tsuji polynomial alpha(e') equals `alpha` (bisection on [0, 1]).
double tsuji_restitution_for_alpha(double alpha);

/// The LAMMPS data file (atom_style sphere) of a configuration: y periodic (PS: 0..height) or
/// shrink-wrapped around the grains.
std::string lammps_data(const dem::Configuration& c, bool periodic_y, const std::string& title);

/// A LAMMPS data file (atom_style sphere; types 1, 2, 3 as above; Velocities optional) as a
/// configuration in the order flowing, bottom, top. `place_of_id` (optional): the place of
/// each atom id - 1. A one-type file's y is taken from ylo (a periodic cell); walled files keep y.
dem::Configuration read_lammps_data(const std::string& path, std::vector<std::size_t>* place_of_id = nullptr);

/// Stream DIR's dumps through the measurement of `scene` (the scene the case was exported from) and
/// write the run file `output`. Refuses dumps that do not match the case (steps, grains).
void import_lammps(const std::string& dir, const Scene& scene, const std::string& output);

}  // namespace nlgran::apps

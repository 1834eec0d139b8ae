#pragma once
// The LAMMPS bridge (first part: plane shear). export_lammps writes a LAMMPS case of a scene that
// starts from nlgran's own compacted packing; import_lammps streams the case's dumps through
// nlgran's own measurement code (dem::FlowMeasurement) into a run file that predict, compare and
// study accept (/run attribute engine = "lammps").
//
// The case (DIR): data.lammps (the packing: id = nlgran grain id + 1, diameters, the affine start
// velocities), in.lammps, steps.txt (the measurement steps at which nlgran samples the profiles and
// the MSD, so that LAMMPS dumps exactly those: dump_modify every v_next), scene.toml (the
// effective scene), job.slurm (a batch template). LAMMPS writes atoms.dump (id x y vx vy omegaz iy)
// and contacts.dump (per touching pair: ids, force on the first, branch x_1 - x_2) at those steps.
//
// The contact law: pair granular hooke with damping tsuji (eta_n = alpha sqrt(m_eff k_n), the same
// form as nlgran's linear law, so e is the same for every pair), alpha(e') = 2 zeta(e) where zeta(e)
// is nlgran's clamped-dashpot ratio (limit_damping: no attraction), tangential linear_history with
// k_t, mu_g and no tangential damping. Pressure: fix nph/sphere on y at P = 1 (nlgran: an affine
// servo of the height); shear: fix deform xy erate I with remap v (Lees-Edwards).
#include <string>

#include "core/scene.h"

namespace nlgran::apps {

struct LammpsExport {
  std::size_t grains = 0;
  double dt = 0;
  std::int64_t warmup_steps = 0, measured_steps = 0, dump_steps = 0;
  double lammps_restitution = 0;  ///< the e' passed to damping tsuji
};

/// Pack and compact the scene with nlgran, then write the case into `dir` (created). PS only for
/// now: other geometries are refused (InputError).
LammpsExport export_lammps(const Scene& scene, const std::string& dir, int threads);

/// The e' whose Tsuji polynomial alpha(e') equals `alpha` (bisection on [0, 1]).
double tsuji_restitution_for_alpha(double alpha);

/// Stream DIR's dumps through the measurement of `scene` (the scene the case was exported from) and
/// write the run file `output`. Refuses dumps that do not match the case (steps, grains).
void import_lammps(const std::string& dir, const Scene& scene, const std::string& output);

}  // namespace nlgran::apps

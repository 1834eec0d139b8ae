#include "dem/feasibility.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "dem/contact_law.h"
#include "dem/msd_recorder.h"

namespace nlgran::dem {

namespace {
constexpr double kCompactedFraction =
    0.80;                           // phi after the compaction under P_w (0.80-0.82 measured)
constexpr double kListSkin = 0.25;  // Engine::skin, d
constexpr double kMaxSteps = 1e12;  // far beyond any run that can finish; int64-safe
constexpr double kEngineBytesPerGrain = 1500;  // measured peak 1380 B/grain (bench_plane_shear)
constexpr double kMaxCompactionTime = 400;     // t_i, the drivers' cap

double physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 0.0;
}
}  // namespace

double estimated_run_bytes(const Scene& s) {
  const double n = expected_grain_count(s);
  // MSD: a reference y per grain, and each live origin a float y and a 16-bit strip per grain;
  // at most all origins live at once (dem/msd_recorder.h; with the long lags thinned about a third
  // are, but the estimate stays an upper bound)
  const double msd = 8.0 * n + 6.0 * n * double(s.measure.msd_origins);
  double frames = 0;
  if (s.measure.trajectory_every > 0)
    frames = std::floor(s.run.duration / s.measure.trajectory_every) + 1;
  return n * kEngineBytesPerGrain + msd + 40.0 * n * frames;  // frames: x, y, vx, vy, omega
}

void check_feasible(const Scene& s) {
  const std::string& file = s.source_path;
  auto refuse = [&](const std::string& what) { throw InputError(file + ": " + what); };
  std::ostringstream o;
  o.precision(4);

  const double e_min = minimum_restitution(s.grains.contact);
  if (s.grains.restitution < e_min) {
    o << "grains.restitution = " << s.grains.restitution << " is below " << e_min << ", the least the "
      << s.grains.contact << " contact law's dashpot gives (allowed range [" << e_min << ", 1])";
    refuse(o.str());
  }
  // the neighbour grid needs three cells across the box, in PS across its compacted height
  const double cell = (1 + s.grains.polydispersity) + kListSkin;  // 2 a_max + skin (d = 1)
  if (s.box.length < 3 * cell) {
    o << "box.length = " << s.box.length << " is too short for grains of polydispersity "
      << s.grains.polydispersity << ": at least " << 3 * cell << " d (three neighbour cells)";
    refuse(o.str());
  }
  if (s.geometry == Geometry::plane_shear) {
    const double compacted = s.box.height * s.box.packing_fraction / kCompactedFraction;
    if (compacted < 3 * cell) {
      o << "box.height = " << s.box.height
        << " at box.packing_fraction = " << s.box.packing_fraction
        << " compacts to a height of about " << compacted << " d, less than three neighbour cells ("
        << 3 * cell << " d): raise box.height or box.packing_fraction";
      refuse(o.str());
    }
  }
  if (s.geometry != Geometry::inclined_plane && s.box.height < 5) {
    o << "box.height = " << s.box.height << " is below 5 d, the least a " << geometry_key(s.geometry)
      << " flow holds (allowed range [5, 1e5]; only inclined_plane layers may be thinner)";
    refuse(o.str());
  }
  const double n = expected_grain_count(s);
  if (n < 8) {
    o << "box.length x box.height x box.packing_fraction holds about " << n
      << " grains: at least 8 are needed";
    refuse(o.str());
  }
  // steps: compaction (at most 400 t_i), warm-up and measurement over dt
  const double dt = time_step(s);  // as the driver sets it
  const double steps = (kMaxCompactionTime + s.run.warmup + s.run.duration) / dt;
  if (!(steps < kMaxSteps)) {
    o << "run.warmup + run.duration over the time step (run.dt_fraction = " << s.run.dt_fraction
      << " of the collision time at grains.stiffness = " << s.grains.stiffness << ") is " << steps
      << " steps, more than " << kMaxSteps << ": raise run.dt_fraction or shorten the run";
    refuse(o.str());
  }
  const double need = estimated_run_bytes(s), have = physical_memory();
  if (have > 0 && need > 0.8 * have) {
    o << "the run needs about " << need / 1e9 << " GB (" << n
      << " grains from box.length x box.height, " << s.measure.msd_origins
      << " measure.msd_origins";
    if (s.measure.trajectory_every > 0) o << ", trajectory frames every measure.trajectory_every";
    o << "), more than 80% of this machine's " << have / 1e9 << " GB";
    refuse(o.str());
  }
  const double strips = s.box.height / s.measure.bin_width;
  if (strips > MsdRecorder::kMaxStrips) {
    o << "box.height / measure.bin_width is " << strips << " strips, more than the " << MsdRecorder::kMaxStrips
      << " the MSD can tell apart: widen measure.bin_width";
    refuse(o.str());
  }
}

}  // namespace nlgran::dem

#include "apps/lammps_bridge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/provenance.h"
#include "core/run_file.h"
#include "core/units.h"
#include "dem/contact_law.h"
#include "dem/flow_measurement.h"
#include "dem/run_phase.h"
#include "dem/simulation.h"
#include "dem/steadiness.h"

namespace nlgran::apps {

namespace {
constexpr int kBlocks = 10;  // as the driver (dem/driver.h)
constexpr double kPressureDamping = 5.0;  // t_i: fix nph/sphere Pdamp

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// What export and import share: the scene's time step, steps and measurement plan.
struct CaseSchedule {
  double dt = 0;
  std::int64_t warm = 0, meas = 0;
  int strips = 1;
  dem::MeasurementPlan plan;
};

CaseSchedule schedule_of(const Scene& scene) {
  CaseSchedule s;
  s.dt = dem::time_step(scene);
  s.warm = std::llround(scene.run.warmup / s.dt);
  s.meas = std::max<std::int64_t>(1, std::llround(scene.run.duration / s.dt));
  s.strips = std::max(1, int(std::lround(scene.box.height / scene.measure.bin_width)));
  s.plan = dem::measurement_plan(scene, s.strips, s.meas, s.dt, kBlocks);
  return s;
}

void require_plane_shear(const Scene& scene) {
  if (scene.geometry != Geometry::plane_shear)
    throw InputError(scene.source_path + ": geometry '" + geometry_key(scene.geometry) +
                     "': the LAMMPS bridge takes plane_shear scenes so far (walled flows and the inclined plane "
                     "are not exported yet)");
  if (scene.grains.contact != "linear")
    throw InputError(scene.source_path + ": grains.contact = \"" + scene.grains.contact +
                     "\": the LAMMPS bridge exports the linear law so far");
  if (scene.measure.cage_events || scene.measure.trajectory_every > 0)
    throw InputError(scene.source_path + ": measure.cage_events and measure.trajectory_every are not imported from LAMMPS yet");
}

/// The measurement steps at which nlgran samples the profiles or the MSD (ascending, from 0).
std::vector<std::int64_t> dump_steps(const CaseSchedule& s, std::size_t grains) {
  dem::FlowMeasurement m(s.plan);
  std::vector<double> y(grains, 0.0);
  std::vector<int> strip(grains, 0);
  std::vector<std::int64_t> steps;
  for (std::int64_t k = 0; k <= s.meas; ++k) {
    const bool sample = k >= 1 && m.is_sample(k);
    const bool msd = m.msd_due(k);
    if (msd) m.add_msd(k, y, strip);
    if (sample || msd) steps.push_back(k);
  }
  return steps;
}
}  // namespace

double tsuji_restitution_for_alpha(double alpha) {
  auto poly = [](double e) {
    return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
           18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
  };
  if (!(alpha > poly(1.0) && alpha < poly(0.0)))
    throw InputError("the damping alpha = " + num(alpha) + " is outside what LAMMPS's Tsuji polynomial gives");
  double lo = 0, hi = 1;  // the polynomial falls from 1.2728 at e = 0 to ~0 at e = 1
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (poly(mid) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

LammpsExport export_lammps(const Scene& scene, const std::string& dir, int threads) {
  require_plane_shear(scene);
  const dem::LinearLaw law = std::get<dem::LinearLaw>(dem::contact_law(scene.grains));
  const CaseSchedule s = schedule_of(scene);
  std::unique_ptr<dem::Simulation> sim = dem::make_simulation(scene, threads);
  sim->prepare();  // nlgran's packing and compaction: both engines start from this state
  const dem::Grains& g = sim->grains();
  const double L = scene.box.length, H = sim->extent();
  const double rate = scene.drive.inertial_number;
  const std::size_t n = g.size();

  LammpsExport out;
  out.grains = n;
  out.dt = s.dt;
  out.warmup_steps = s.warm;
  out.measured_steps = s.meas;
  out.lammps_restitution = tsuji_restitution_for_alpha(2 * law.damping_ratio);
  const std::vector<std::int64_t> steps = dump_steps(s, n);
  out.dump_steps = std::int64_t(steps.size());

  ensure_directory(dir);
  {  // the packing, in grain-id order (LAMMPS id = nlgran id + 1), with the affine start velocities
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[g.id[i]] = i;
    std::ostringstream d;
    d << "LAMMPS data file: nlgran " << NLGRAN_VERSION << " compacted packing of " << scene.name << "\n\n"
      << n << " atoms\n1 atom types\n\n0 " << num(L) << " xlo xhi\n0 " << num(H) << " ylo yhi\n-0.5 0.5 zlo zhi\n"
      << "0 0 0 xy xz yz\n\nAtoms # sphere\n\n";
    for (std::size_t id = 0; id < n; ++id) {
      const std::size_t i = order[id];
      // density: LAMMPS makes the mass of a 3D sphere from it; in.lammps resets it (density/disc 1)
      d << id + 1 << " 1 " << num(2 * g.radius[i]) << " 1 " << num(g.x[i]) << ' ' << num(g.y[i]) << " 0\n";
    }
    d << "\nVelocities\n\n";
    for (std::size_t id = 0; id < n; ++id) {
      const std::size_t i = order[id];
      d << id + 1 << ' ' << num(g.vx[i] + rate * (g.y[i] - 0.5 * H)) << ' ' << num(g.vy[i]) << " 0 0 0 "
        << num(g.omega[i]) << '\n';
    }
    write_text_file(dir + "/data.lammps", "LAMMPS data file", d.str());
  }
  {
    std::ostringstream t;
    for (std::int64_t k : steps) t << k << '\n';
    // LAMMPS deletes a file-style variable once it has read its last line: two steps past the end
    // of the run keep it alive until then
    t << s.meas + 1000000000LL << '\n' << s.meas + 2000000000LL << '\n';
    write_text_file(dir + "/steps.txt", "dump steps", t.str());
  }
  write_text_file(dir + "/scene.toml", "scene", scene.source_text);
  {
    std::ostringstream in;
    in << "# LAMMPS case of the nlgran scene '" << scene.name << "' (plane shear at I = " << num(rate)
       << "), written by nlgran " << NLGRAN_VERSION << " (commit " << build_commit() << ")\n"
       << "# Run: cd THIS_DIR && mpirun -np N lmp -in in.lammps   (override with -var warm STEPS -var meas STEPS)\n"
       << "# Then: nlgran import-lammps THIS_DIR --scene THIS_DIR/scene.toml -o run.h5\n"
       << "# Units: lj with d = rho = P_w = 1 (2D: mass per area, force per length, pressure force/length).\n"
       << "# Contact law: nlgran's linear law. damping tsuji gives eta_n = alpha sqrt(m_eff k_n) for every pair, as\n"
       << "# nlgran; its e' = " << num(out.lammps_restitution) << " is the e whose Tsuji alpha equals nlgran's 2 zeta = "
       << num(2 * law.damping_ratio) << " (the clamped dashpot of e = " << num(scene.grains.restitution)
       << "). nlgran weights the dashpot on a contact's first step (a difference of order dt).\n"
       << "# Pressure: nph/sphere on y at P = 1 (nlgran: an affine servo of the cell height).\n"
       << "variable warm index " << s.warm << "\nvariable meas index " << s.meas << "\n"
       << "units lj\ndimension 2\natom_style sphere\nboundary p p p\ncomm_modify vel yes\nnewton off\n"
       << "read_data data.lammps\nset group all density/disc 1.0\n"
       << "pair_style granular\n"
       << "pair_coeff * * hooke " << num(law.normal_stiffness) << ' ' << num(out.lammps_restitution)
       << " tangential linear_history " << num(law.tangential_stiffness) << " 0.0 " << num(law.friction)
       << " damping tsuji limit_damping\n"
       << "neighbor 0.2 bin\nneigh_modify delay 0 every 1 check yes\n"
       << "atom_modify sort 1000 1.0\n"
       << "timestep " << num(s.dt) << "\n"
       << "fix e2d all enforce2d\n"
       << "compute tdef all temp/deform\n"
       << "fix shear all deform 1 xy erate " << num(rate) << " remap v flip yes\n"
       << "fix press all nph/sphere y 1.0 1.0 " << num(kPressureDamping) << " dilate all disc\n"
       << "fix_modify press temp tdef\n"
       << "thermo 10000\nthermo_style custom step time ly press\n"
       << "run ${warm}\n"
       << "reset_timestep 0\n"
       << "# the measurement: dumps at the steps nlgran samples (steps.txt)\n"
       << "variable fa file steps.txt\nvariable sa equal next(fa)\n"
       << "variable fc file steps.txt\nvariable sc equal next(fc)\n"
       << "compute contact all pair/local fx fy p1 p2 p10 p11 cutoff radius\n"
       << "compute pair all property/local patom1 patom2 cutoff radius\n"
       << "dump atoms all custom 1 atoms.dump id x y vx vy omegaz iy\n"
       << "dump_modify atoms every v_sa sort id format float %.10g\n"
       << "dump contacts all local 1 contacts.dump c_pair[1] c_pair[2] c_contact[1] c_contact[2] c_contact[3] "
          "c_contact[4] c_contact[5] c_contact[6]\n"
       << "dump_modify contacts every v_sc format float %.10g\n"
       << "run ${meas}\n";
    write_text_file(dir + "/in.lammps", "LAMMPS input", in.str());
  }
  {
    std::ostringstream j;
    j << "#!/bin/bash\n# Slurm template for this case: edit the resources, then sbatch job.slurm here.\n"
      << "#SBATCH --job-name=" << scene.name << "\n#SBATCH --ntasks=4\n#SBATCH --time=02:00:00\n"
      << "#SBATCH --output=lammps-%j.out\nset -euo pipefail\ncd \"$SLURM_SUBMIT_DIR\"\n"
      << "srun lmp -in in.lammps -log log.lammps\n"
      << "# then, where nlgran is installed: nlgran import-lammps . --scene scene.toml -o run.h5\n";
    write_text_file(dir + "/job.slurm", "Slurm template", j.str());
  }
  return out;
}

namespace {
/// Reads one LAMMPS dump (custom or local) frame by frame; every refusal names the file and line.
class DumpReader {
 public:
  explicit DumpReader(std::string path) : path_(std::move(path)), in_(path_) {
    if (!in_) throw InputError(path_ + ": cannot open (did LAMMPS run in this folder?)");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  /// The next frame's timestep, box and rows of `columns` numbers; false at the end of the file.
  bool next(std::int64_t& step, double box[3][3], std::vector<double>& rows, std::size_t columns) {
    std::string l;
    if (!get(l)) return false;
    if (l.rfind("ITEM: TIMESTEP", 0) != 0) fail("expected ITEM: TIMESTEP");
    if (!get(l) || std::sscanf(l.c_str(), "%lld", reinterpret_cast<long long*>(&step)) != 1) fail("a timestep");
    if (!get(l) || l.rfind("ITEM: NUMBER OF", 0) != 0) fail("expected ITEM: NUMBER OF ...");
    long long count = 0;
    if (!get(l) || std::sscanf(l.c_str(), "%lld", &count) != 1 || count < 0) fail("a row count");
    if (!get(l) || l.rfind("ITEM: BOX BOUNDS", 0) != 0) fail("expected ITEM: BOX BOUNDS");
    for (int r = 0; r < 3; ++r) {
      box[r][2] = 0;
      if (!get(l) || std::sscanf(l.c_str(), "%lf %lf %lf", &box[r][0], &box[r][1], &box[r][2]) < 2) fail("a box bound");
    }
    if (!get(l) || l.rfind("ITEM: ", 0) != 0) fail("expected the ITEM: line of the columns");
    rows.resize(std::size_t(count) * columns);
    for (long long r = 0; r < count; ++r) {
      if (!get(l)) fail("the frame ends early");
      const char* p = l.c_str();
      for (std::size_t c = 0; c < columns; ++c) {
        char* end = nullptr;
        const double v = std::strtod(p, &end);
        if (end == p || !std::isfinite(v)) fail("expected " + std::to_string(columns) + " finite numbers");
        rows[std::size_t(r) * columns + c] = v;
        p = end;
      }
    }
    return true;
  }

 private:
  bool get(std::string& l) {
    if (!std::getline(in_, l)) return false;
    ++line_;
    return true;
  }
  std::string path_;
  std::ifstream in_;
  long line_ = 0;
};

/// Radii from the case's data file (LAMMPS id order).
std::vector<double> radii_of(const std::string& path, std::size_t& grains) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::string l;
  grains = 0;
  while (std::getline(in, l) && l.rfind("Atoms", 0) != 0)
    if (l.find(" atoms") != std::string::npos) grains = std::size_t(std::atoll(l.c_str()));
  if (grains == 0) throw InputError(path + ": no atom count before the Atoms section");
  std::vector<double> radius(grains, -1.0);
  std::getline(in, l);
  for (std::size_t k = 0; k < grains && std::getline(in, l);) {
    if (l.empty()) continue;
    long long id = 0;
    int type = 0;
    double diameter = 0;
    if (std::sscanf(l.c_str(), "%lld %d %lf", &id, &type, &diameter) != 3 || id < 1 || std::size_t(id) > grains ||
        !(diameter > 0))
      throw InputError(path + ": a bad line in the Atoms section: " + l);
    radius[std::size_t(id - 1)] = diameter / 2, ++k;
  }
  for (double r : radius)
    if (r < 0) throw InputError(path + ": the Atoms section misses grains");
  return radius;
}

/// Wall time and process count of the LAMMPS run (the last "Loop time" line of log.lammps).
void loop_time(const std::string& path, double& seconds, int& procs) {
  std::ifstream in(path);
  std::string l;
  seconds = 0, procs = 0;
  while (std::getline(in, l)) {
    double t = 0;
    int p = 0;
    if (std::sscanf(l.c_str(), "Loop time of %lf on %d procs", &t, &p) == 2) seconds += t, procs = p;
  }
}
}  // namespace

void import_lammps(const std::string& dir, const Scene& scene, const std::string& output) {
  require_plane_shear(scene);
  const CaseSchedule s = schedule_of(scene);
  std::size_t n = 0;
  const std::vector<double> radius = radii_of(dir + "/data.lammps", n);
  const std::vector<std::int64_t> steps = dump_steps(s, n);

  dem::Grains g;
  g.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.set_diameter(i, 2 * radius[i]);
  const double L = scene.box.length;
  dem::FlowMeasurement m(s.plan);
  const bool breathing = scene.measure.msd_frame == "breathing";
  const std::int64_t series_every = std::max<std::int64_t>(m.sample_every(), s.meas / 4000);
  std::map<std::string, std::vector<double>> series;
  std::vector<double> y_by_id(n);
  std::vector<int> strip_by_id(n);
  std::vector<dem::ContactRecord> contacts;
  double msd_reference = 0, extent_sum = 0;
  std::int64_t samples = 0;

  DumpReader atoms(dir + "/atoms.dump"), pairs(dir + "/contacts.dump");
  std::vector<double> rows, crows;
  double box[3][3], cbox[3][3];
  std::size_t frame = 0;
  std::int64_t step = 0, cstep = 0;
  while (atoms.next(step, box, rows, 7)) {
    if (frame >= steps.size() || step != steps[frame])
      atoms.fail("frame at step " + std::to_string(step) + " where the case expects " +
                 (frame < steps.size() ? "step " + std::to_string(steps[frame]) : "no more frames") +
                 " (exported from another scene, or dumped by another in.lammps?)");
    if (rows.size() != 7 * n) atoms.fail("a frame with " + std::to_string(rows.size() / 7) + " atoms for " + std::to_string(n));
    if (!pairs.next(cstep, cbox, crows, 8) || cstep != step)
      pairs.fail("no contact frame for step " + std::to_string(step));
    const double ylo = box[1][0], Ly = box[1][1] - box[1][0];
    if (!(Ly > 0)) atoms.fail("a box of zero height");
    for (std::size_t r = 0; r < n; ++r) {
      const double* a = &rows[7 * r];
      const long long id = std::llround(a[0]);
      if (id < 1 || std::size_t(id) > n) atoms.fail("atom id " + std::to_string(id) + " out of range");
      const std::size_t i = std::size_t(id - 1);
      g.x[i] = a[1], g.y[i] = a[2] - ylo, g.vx[i] = a[3], g.vy[i] = a[4], g.omega[i] = a[5];
      g.image_y[i] = std::int32_t(std::llround(a[6]));
      if (g.y[i] < 0) g.y[i] += Ly, g.image_y[i] -= 1;  // LAMMPS may dump an atom a hair outside
      if (g.y[i] >= Ly) g.y[i] -= Ly, g.image_y[i] += 1;
    }
    // contacts: pairs once (a pair with a ghost atom appears on both processes without newton)
    contacts.clear();
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    double sxy = 0, syy = 0;
    for (std::size_t r = 0; r < crows.size() / 8; ++r) {
      const double* c = &crows[8 * r];
      const long long a = std::llround(c[0]), b = std::llround(c[1]);
      if (a < 1 || b < 1 || std::size_t(a) > n || std::size_t(b) > n) pairs.fail("a pair with an atom id out of range");
      const double fx = c[2] + c[4], fy = c[3] + c[5];
      if (fx == 0 && fy == 0) continue;  // within the cutoff but not touching
      const std::uint32_t ia = std::uint32_t(a - 1), ib = std::uint32_t(b - 1);
      if (!seen.insert({std::min(ia, ib), std::max(ia, ib)}).second) continue;
      contacts.push_back({std::uint32_t(a - 1), std::uint32_t(b - 1), fx, fy, c[6], c[7]});
      sxy += fx * c[7], syy += fy * c[7];
    }
    const std::int64_t k = step;
    if (k >= 1 && m.is_sample(k)) {
      m.add_sample(k, dem::StripGrid{0.0, Ly / s.strips, s.strips, true}, g, contacts, n, 0.0);
      extent_sum += Ly, ++samples;
      if (k % series_every == 0) {
        double kin_yy = 0, kinetic = 0;
        for (std::size_t i = 0; i < n; ++i) {
          kin_yy += g.mass[i] * g.vy[i] * g.vy[i];
          kinetic += 0.5 * g.mass[i] * (g.vx[i] * g.vx[i] + g.vy[i] * g.vy[i]) +
                     0.5 * g.omega[i] * g.omega[i] / g.inv_inertia[i];
        }
        const double area = L * Ly, sigma_yy = (syy + kin_yy) / area;
        series["t"].push_back(double(s.warm + k) * s.dt);
        series["height"].push_back(Ly);
        series["sigma_yy"].push_back(sigma_yy);
        series["mu_contact"].push_back(sigma_yy > 0 ? std::fabs(sxy / area) / sigma_yy : 0.0);
        series["kinetic_energy"].push_back(kinetic);
        series["contacts_per_grain"].push_back(2.0 * double(contacts.size()) / double(n));
      }
    }
    if (m.msd_due(k)) {
      if (k == 0) msd_reference = Ly;
      const double scale = breathing && msd_reference > 0 ? msd_reference / Ly : 1.0;
      const dem::StripGrid grid{0.0, Ly / s.strips, s.strips, true};
      for (std::size_t i = 0; i < n; ++i) {
        y_by_id[i] = (g.y[i] + double(g.image_y[i]) * Ly) * scale;
        strip_by_id[i] = grid.index(g.y[i]);
      }
      m.add_msd(k, y_by_id, strip_by_id);
    }
    ++frame;
  }
  if (frame != steps.size())
    throw InputError(dir + "/atoms.dump: " + std::to_string(frame) + " frames for the " + std::to_string(steps.size()) +
                     " the case dumps (did LAMMPS finish?)");

  RunData data;
  data.series = series;
  const double mean_height = samples ? extent_sum / double(samples) : scene.box.height;
  std::vector<std::string> warnings;
  m.finish(data, dem::StripGrid{0.0, mean_height / s.strips, s.strips, true}, scene.drive.inertial_number * mean_height,
           true, {}, warnings);
  data.steadiness = dem::series_trends(data.series, {"height", "sigma_yy", "mu_contact", "kinetic_energy"});
  data.steady = dem::steady(data.steadiness);
  dem::add_steadiness_warnings(data.steadiness, warnings);
  double seconds = 0;
  int procs = 0;
  loop_time(dir + "/log.lammps", seconds, procs);
  data.stats = dem::run_stats(s.warm + s.meas, n, 0, s.dt, s.meas, seconds, procs);
  data.stats.engine = "lammps";
  data.warnings = warnings;
  write_run_file(output, scene, data);
}

}  // namespace nlgran::apps

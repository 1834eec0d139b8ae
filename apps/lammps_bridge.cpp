#include "apps/lammps_bridge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <cctype>
#include <memory>
#include <utility>
#include <vector>
#include <sstream>

#include "apps/configuration_file.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/provenance.h"
#include "core/run_file.h"
#include "core/units.h"
#include "dem/contact_law.h"
#include "dem/simulation.h"

namespace nlgran::apps {

using dem::Configuration;

namespace {
constexpr double kPressureDamping = 5.0;  // t_i: fix nph/sphere Pdamp (PS)

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void require_bridged(const Scene& scene) {
  if (scene.geometry == Geometry::inclined_plane && scene.drive.start_angle > 0)
    throw InputError(scene.source_path + ": drive.start_angle: the LAMMPS bridge runs the inclined plane at one angle");
}

bool periodic_y(const Scene& scene) { return scene.geometry == Geometry::plane_shear; }

/// The grains of a simulation as a configuration in grain-id order (flowing, bottom, top): walls
/// are the immobile grains, the bottom wall (or the base) below the middle of the flow.
Configuration configuration_of(const dem::Simulation& sim, const Scene& scene) {
  const dem::Grains& g = sim.grains();
  const std::size_t n = g.size();
  Configuration c;
  c.source = scene.source_path;
  c.length = scene.box.length;
  c.height = sim.extent();
  c.resize(n);
  double mid = 0;
  for (std::size_t i = 0; i < n; ++i) mid += g.y[i];
  mid /= double(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = g.id[i];
    c.x[p] = g.x[i], c.y[p] = g.y[i], c.vx[p] = g.vx[i], c.vy[p] = g.vy[i], c.omega[p] = g.omega[i];
    c.diameter[p] = 2 * g.radius[i];
    c.kind[p] = g.inv_mass[i] > 0 ? Configuration::flowing
                : (g.y[i] < mid || scene.geometry == Geometry::inclined_plane) ? Configuration::bottom_wall
                                                                              : Configuration::top_wall;
  }
  return c;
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

std::string lammps_data(const Configuration& c, bool periodic, const std::string& title) {
  const std::size_t n = c.size();
  double ylo = 0, yhi = c.height;
  if (!periodic) {  // a shrink-wrapped y (boundary p m p): the bounds only have to hold the grains
    ylo = yhi = c.y[0];
    for (std::size_t i = 0; i < n; ++i) ylo = std::min(ylo, c.y[i] - c.diameter[i]), yhi = std::max(yhi, c.y[i] + c.diameter[i]);
  }
  int types = 1;
  for (std::int8_t k : c.kind) types = std::max(types, int(k) + 1);
  std::ostringstream d;
  d << "LAMMPS data file: " << title << "\n\n"
    << n << " atoms\n" << types << " atom types\n\n0 " << num(c.length) << " xlo xhi\n" << num(ylo) << ' ' << num(yhi)
    << " ylo yhi\n-0.5 0.5 zlo zhi\n" << (periodic ? "0 0 0 xy xz yz\n" : "") << "\nAtoms # sphere\n\n";
  // id type diameter density x y z: the density makes LAMMPS's 3D sphere mass; in.lammps resets
  // it to discs of density 1 (set density/disc)
  for (std::size_t p = 0; p < n; ++p)
    d << p + 1 << ' ' << int(c.kind[p]) + 1 << ' ' << num(c.diameter[p]) << " 1 " << num(c.x[p]) << ' ' << num(c.y[p])
      << " 0\n";
  d << "\nVelocities\n\n";
  for (std::size_t p = 0; p < n; ++p)
    d << p + 1 << ' ' << num(c.vx[p]) << ' ' << num(c.vy[p]) << " 0 0 0 " << num(c.omega[p]) << '\n';
  return d.str();
}

Configuration read_lammps_data(const std::string& path, std::vector<std::size_t>* place_of_id) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  long line_no = 0;
  std::string l;
  auto fail = [&](const std::string& what) -> void { throw InputError(path + ":" + std::to_string(line_no) + ": " + what); };
  auto next_line = [&]() -> bool {
    if (!std::getline(in, l)) return false;
    ++line_no;
    const auto hash = l.find('#');
    if (hash != std::string::npos) l.erase(hash);
    while (!l.empty() && std::isspace(static_cast<unsigned char>(l.back()))) l.pop_back();
    return true;
  };
  next_line();  // the title
  long long atoms = -1;
  int types = 0;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
  bool have_x = false, have_y = false;
  std::string section;
  while (next_line()) {
    if (l.find_first_not_of(" \t") == std::string::npos) continue;
    double a = 0, b = 0, cc = 0;
    long long v = 0;
    char word[64] = {0}, word2[64] = {0};
    if (std::sscanf(l.c_str(), "%lf %lf %63s %63s", &a, &b, word, word2) == 4 && std::string(word2) == "xhi")
      xlo = a, xhi = b, have_x = true;
    else if (std::sscanf(l.c_str(), "%lf %lf %63s %63s", &a, &b, word, word2) == 4 && std::string(word2) == "yhi")
      ylo = a, yhi = b, have_y = true;
    else if (std::sscanf(l.c_str(), "%lf %lf %63s %63s", &a, &b, word, word2) == 4 && std::string(word2) == "zhi")
      continue;
    else if (std::sscanf(l.c_str(), "%lf %lf %lf %63s", &a, &b, &cc, word) == 4 && std::string(word) == "xy") {
      if (a != 0 || b != 0 || cc != 0) fail("a tilted box (xy xz yz not 0): give the configuration of an untilted cell");
    } else if (std::sscanf(l.c_str(), "%lld %63s %63s", &v, word, word2) == 3 && std::string(word) == "atom" &&
               std::string(word2) == "types")
      types = int(v);
    else if (std::sscanf(l.c_str(), "%lld %63s", &v, word) == 2 && std::string(word) == "atoms")
      atoms = v;
    else {
      section = l.substr(l.find_first_not_of(" \t"));
      break;
    }
  }
  if (atoms <= 0) fail("no atom count (\"N atoms\") in the header");
  if (types < 1 || types > 3) fail("atom types must be 1 (flowing), 2 (bottom wall or base), 3 (top wall)");
  if (!have_x || !have_y || !(xhi > xlo) || !(yhi > ylo)) fail("no box (xlo xhi, ylo yhi) in the header");
  const std::size_t n = std::size_t(atoms);
  Configuration raw;
  raw.source = path;
  raw.length = xhi - xlo;
  raw.height = yhi - ylo;
  raw.resize(n);
  std::vector<char> seen_atom(n, 0), seen_velocity(n, 0);
  while (!section.empty()) {
    const std::string name = section.substr(0, section.find_first_of(" \t"));
    if (name != "Atoms" && name != "Velocities") fail("section '" + name + "': only Atoms (sphere) and Velocities are read");
    if (name == "Atoms" && section.find("sphere") == std::string::npos && section != "Atoms")
      fail("the Atoms section is not atom_style sphere (id type diameter density x y z)");
    section.clear();
    std::size_t rows = 0;
    while (next_line()) {
      if (l.find_first_not_of(" \t") == std::string::npos) {
        if (rows > 0) break;
        continue;
      }
      long long id = 0;
      if (name == "Atoms") {
        int type = 0;
        double diameter = 0, density = 0, x = 0, y = 0, z = 0;
        if (std::sscanf(l.c_str(), "%lld %d %lf %lf %lf %lf %lf", &id, &type, &diameter, &density, &x, &y, &z) != 7)
          fail("expected id type diameter density x y z");
        if (id < 1 || id > atoms) fail("atom id " + std::to_string(id) + " outside 1.." + std::to_string(atoms));
        if (type < 1 || type > types) fail("atom type " + std::to_string(type) + " outside 1.." + std::to_string(types));
        if (seen_atom[id - 1]++) fail("atom id " + std::to_string(id) + " twice");
        const std::size_t p = std::size_t(id - 1);
        raw.kind[p] = std::int8_t(type - 1), raw.diameter[p] = diameter, raw.x[p] = x - xlo, raw.y[p] = y;
        if (raw.x[p] >= raw.length) raw.x[p] -= raw.length;
      } else {
        double vx = 0, vy = 0, vz = 0, wx = 0, wy = 0, wz = 0;
        if (std::sscanf(l.c_str(), "%lld %lf %lf %lf %lf %lf %lf", &id, &vx, &vy, &vz, &wx, &wy, &wz) != 7)
          fail("expected id vx vy vz wx wy wz");
        if (id < 1 || id > atoms) fail("atom id " + std::to_string(id) + " outside 1.." + std::to_string(atoms));
        if (seen_velocity[id - 1]++) fail("velocity of atom id " + std::to_string(id) + " twice");
        const std::size_t p = std::size_t(id - 1);
        raw.vx[p] = vx, raw.vy[p] = vy, raw.omega[p] = wz;
      }
      ++rows;
    }
    while (next_line())
      if (l.find_first_not_of(" \t") != std::string::npos) {
        section = l.substr(l.find_first_not_of(" \t"));
        break;
      }
  }
  for (std::size_t p = 0; p < n; ++p)
    if (!seen_atom[p]) throw InputError(path + ": atom id " + std::to_string(p + 1) + " is missing from the Atoms section");
  // the configuration's order: flowing, bottom wall, top wall (stable within each kind)
  std::vector<std::size_t> order(n);
  for (std::size_t p = 0; p < n; ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return raw.kind[a] < raw.kind[b]; });
  Configuration c;
  c.source = path;
  c.length = raw.length;
  c.height = raw.height;
  c.resize(n);
  if (place_of_id) place_of_id->assign(n, 0);
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t p = order[q];
    c.x[q] = raw.x[p], c.y[q] = raw.y[p] - (types == 1 ? ylo : 0.0), c.vx[q] = raw.vx[p], c.vy[q] = raw.vy[p];
    c.omega[q] = raw.omega[p], c.diameter[q] = raw.diameter[p], c.kind[q] = raw.kind[p];
    if (place_of_id) (*place_of_id)[p] = q;
  }
  return c;
}

namespace {
/// The deck's contact law: pair_coeff and a comment on how its damping matches nlgran's.
struct DeckLaw {
  std::string pair_coeff, comment;
  double restitution = 0;  ///< the e' passed to damping tsuji
};

DeckLaw deck_law(const Scene& scene) {
  DeckLaw d;
  std::ostringstream p, c;
  const dem::ContactLaw law = dem::contact_law(scene.grains);
  if (const auto* l = std::get_if<dem::LinearLaw>(&law)) {
    d.restitution = tsuji_restitution_for_alpha(2 * l->damping_ratio);
    p << "hooke " << num(l->normal_stiffness) << ' ' << num(d.restitution) << " tangential linear_history "
      << num(l->tangential_stiffness) << " 0.0 " << num(l->friction) << " damping tsuji limit_damping";
    c << "# Contact law: nlgran's linear law. damping tsuji gives eta_n = alpha sqrt(m_eff k_n) for every pair, as\n"
      << "# nlgran; its e' = " << num(d.restitution) << " is the e whose Tsuji alpha equals nlgran's 2 zeta = "
      << num(2 * l->damping_ratio) << " (the clamped dashpot of e = " << num(scene.grains.restitution) << ").\n";
  } else {
    const auto& h = std::get<dem::HertzLaw>(law);
    d.restitution = tsuji_restitution_for_alpha(h.alpha);
    p << "hertz " << num(h.normal_stiffness) << ' ' << num(d.restitution) << " tangential mindlin "
      << num(h.tangential_stiffness) << " 0.0 " << num(h.friction) << " damping tsuji limit_damping";
    c << "# Contact law: nlgran's Hertz-Mindlin law (f_n = k_n a delta, a = sqrt(R_eff delta); Mindlin k_t a), as LAMMPS\n"
      << "# writes it. damping tsuji gives eta_n = alpha sqrt(m_eff k_n a); its e' = " << num(d.restitution)
      << " is the e whose Tsuji alpha equals nlgran's alpha = " << num(h.alpha) << "\n"
      << "# (the alpha of the clamped collision of e = " << num(scene.grains.restitution) << ").\n";
  }
  c << "# nlgran weights the dashpot on a contact's first step and evaluates it at the end-of-step velocity;\n"
    << "# LAMMPS at the half-step velocity (an O(dt) difference: use dt_fraction <= 0.01 for creeping flows).\n";
  d.pair_coeff = p.str();
  d.comment = c.str();
  return d;
}

std::string lammps_input(const Scene& scene, const DeckLaw& law, double dt,
                         std::int64_t warm, std::int64_t meas, const Configuration& c) {
  const double L = scene.box.length;
  const Geometry geo = scene.geometry;
  std::ostringstream in;
  in << "# LAMMPS case of the nlgran scene '" << scene.name << "' (" << geometry_key(geo) << "), written by nlgran "
     << NLGRAN_VERSION << " (commit " << build_commit() << ")\n"
     << "# Run: cd THIS_DIR && mpirun -np N lmp -in in.lammps   (override with -var warm STEPS -var meas STEPS)\n"
     << "# Then: nlgran import-lammps THIS_DIR -o run.h5\n"
     << "# Units: lj with d = rho = 1 and the scene's stress unit (2D: mass per area, force per length).\n"
     << "# Types: 1 flowing grains, 2 bottom wall (or base), 3 top wall.\n"
     << law.comment;
  if (geo == Geometry::plane_shear)
    in << "# Pressure: nph/sphere on y at P = 1 (nlgran: an affine servo of the cell height).\n";
  if (geo == Geometry::plane_shear_gravity || geo == Geometry::poiseuille)
    in << "# Walls: rigid rows of grains. A pressure-controlled wall is a fix rigid body moving in y only under\n"
       << "# its contacts and P_w L (fix addforce), as nlgran's M y'' = F_y -+ P_w L; its contacts use the body's\n"
       << "# mass in m_eff (nlgran: the flowing grain's, a wall of infinite mass). A fixed wall is fix freeze\n"
       << "# (m_eff the flowing grain's, as nlgran).\n";
  in << "variable warm index " << warm << "\nvariable meas index " << meas << "\n"
     << "units lj\ndimension 2\natom_style sphere\nboundary p " << (periodic_y(scene) ? "p" : "m") << " p\n"
     << "comm_modify vel yes\nnewton off\n"
     << "read_data data.lammps\nset group all density/disc 1.0\n"
     << "pair_style granular\n"
     << "pair_coeff * * " << law.pair_coeff << "\n"
     << "neighbor 0.2 bin\nneigh_modify delay 0 every 1 check yes";
  const std::size_t bottom = c.count(Configuration::bottom_wall), top = c.count(Configuration::top_wall);
  if (bottom) in << " exclude type 2 2";
  if (top) in << " exclude type 3 3";
  in << "\natom_modify sort 1000 1.0\ntimestep " << num(dt) << "\n";
  if (geo == Geometry::plane_shear) {
    const double rate = scene.drive.inertial_number;
    in << "compute tdef all temp/deform\n"
       << "fix shear all deform 1 xy erate " << num(rate) << " remap v flip yes\n"
       << "fix press all nph/sphere y 1.0 1.0 " << num(kPressureDamping) << " dilate all disc\n"
       << "fix_modify press temp tdef\n"
       << "fix e2d all enforce2d\n"
       << "thermo 10000\nthermo_style custom step time ly press\n";
  } else {
    in << "group flow type 1\ngroup bottom type 2\n" << (top ? "group top type 3\n" : "")
       << "fix move flow nve/sphere disc\n";
    if (geo == Geometry::plane_shear_gravity || geo == Geometry::inclined_plane)
      in << "fix base bottom freeze\n";
    if (geo == Geometry::plane_shear_gravity)
      in << "fix lid top rigid single force * off on off torque * off off off\n";
    if (geo == Geometry::poiseuille)
      in << "group walls union bottom top\n"
         << "fix lids walls rigid group 2 bottom top force * off on off torque * off off off\n"
         << "variable push equal " << num(L) << "/count(bottom)\nfix push bottom addforce 0.0 v_push 0.0\n";
    if (top) in << "variable load equal " << num(-L) << "/count(top)\nfix load top addforce 0.0 v_load 0.0\n";
    if (geo == Geometry::plane_shear_gravity)
      in << "fix gravity flow gravity " << num(scene.drive.gravity) << " vector 0 -1 0\n";
    if (geo == Geometry::poiseuille) in << "fix gravity flow gravity " << num(scene.drive.gravity) << " vector 1 0 0\n";
    if (geo == Geometry::inclined_plane) {
      const double a = scene.drive.angle * units::pi / 180;
      in << "fix gravity flow gravity 1.0 vector " << num(std::sin(a)) << ' ' << num(-std::cos(a)) << " 0\n";
    }
    in << "fix e2d all enforce2d\n";
    if (top)
      in << "variable ytop equal xcm(top,y)\nthermo 10000\nthermo_style custom step time v_ytop ke\n";
    else
      in << "thermo 10000\nthermo_style custom step time ke\n";
  }
  in << "run ${warm}\n"
     << "reset_timestep 0\n"
     << "# the measurement: dumps at the steps nlgran samples (steps.txt)\n"
     << "variable fa file steps.txt\nvariable sa equal next(fa)\n"
     << "variable fc file steps.txt\nvariable sc equal next(fc)\n"
     << "compute contact all pair/local fx fy p1 p2 p10 p11 cutoff radius\n"
     << "compute pair all property/local patom1 patom2 cutoff radius\n"
     << "dump atoms all custom 1 atoms.dump id x y vx vy omegaz iy\n"
     << "dump_modify atoms every v_sa first yes sort id format float %.10g\n"
     << "dump contacts all local 1 contacts.dump c_pair[1] c_pair[2] c_contact[1] c_contact[2] c_contact[3] "
        "c_contact[4] c_contact[5] c_contact[6]\n"
     << "dump_modify contacts every v_sc first yes format float %.10g\n"
     << "run ${meas}\n";
  return in.str();
}
}  // namespace

LammpsExport export_lammps(const Scene& scene, const std::string& dir, int threads) {
  require_bridged(scene);
  const DeckLaw law = deck_law(scene);
  std::unique_ptr<dem::Simulation> sim = dem::make_simulation(scene, threads);
  // nlgran's packing and compaction (or the scene's run.initial), and the start of the drive (the
  // affine profile, the wall's velocity): both engines start the warm-up from this state
  start_from_initial(*sim, scene);
  sim->drive_steps(0);
  const Configuration c = configuration_of(*sim, scene);
  const double dt = sim->counters().dt;
  const std::vector<std::int64_t> steps = sim->frame_steps();

  LammpsExport out;
  out.grains = c.size();
  out.dt = dt;
  out.warmup_steps = std::llround(scene.run.warmup / dt);
  out.measured_steps = std::max<std::int64_t>(1, std::llround(scene.run.duration / dt));
  out.lammps_restitution = law.restitution;
  out.dump_steps = std::int64_t(steps.size());

  ensure_directory(dir);
  write_text_file(dir + "/data.lammps", "LAMMPS data file",
                  lammps_data(c, periodic_y(scene),
                              "nlgran " + std::string(NLGRAN_VERSION) + " compacted packing of " + scene.name));
  {
    std::ostringstream t;
    for (std::int64_t k : steps)  // step 0 is written by "first yes": the file lists the later ones
      if (k > 0) t << k << '\n';
    // LAMMPS deletes a file-style variable once it has read its last line: two steps past the end
    // of the run keep it alive until then
    t << out.measured_steps + 1000000000LL << '\n' << out.measured_steps + 2000000000LL << '\n';
    write_text_file(dir + "/steps.txt", "dump steps", t.str());
  }
  write_text_file(dir + "/scene.toml", "scene", scene.source_text);
  write_text_file(dir + "/in.lammps", "LAMMPS input",
                  lammps_input(scene, law, dt, out.warmup_steps, out.measured_steps, c));
  {
    std::ostringstream j;
    j << "#!/bin/bash\n# Slurm template for this case: edit the resources, then sbatch job.slurm here.\n"
      << "#SBATCH --job-name=" << scene.name << "\n#SBATCH --ntasks=4\n#SBATCH --time=02:00:00\n"
      << "#SBATCH --output=lammps-%j.out\nset -euo pipefail\ncd \"$SLURM_SUBMIT_DIR\"\n"
      << "srun lmp -in in.lammps -log log.lammps\n"
      << "# then, where nlgran is installed: nlgran import-lammps . -o run.h5\n";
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

/// Wall time and process count of the LAMMPS run (the "Loop time" lines of log.lammps).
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
  require_bridged(scene);
  std::vector<std::size_t> place_of_id;
  const Configuration c = read_lammps_data(dir + "/data.lammps", &place_of_id);
  const std::size_t n = c.size();
  std::unique_ptr<dem::Simulation> sim = dem::make_simulation(scene, 1);
  sim->start_from(c);
  const bool periodic = periodic_y(scene);

  DumpReader atoms(dir + "/atoms.dump"), pairs(dir + "/contacts.dump");
  std::vector<double> rows, crows;
  std::vector<std::pair<std::uint64_t, std::size_t>> keys;  // pair (min, max) place, row: duplicates out
  double box[3][3], cbox[3][3];
  auto next = [&](dem::Frame& f) -> bool {
    std::int64_t step = 0, cstep = 0;
    if (!atoms.next(step, box, rows, 7)) return false;
    if (rows.size() != 7 * n) atoms.fail("a frame with " + std::to_string(rows.size() / 7) + " atoms for " + std::to_string(n));
    if (!pairs.next(cstep, cbox, crows, 8) || cstep != step) pairs.fail("no contact frame for step " + std::to_string(step));
    f.step = step;
    const double ylo = box[1][0], Ly = box[1][1] - box[1][0];
    if (periodic && !(Ly > 0)) atoms.fail("a box of zero height");
    f.box_height = periodic ? Ly : 0.0;
    // a triclinic dump gives xlo_bound = xlo + min(0, xy) (xz = 0 in 2D) and the tilt xy third
    const double xlo = box[0][0] - std::min(0.0, box[0][2]);
    for (auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.omega}) v->resize(n);
    f.image_y.assign(n, 0);
    for (std::size_t r = 0; r < n; ++r) {
      const double* a = &rows[7 * r];
      const long long id = std::llround(a[0]);
      if (id < 1 || std::size_t(id) > n) atoms.fail("atom id " + std::to_string(id) + " out of range");
      const std::size_t p = place_of_id[std::size_t(id - 1)];
      f.x[p] = a[1], f.y[p] = a[2], f.vx[p] = a[3], f.vy[p] = a[4], f.omega[p] = a[5];
      if (periodic) {
        f.y[p] -= ylo;
        f.image_y[p] = std::int32_t(std::llround(a[6]));
        if (f.y[p] < 0) f.y[p] += Ly, f.image_y[p] -= 1;  // LAMMPS may dump an atom a hair outside
        if (f.y[p] >= Ly) f.y[p] -= Ly, f.image_y[p] += 1;
      }
      const double L = scene.box.length;
      f.x[p] -= xlo;
      if (f.x[p] < 0) f.x[p] += L;
      if (f.x[p] >= L) f.x[p] -= L;
    }
    // contacts: each touching pair once (a pair with a ghost atom appears on both processes
    // without newton)
    f.contacts.clear();
    keys.clear();
    const std::size_t count = crows.size() / 8;
    for (std::size_t r = 0; r < count; ++r) {
      const double* q = &crows[8 * r];
      const long long a = std::llround(q[0]), b = std::llround(q[1]);
      if (a < 1 || b < 1 || std::size_t(a) > n || std::size_t(b) > n) pairs.fail("a pair with an atom id out of range");
      if (q[2] + q[4] == 0 && q[3] + q[5] == 0) continue;  // within the cutoff but not touching
      const std::uint64_t pa = place_of_id[std::size_t(a - 1)], pb = place_of_id[std::size_t(b - 1)];
      keys.push_back({std::min(pa, pb) * n + std::max(pa, pb), r});
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (k > 0 && keys[k].first == keys[k - 1].first) continue;
      const double* q = &crows[8 * keys[k].second];
      f.contacts.push_back({std::uint32_t(place_of_id[std::size_t(std::llround(q[0])) - 1]),
                            std::uint32_t(place_of_id[std::size_t(std::llround(q[1])) - 1]), q[2] + q[4], q[3] + q[5],
                            q[6], q[7]});
    }
    return true;
  };
  double seconds = 0;
  int procs = 0;
  loop_time(dir + "/log.lammps", seconds, procs);
  RunData data;
  try {
    data = sim->replay(next, seconds, procs);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(dir, 0) == 0) throw;
    throw InputError(dir + "/atoms.dump: " + what);
  }
  data.stats.engine = "lammps";
  write_run_file(output, scene, data);
}

}  // namespace nlgran::apps

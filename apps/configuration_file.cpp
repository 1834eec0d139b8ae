#include "apps/configuration_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "apps/lammps_bridge.h"
#include "core/error.h"
#include "core/h5_file.h"

namespace nlgran::apps {

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

dem::Configuration run_file_frame(const std::string& path, long frame) {
  h5::Handle f = h5::open_file(path);
  if (!f.has("trajectory/kind"))
    throw InputError(path + ": no complete trajectory frames (run the scene with measure.trajectory_every > 0)");
  const h5::Handle t = f.open_group("trajectory");
  std::vector<std::size_t> dims;
  const std::vector<double> times = t.read_doubles("t");
  const std::vector<double> kind = t.read_doubles("kind"), diameter = t.read_doubles("diameter");
  const std::size_t frames = times.size(), n = kind.size();
  const long k = frame < 0 ? long(frames) + frame : frame;
  if (frames == 0 || k < 0 || k >= long(frames))
    throw InputError(path + ": frame " + std::to_string(frame) + " out of range (" + std::to_string(frames) + " frames)");
  dem::Configuration c;
  c.source = path + " (trajectory frame " + std::to_string(k) + ", t = " + num(times[std::size_t(k)]) + ")";
  c.length = t.read_double_attribute("length");
  c.time = times[std::size_t(k)];
  c.resize(n);
  auto row = [&](const char* name, std::vector<double>& into) {
    const std::vector<double> all = t.read_doubles(name, &dims);
    if (dims.size() != 2 || dims[0] != frames || dims[1] != n) throw InputError(path + ": trajectory/" + name + " is not [frame x grain]");
    std::copy(all.begin() + long(std::size_t(k) * n), all.begin() + long(std::size_t(k + 1) * n), into.begin());
  };
  row("x", c.x), row("y", c.y), row("vx", c.vx), row("vy", c.vy), row("omega", c.omega);
  if (diameter.size() != n) throw InputError(path + ": trajectory/diameter does not match the grains");
  c.diameter = diameter;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(kind[i] == 0 || kind[i] == 1 || kind[i] == 2)) throw InputError(path + ": trajectory/kind holds a value other than 0, 1, 2");
    c.kind[i] = std::int8_t(kind[i]);
  }
  if (t.is_dataset("height")) c.height = t.read_doubles("height").at(std::size_t(k));
  // the grains in the configuration's order (flowing, bottom, top): ids already are
  return c;
}
}  // namespace

dem::Configuration read_configuration(const std::string& path, long frame) {
  if (h5::is_hdf5_file(path)) return run_file_frame(path, frame);
  return read_lammps_data(path);
}

dem::Configuration initial_configuration(const Scene& scene) {
  std::string path = scene.run.initial;
  if (!path.empty() && path[0] != '/') {
    const auto slash = scene.source_path.find_last_of('/');
    if (slash != std::string::npos) path = scene.source_path.substr(0, slash + 1) + path;
  }
  try {
    return read_configuration(path);
  } catch (const InputError& e) {
    throw InputError(scene.source_path + ": run.initial: " + e.what());
  }
}

void start_from_initial(dem::Simulation& sim, const Scene& scene) {
  if (scene.run.initial.empty()) return;
  const dem::Configuration initial = initial_configuration(scene);
  try {
    sim.start_from(initial);
  } catch (const InputError& e) {
    throw InputError(scene.source_path + ": run.initial: " + e.what());
  }
}

std::string extended_xyz(const dem::Configuration& c, bool periodic_y) {
  const std::size_t n = c.size();
  double ylo = 0, yhi = c.height;
  if (!periodic_y) {
    ylo = yhi = n ? c.y[0] : 0.0;
    for (std::size_t i = 0; i < n; ++i) ylo = std::min(ylo, c.y[i] - c.diameter[i]), yhi = std::max(yhi, c.y[i] + c.diameter[i]);
  }
  std::ostringstream o;
  o << n << "\nLattice=\"" << num(c.length) << " 0 0 0 " << num(yhi - ylo) << " 0 0 0 1\" Origin=\"0 " << num(ylo)
    << " 0\" Properties=id:I:1:type:I:1:radius:R:1:pos:R:3:velo:R:3:omega_z:R:1 Time=" << num(c.time) << " pbc=\"T "
    << (periodic_y ? "T" : "F") << " F\"\n";
  for (std::size_t i = 0; i < n; ++i)
    o << i + 1 << ' ' << int(c.kind[i]) << ' ' << num(0.5 * c.diameter[i]) << ' ' << num(c.x[i]) << ' ' << num(c.y[i])
      << " 0 " << num(c.vx[i]) << ' ' << num(c.vy[i]) << " 0 " << num(c.omega[i]) << '\n';
  return o.str();
}

}  // namespace nlgran::apps

// Benchmark: particle-steps per second of sheared PS, and peak memory.
//   bench_plane_shear --height 60 --threads 1 --steps 20000 --repeats 5
// Prepares a PS packing (H = L = height, P_w/E = 1e-3, I = 0.01), shears it for a warm-up, then
// times `repeats` blocks of `steps` steps and prints each block and the median. It also prints the
// set-up a run pays before its drive: the loose packing alone (timed on its own, with the same
// request and seed) and the packing + compaction of prepare().
// --tiles K: the compacted cell (not yet sheared: no Lees-Edwards offset) is copied K x K times
// into a cell K times as long and as high (a periodic packing tiles into a periodic packing; the
// affine profile of the big cell added), started there (start_from: no packing or compaction of
// the big cell), warmed up and timed instead: K = 17 on H = 60 gives 1.04e6 grains.
// --tiles-x C (with --tiles K): C columns of K rows of tiles instead (a cell C times as long and K
// times as high): the same grain count in a box of another aspect (C = 4, K = 72: 1.04e6 grains,
// with cell rows as long as at 57.8k grains).
// --kernel auto|row|block: the force pass's loop (dem/force_loop.h): auto (the default) times both
// after every list build and keeps the faster, as every run does; row or block forces one, from
// the warm-up on (what each loop costs at a size).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/scene.h"
#include "dem/configuration.h"
#include "dem/packing.h"
#include "dem/simulation.h"

int main(int argc, char** argv) {
  double height = 60, inertial = 0.01;
  int threads = 1, repeats = 5;
  long steps = 20000, warm = 5000;
  int tiles = 1, tiles_x = 0;  // tiles_x: columns of tiles (0: as many as rows)
  std::optional<nlgran::dem::ForceKernel> kernel;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const char* v = argv[i + 1];
    if (k == "--height") height = std::atof(v);
    else if (k == "--threads") threads = std::atoi(v);
    else if (k == "--steps") steps = std::atol(v);
    else if (k == "--repeats") repeats = std::atoi(v);
    else if (k == "--warmup-steps") warm = std::atol(v);
    else if (k == "--inertial-number") inertial = std::atof(v);
    else if (k == "--tiles") tiles = std::atoi(v);
    else if (k == "--tiles-x") tiles_x = std::atoi(v);
    else if (k == "--kernel") {
      const std::string name = v;
      if (name == "row") kernel = nlgran::dem::ForceKernel::by_row;
      else if (name == "block") kernel = nlgran::dem::ForceKernel::by_block;
      else if (name != "auto") {
        std::fprintf(stderr, "--kernel %s: allowed auto, row, block\n", v);
        return 2;
      }
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  nlgran::Scene scene;
  scene.geometry = nlgran::Geometry::plane_shear;
  scene.box.height = height;
  scene.box.length = height;
  scene.drive.inertial_number = inertial;
  scene.grains.stiffness = 1000;
  using clock = std::chrono::steady_clock;
  auto seconds_since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
  double packing_seconds = 0;
  {
    nlgran::dem::PackingRequest req;
    req.length = scene.box.length, req.height = scene.box.height, req.periodic_y = true;
    req.packing_fraction = scene.box.packing_fraction, req.polydispersity = scene.grains.polydispersity;
    std::mt19937_64 rng(scene.seed);
    nlgran::dem::Grains g;
    const auto t0 = clock::now();
    nlgran::dem::generate_loose_packing(req, rng, g);
    packing_seconds = seconds_since(t0);
  }
  auto sim = nlgran::dem::make_simulation(scene, threads);
  const auto t_prepare = clock::now();
  sim->prepare();
  const double prepare_seconds = seconds_since(t_prepare);
  const auto rebuilds_compaction = sim->counters().rebuilds;
  std::printf("set-up: packing %.3f s, packing + compaction %.3f s (%lld list builds)\n", packing_seconds,
              prepare_seconds, static_cast<long long>(rebuilds_compaction));
  if (tiles_x <= 0) tiles_x = tiles;
  if (tiles > 1 || tiles_x > 1) {
    const nlgran::dem::Grains& g = sim->grains();
    const double L = scene.box.length, H = sim->extent(), rate = inertial;
    nlgran::dem::Configuration c;
    c.source = "the tiled bench cell";
    c.length = L * tiles_x, c.height = H * tiles;
    for (int a = 0; a < tiles_x; ++a)
      for (int b = 0; b < tiles; ++b)
        for (std::size_t i = 0; i < g.size(); ++i) {
          const double y = g.y[i] + b * H;
          c.x.push_back(g.x[i] + a * L), c.y.push_back(y);
          c.vx.push_back(g.vx[i] + rate * (y - 0.5 * c.height));
          c.vy.push_back(g.vy[i]), c.omega.push_back(g.omega[i]), c.diameter.push_back(2 * g.radius[i]);
          c.kind.push_back(nlgran::dem::Configuration::flowing);
        }
    nlgran::Scene big = scene;
    big.box.length = c.length, big.box.height = c.height;
    sim = nlgran::dem::make_simulation(big, threads);
    sim->start_from(c);
    std::printf("tiled %d x %d (columns x rows): %zu grains\n", tiles_x, tiles, c.size());
  }
  sim->set_force_loop(kernel);
  sim->drive_steps(warm);
  const auto grains = double(sim->counters().grains);
  std::vector<double> rates;
  const auto rebuilds0 = sim->counters().rebuilds;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = clock::now();
    sim->drive_steps(steps);
    const double s = seconds_since(t0);
    rates.push_back(grains * double(steps) / s);
    std::printf("block %d: %.4g particle-steps/s (%.3f s)\n", r, rates.back(), s);
  }
  std::sort(rates.begin(), rates.end());
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double peak_bytes = double(ru.ru_maxrss) * 1024.0;
  std::printf("grains %.0f threads %d median %.4g particle-steps/s  rebuild every %.0f steps  "
              "peak memory %.1f MB (%.0f bytes/grain)  contacts/grain %.2f  dt %.6g t_i\n",
              grains, threads, rates[rates.size() / 2],
              double(steps) * repeats / std::max<double>(1, double(sim->counters().rebuilds - rebuilds0)),
              peak_bytes / 1e6, peak_bytes / grains,
              2.0 * double(sim->counters().contacts) / grains, sim->counters().dt);
  return 0;
}

// Benchmark of the continuum solvers: steady ngf on PF H = 40 with 1000 cells
// (target <= 50 us), PSG H = 30 with the unknown wall shear stress (<= 1 ms), the dynamic model
// marched to steady state with CVODE (<= 50 ms), and for scale the Newton steady solve, the local
// law and the scaling description. Each line: the median over `repeats` of the mean time per
// solve (each timing repeats the solve for at least 20 ms).
//   bench_continuum [--cells 1000] [--repeats 7]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "apps/allocator_tuning.h"
#include "continuum/convergence.h"
#include "continuum/fluidity_dynamic.h"
#include "continuum/fluidity_steady.h"
#include "continuum/predict.h"

using namespace nlgran;
using namespace nlgran::continuum;

namespace {
double median_time(const std::function<void()>& solve, int repeats) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) t.push_back(time_per_solve(solve));
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
std::string target_text(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(target %g ms)", seconds * 1e3);
  return buf;
}
void report(const char* what, double seconds, double target) {
  std::printf("%-52s %12.3g s %10s %s\n", what, seconds, target > 0 ? (seconds <= target ? "ok" : "SLOW") : "",
              target > 0 ? target_text(target).c_str() : "");
}
}  // namespace

int main(int argc, char** argv) {
  nlgran::apps::keep_heap_slack();  // as nlgran does
  int cells = 1000, repeats = 7;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--cells") cells = std::atoi(argv[i + 1]);
    else if (k == "--repeats") repeats = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  ModelParams mp;  // mu_s = 0.26, b = 1.1, A = 0.8, t0 = 1, Neumann walls, phi = 0.8
  const FluidityParams fp{{mp.mu_s, mp.b}, mp.A, mp.t0};
  const Grid pf_grid = Grid::uniform(0, 40, cells);
  const StressProfile pf = poiseuille_statics(pf_grid, mp.phi, 0.036);
  const LocalLaw law{mp.mu_s, mp.b};
  std::vector<double> start(pf_grid.nodes());
  for (std::size_t i = 0; i < start.size(); ++i) start[i] = law.fluidity(pf.mu[i], 1.0) + 1e-3;

  std::printf("continuum solvers, %d cells, median of %d\n", cells, repeats);
  report("ngf steady, PF H=40 (solve)", median_time([&] { solve_steady_fluidity(pf_grid, pf, fp, {}); }, repeats), 50e-6);
  report("ngf steady, PF H=40 (predict: solve + profiles)",
         median_time([&] { predict_on_stress("ngf", pf_grid, pf, mp, "scene-stress"); }, repeats), 0);
  const Grid psg_grid = Grid::uniform(0, 30, cells);
  int iterations = 0;
  report("ngf steady, PSG H=30 with unknown wall shear stress", median_time([&] {
           iterations = int(predict_plane_shear_gravity("ngf", psg_grid, mp.phi, 0.019, 0.316, mp)
                                .stats.at("tau_iterations"));
         }, repeats), 1e-3);
  std::printf("%-52s %12d\n", "  (model solves per PSG prediction)", iterations);
  FluidityResult march;
  report("ngf-dynamic, PF H=40, CVODE march to steady state",
         median_time([&] { march = integrate_dynamic_fluidity(pf_grid, pf, fp, {}, start, {}, true); }, repeats), 50e-3);
  std::printf("%-52s %12d steps, %d Newton iterations, residual %.2g\n", "  (march)", march.steps,
              march.newton_iterations, march.residual);
  FluidityResult newton;
  report("ngf-dynamic, PF H=40, KINSOL Newton from steady ngf",
         median_time([&] { newton = solve_dynamic_steady(pf_grid, pf, fp, {}); }, repeats), 0);
  std::printf("%-52s %12d Newton iterations, residual %.2g\n", "  (Newton)", newton.newton_iterations, newton.residual);
  report("local law, PF H=40", median_time([&] { predict_on_stress("local", pf_grid, pf, mp, "scene-stress"); }, repeats), 0);
  report("scaling, PF H=40", median_time([&] { predict_on_stress("scaling", pf_grid, pf, mp, "scene-stress"); }, repeats), 0);
  return 0;
}

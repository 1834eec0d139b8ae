// The MSD recorder and the diffusivity fit on synthetic trajectories of known diffusivity.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dem/diffusivity_fit.h"
#include "dem/msd_recorder.h"

using namespace nlgran::dem;

namespace {
/// Drive a recorder with `grains` synthetic 1D trajectories produced by `advance(i, y)`.
template <class Advance>
DiffusivityFit record_and_fit(int grains, std::int64_t steps, double dt, double min_lag, Advance advance,
                              std::vector<double>* alpha = nullptr) {
  MsdSchedule s;
  s.origins = 40;
  s.lags = 40;
  s.steps = steps;
  s.dt = dt;
  s.min_lag = min_lag;
  s.strips = 1;
  std::mt19937_64 rng(11);
  MsdRecorder rec(s, rng);
  std::vector<double> y(std::size_t(grains), 0.0);
  const std::vector<int> strip(std::size_t(grains), 0);
  for (std::int64_t k = 0; k <= steps; ++k) {
    if (rec.next_step() == k) rec.process(k, y, strip);
    for (int i = 0; i < grains; ++i) advance(i, y[std::size_t(i)]);
  }
  const nlgran::MsdTable t = rec.table();
  std::vector<double> curve(t.value.begin(), t.value.begin() + std::ptrdiff_t(t.t.size()));
  std::vector<std::vector<double>> groups;
  for (int g = 0; g < rec.groups(); ++g) groups.push_back(rec.group_curve(g, 0));
  if (alpha) *alpha = local_exponent(t.t, curve);
  DiffusivityCriteria c;
  c.max_trusted_lag = 0.1 * double(steps) * dt;  // as the measurement trusts its curves
  return fit_diffusivity(t.t, curve, groups, c);
}
}  // namespace

TEST_CASE("a random walk of known D is recovered", "[msd]") {
  const double D = 0.02, dt = 0.01;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal(0, 1);
  const auto fit = record_and_fit(1000, 20000, dt, dt, [&](int, double& y) { y += std::sqrt(2 * D * dt) * normal(rng); });
  CHECK(fit.diffusive);
  CHECK(fit.value == Approx(D).epsilon(0.05));
  CHECK(fit.err > 0);
  CHECK(fit.err < 0.05 * D);
  CHECK_FALSE(fit.caged);
}

TEST_CASE("the diffusivity error bar matches the scatter between independent runs", "[msd]") {
  // 12 independent random-walk runs: the reported error bar must estimate the spread of D between
  // them (ratio within a factor 2 either way; the 12-sample spread itself is known to ~20%).
  const double D = 0.02, dt = 0.01;
  std::vector<double> values, errors;
  for (int run = 0; run < 12; ++run) {
    std::mt19937_64 rng(100 + run);
    std::normal_distribution<double> normal(0, 1);
    const auto fit = record_and_fit(100, 20000, dt, dt, [&](int, double& y) { y += std::sqrt(2 * D * dt) * normal(rng); });
    values.push_back(fit.value);
    errors.push_back(fit.err);
  }
  double mean = 0, var = 0, err = 0;
  for (double v : values) mean += v / double(values.size());
  for (double v : values) var += (v - mean) * (v - mean) / double(values.size() - 1);
  for (double e : errors) err += e / double(errors.size());
  INFO("scatter " << std::sqrt(var) << " mean error bar " << err);
  CHECK(err / std::sqrt(var) > 0.5);
  CHECK(err / std::sqrt(var) < 2.0);
}

TEST_CASE("ballistic then diffusive motion gives D and no caging", "[msd]") {
  // Ornstein-Uhlenbeck velocity, correlation time tau: MSD = 2 D (t - tau (1 - exp(-t/tau))).
  const double D = 0.01, tau = 0.5, dt = 0.005;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> normal(0, 1);
  std::vector<double> v(1000, 0.0);
  for (auto& vi : v) vi = std::sqrt(D / tau) * normal(rng);
  std::vector<double> alpha;
  const auto fit = record_and_fit(1000, 40000, dt, dt, [&](int i, double& y) {
    double& vi = v[std::size_t(i)];
    vi += -vi / tau * dt + std::sqrt(2 * D * dt) / tau * normal(rng);
    y += vi * dt;
  }, &alpha);
  CHECK(alpha.front() > 1.8);  // ballistic at short lags
  CHECK(fit.diffusive);
  CHECK(fit.value == Approx(D).epsilon(0.05));
  CHECK_FALSE(fit.caged);
  // onset of diffusion: alpha = t (1 - e^(-t/tau)) / (t - tau (1 - e^(-t/tau))) is within 0.1 of 1
  // from t = 11 tau on (5.5 here); the lags are log-spaced, 40 over 5 decades
  INFO("onset " << fit.onset_time << " trusted until " << fit.trusted_until);
  CHECK(fit.onset_time > 4.0);
  CHECK(fit.onset_time < 8.0);
  CHECK(fit.trusted_until > 2 * fit.onset_time);  // a tenth of the 200 t_i measurement
  for (std::size_t k = 0; k < fit.alpha.size(); ++k)
    if (fit.alpha_err[k] > 0) CHECK(fit.alpha_err[k] < 0.5);
}

TEST_CASE("caged then diffusive motion is flagged as caged and gives D", "[msd]") {
  // A grain rattles in a harmonic cage (OU position, width 0.1) whose centre jumps by +-l at
  // rate nu: plateau 2 * 0.1^2, then D = nu l^2 / 2.
  const double dt = 0.01, width = 0.1, relax = 0.05, nu = 0.02, l = 0.5;
  const double D = nu * l * l / 2;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> centre(2000, 0.0), offset(2000, 0.0);
  const auto fit = record_and_fit(2000, 60000, dt, dt, [&](int i, double& y) {
    double& c = centre[std::size_t(i)];
    double& o = offset[std::size_t(i)];
    if (unit(rng) < nu * dt) c += unit(rng) < 0.5 ? -l : l;
    o += -o / relax * dt + std::sqrt(2 * width * width / relax * dt) * normal(rng);
    y = c + o;
  });
  CHECK(fit.caged);
  CHECK(fit.alpha_min < 0.5);
  CHECK(fit.alpha_min_err > 0);
  CHECK(fit.alpha_min + 2 * fit.alpha_min_err < 0.5);  // significantly sub-diffusive
  // the dip lies on the plateau (between the rattling time 0.05 and the hopping time 1/nu = 50)
  CHECK(fit.alpha_min_time > 0.1);
  CHECK(fit.alpha_min_time < 50);
  CHECK(fit.onset_time > fit.alpha_min_time);
  CHECK(fit.diffusive);
  CHECK(fit.value == Approx(D).epsilon(0.05));
}

TEST_CASE("the compact snapshots keep the MSD of slow grains far from the cell", "[msd]") {
  // Creeping grains 500-520 d from y = 0 (an unwrapped PS frame after a long wander) moving at
  // constant velocities v_i of order 1e-4 d/t_i: at every lag t the MSD is <v^2> t^2 exactly,
  // whatever the origins; the smallest lag, 0.01 t_i, is a displacement of ~1e-6 d. Storing y at
  // the origin as a float of its own (without the double reference) gives 175 times the MSD at that
  // lag and 2.7 times at 0.1 t_i (a numpy replica of this case, 50 origins).
  const int grains = 400;
  const double dt = 0.01;
  const std::int64_t steps = 20000;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0, 1e-4);
  std::uniform_real_distribution<double> offset(500, 520);
  std::vector<double> v(grains), y0(grains);
  double mean_v2 = 0;
  for (int i = 0; i < grains; ++i) v[i] = normal(rng), y0[i] = offset(rng), mean_v2 += v[i] * v[i] / grains;
  MsdSchedule s;
  s.origins = 50, s.lags = 30, s.steps = steps, s.dt = dt, s.min_lag = dt, s.strips = 2;
  std::mt19937_64 pick(3);
  MsdRecorder rec(s, pick);
  std::vector<double> y(grains);
  std::vector<int> strip(grains);
  for (int i = 0; i < grains; ++i) strip[i] = i % 2;
  for (std::int64_t k = 0; k <= steps; ++k) {
    if (rec.next_step() != k) continue;
    for (int i = 0; i < grains; ++i) y[i] = y0[i] + v[i] * double(k) * dt;
    rec.process(k, y, strip);
  }
  const nlgran::MsdTable t = rec.table();
  double worst = 0;
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    const double exact = mean_v2 * t.t[k] * t.t[k];
    worst = std::max(worst, std::fabs(t.bulk_value[k] / exact - 1));
  }
  INFO("largest relative error of the MSD " << worst << " (smallest lag " << t.t[0] << ")");
  CHECK(worst < 1e-5);  // measured 1.7e-6: the float rounding of y0 - y_ref, averaged over grains and origins
  CHECK(rec.snapshot_bytes() <= std::size_t(grains) * sizeof(double) + 16);  // all origins done: only the reference
}

TEST_CASE("long lags from a thinned subset of origins: trusted lags unchanged, long ones as precise", "[msd]") {
  // Brownian walkers (D = 0.02) in 4 strips, the run's schedule (100 origins, 48 lags to half the
  // measurement, 10 groups), recorded twice from the same origin times: with every origin at every
  // lag, and with the lags past a tenth of the measurement thinned. The thinned recorder must give
  // the same bits wherever every origin serves, keep an origin of every group at every lag, hold
  // well under half the memory, and scatter at the long lags hardly more (std over 24 independent
  // sets of trajectories, the same trajectories for both recorders). Measured: 272 B per grain
  // against 608 B, the scatter's ratio at most 1.016.
  const int grains = 200, sets = 24;
  const double dt = 0.01, D = 0.02;
  const std::int64_t steps = 20000;  // 200 t_i
  MsdSchedule all;
  all.origins = 100, all.lags = 48, all.steps = steps, all.dt = dt, all.min_lag = 0.01, all.strips = 4;
  MsdSchedule thin = all;
  thin.all_origins_until = 0.1 * double(steps) * dt;
  std::vector<std::vector<double>> last_all, last_thin;  // [set][lag] bulk MSD
  std::vector<int> served;
  std::size_t peak_all = 0, peak_thin = 0;
  for (int set = 0; set < sets; ++set) {
    std::mt19937_64 pick_a(100 + set), pick_b(100 + set), walk(900 + set);
    MsdRecorder a(all, pick_a), b(thin, pick_b);
    if (set == 0) served = b.origins_per_lag();
    std::normal_distribution<double> normal(0, std::sqrt(2 * D * dt));
    std::uniform_real_distribution<double> start(0, 4);
    std::vector<double> y(grains);
    std::vector<int> strip(grains);
    for (auto& v : y) v = start(walk);
    for (std::int64_t k = 0; k <= steps; ++k) {
      for (int i = 0; i < grains; ++i) {
        const double v = y[std::size_t(i)];
        strip[std::size_t(i)] = v >= 0 && v < 4 ? int(v) : -1;
      }
      REQUIRE(a.next_step() <= b.next_step());  // the thinned events are a subset
      if (a.next_step() == k) a.process(k, y, strip);
      if (b.next_step() == k) b.process(k, y, strip);
      peak_all = std::max(peak_all, a.snapshot_bytes()), peak_thin = std::max(peak_thin, b.snapshot_bytes());
      for (auto& v : y) v += normal(walk);
    }
    const nlgran::MsdTable ta = a.table(), tb = b.table();
    REQUIRE(ta.t == tb.t);
    const std::size_t nl = ta.t.size();
    REQUIRE(served.size() == nl);
    for (std::size_t k = 0; k < nl; ++k) {
      if (served[k] != all.origins) continue;
      CHECK(ta.bulk_value[k] == tb.bulk_value[k]);
      for (int s = 0; s < 4; ++s) {
        CHECK(ta.value[std::size_t(s) * nl + k] == tb.value[std::size_t(s) * nl + k]);
        CHECK(ta.count[std::size_t(s) * nl + k] == tb.count[std::size_t(s) * nl + k]);
      }
    }
    for (int g = 0; g < b.groups(); ++g)
      for (double v : b.group_curve(g, -1)) REQUIRE(std::isfinite(v));
    last_all.push_back(ta.bulk_value), last_thin.push_back(tb.bulk_value);
  }
  // which lags are served by all: every trusted lag and the one past them, then fewer, never
  // fewer than every 8th origin
  const std::size_t nl = served.size();
  std::size_t full = 0;
  while (full < nl && served[full] == all.origins) ++full;
  std::mt19937_64 any(1);
  const std::vector<double> lag = MsdRecorder(all, any).lag_times();
  CHECK(lag[full - 1] > thin.all_origins_until);
  CHECK(lag[full - 2] <= thin.all_origins_until);
  CHECK(full < nl);
  for (std::size_t k = full; k < nl; ++k) {
    CHECK(served[k] <= served[k - 1]);
    CHECK(served[k] >= all.origins / MsdRecorder::kMaxOriginStride);
  }
  CHECK(served.back() <= (all.origins + 7) / 8);
  INFO("peak snapshot bytes per grain: every origin " << double(peak_all) / grains << ", thinned "
                                                      << double(peak_thin) / grains);
  CHECK(double(peak_thin) / grains <= 400);  // the target; 608 B with every origin at every lag
  CHECK(double(peak_all) / grains > 600);
  // scatter at each thinned lag, and the mean against 2 D t
  double worst = 0;
  for (std::size_t k = full; k < nl; ++k) {
    double ma = 0, mb = 0, va = 0, vb = 0;
    for (int s = 0; s < sets; ++s) ma += last_all[s][k] / sets, mb += last_thin[s][k] / sets;
    for (int s = 0; s < sets; ++s)
      va += std::pow(last_all[s][k] - ma, 2) / (sets - 1), vb += std::pow(last_thin[s][k] - mb, 2) / (sets - 1);
    worst = std::max(worst, std::sqrt(vb / va));
    CHECK(std::fabs(mb - 2 * D * lag[k]) < 3.5 * std::sqrt(vb / sets));
  }
  INFO("largest ratio of the scatter, thinned / every origin: " << worst);
  CHECK(worst < 1.25);  // measured 1.016
}

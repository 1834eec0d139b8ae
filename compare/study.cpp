#include "compare/study.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "continuum/local_law.h"
#include "continuum/model.h"
#include "continuum/predict.h"
#include "continuum/scaling_model.h"
#include "core/error.h"
#include "core/statistics.h"

namespace nlgran::compare {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kStoppedI = 1e-5;  // below it in every scored strip, a flow did not flow

std::string num(double v, const char* f = "%.3g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

const ProfileColumn* column(const ProfileTable& p, const char* name) {
  auto it = p.columns.find(name);
  return it == p.columns.end() ? nullptr : &it->second;
}

// The MSD of strip s at lag t (log-log interpolation; NaN outside the lags).
double msd_at(const MsdTable& m, std::size_t s, double t) {
  const std::size_t n = m.t.size();
  if (!(t > 0) || s >= std::size_t(m.strips)) return kNaN;
  for (std::size_t l = 1; l < n; ++l) {
    if (m.t[l] < t) continue;
    const double a = m.value[s * n + l - 1], b = m.value[s * n + l];
    if (!(a > 0) || !(b > 0) || !(m.t[l - 1] > 0)) return kNaN;
    const double u = std::log(t / m.t[l - 1]) / std::log(m.t[l] / m.t[l - 1]);
    return std::exp((1 - u) * std::log(a) + u * std::log(b));
  }
  return kNaN;
}

// Median and its bootstrap error (resampled with a fixed seed: the study is reproducible).
struct MedianWithError {
  double value = kNaN, err = kNaN;
  int n = 0;
};
MedianWithError median_bootstrap(const std::vector<double>& v, int resamples) {
  MedianWithError out;
  out.n = int(v.size());
  if (v.empty()) return out;
  out.value = median(v);
  if (v.size() < 2) return out;
  std::mt19937_64 rng(20170101);
  std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
  std::vector<double> r(v.size()), meds;
  for (int b = 0; b < resamples; ++b) {
    for (auto& x : r) x = v[pick(rng)];
    meds.push_back(median(r));
  }
  out.err = standard_deviation(meds);
  return out;
}

// Weighted least squares of y on the columns of X (with an intercept): coefficients and their
// errors scaled by sqrt(chi2/dof) when the scatter exceeds the weights.
struct LinearFit {
  Eigen::VectorXd coef, err;
  bool ok = false;
};
LinearFit weighted_linear_fit(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                              const std::vector<double>& w) {
  LinearFit out;
  const Eigen::Index n = Eigen::Index(y.size()), p = Eigen::Index(x.size()) + 1;
  if (n <= p) return out;
  Eigen::MatrixXd A(n, p);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = std::sqrt(w[std::size_t(i)]);
    A(i, 0) = s;
    for (Eigen::Index j = 1; j < p; ++j) A(i, j) = s * x[std::size_t(j - 1)][std::size_t(i)];
    b[i] = s * y[std::size_t(i)];
  }
  const Eigen::MatrixXd ata = A.transpose() * A;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(ata);
  if (lu.rank() < p) return out;
  out.coef = lu.solve(A.transpose() * b);
  const double chi2 = (A * out.coef - b).squaredNorm();
  const Eigen::MatrixXd cov = lu.inverse() * std::max(1.0, chi2 / double(n - p));
  out.err = cov.diagonal().cwiseSqrt();
  out.ok = out.coef.allFinite();
  return out;
}

// Verdicts: |ours - paper| (or |log10(ours / paper)| for a factor) within the tolerance:
// reproduced; within twice it: partly; beyond: not reproduced; no value: not measured.
void judge(Claim& c, double distance, double tolerance, const std::string& tolerance_text, double spread) {
  if (!std::isfinite(c.ours) || !std::isfinite(distance)) {
    c.verdict = "not measured";
  } else if (spread > 2 * tolerance) {
    c.verdict = "not measured";
    c.note = "the error exceeds twice the tolerance: the data do not constrain it" + (c.note.empty() ? "" : "; " + c.note);
  } else if (distance <= tolerance) {
    c.verdict = "reproduced";
  } else if (distance <= 2 * tolerance) {
    c.verdict = "partly";
  } else {
    c.verdict = "not reproduced";
  }
  c.note = "tolerance: " + tolerance_text + (c.note.empty() ? "" : "; " + c.note);
}
void judge_absolute(Claim& c, double tolerance) {
  judge(c, std::fabs(c.ours - c.paper_value), tolerance,
        "|ours - paper| <= " + num(tolerance) + " reproduced, <= " + num(2 * tolerance) + " partly",
        std::isfinite(c.err) ? c.err : 0.0);
}
void judge_factor(Claim& c, double factor) {
  const double d = c.ours > 0 && c.paper_value > 0 ? std::fabs(std::log10(c.ours / c.paper_value)) : kNaN;
  const double spread = std::isfinite(c.err) && c.ours > 0 ? c.err / c.ours / std::log(10.0) : 0.0;
  judge(c, d, std::log10(factor), "within a factor " + num(factor) + " reproduced, " + num(factor * factor) + " partly",
        spread);
}

// The models that read a parameter fitted across flows (ngf A, gradient nu, scaling A_s and B_s):
// the others (local) give the same prediction whatever the other flows say.
std::vector<std::string> left_out_models() {
  std::vector<std::string> fitted = {"scaling_A", "scaling_B"}, out;
  for (const continuum::ModelSpec* spec : continuum::model_specs())
    if (spec->fitted) fitted.push_back(spec->fitted);
  for (const continuum::ModelSpec* spec : continuum::model_specs())
    for (const auto& k : spec->keys)
      if (std::find(fitted.begin(), fitted.end(), k) != fitted.end()) {
        out.push_back(spec->name);
        break;
      }
  return out;
}

// Per-strip residuals log10(model / DEM) and weights, for a pooled score.
struct Residuals {
  std::vector<double> r, w;
};
double weighted_rms(const Residuals& x, const std::vector<std::size_t>* pick = nullptr);

// Paired bootstrap: each resample draws n strips with replacement, the same strips for every
// variant (so that two variants' resampled scores can be compared); per variant the resampled
// RMS (empty for a variant that lacks some of the n strips).
std::vector<std::vector<double>> paired_bootstrap(const std::vector<Residuals>& res, std::size_t n, int resamples,
                                                  std::mt19937_64& rng) {
  std::vector<std::vector<double>> boot(res.size());
  if (n < 2) return boot;
  std::uniform_int_distribution<std::size_t> u(0, n - 1);
  std::vector<std::size_t> pick(n);
  for (int b = 0; b < resamples; ++b) {
    for (auto& k : pick) k = u(rng);
    for (std::size_t v = 0; v < res.size(); ++v)
      if (res[v].r.size() == n) boot[v].push_back(weighted_rms(res[v], &pick));
  }
  return boot;
}

double weighted_rms(const Residuals& x, const std::vector<std::size_t>* pick) {
  double s = 0, sw = 0;
  const std::size_t n = pick ? pick->size() : x.r.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = pick ? (*pick)[i] : i;
    s += x.w[k] * x.r[k] * x.r[k], sw += x.w[k];
  }
  return sw > 0 ? std::sqrt(s / sw) : kNaN;
}
}  // namespace

const ModelPrediction* flow_prediction(const StudyFlow& f, const std::string& v) {
  if (v == "scaling@paper") return &f.scaling_paper;
  for (const auto* list : {&f.compare.predictions, &f.left_out_predictions})
    for (const auto& p : *list)
      if (p.model == v && p.mode == "dem-stress") return &p;
  return nullptr;
}

StudyResult analyse_study(const std::vector<StudyRun>& runs, const StudyOptions& options) {
  StudyResult out;
  out.options = options;
  // ---- the local law from the PS runs
  for (const StudyRun& r : runs) {
    if (r.scene.geometry != Geometry::plane_shear) continue;
    const auto& b = r.data.bulk;
    if (!b.count("mu") || !b.count("inertial_number"))
      throw InputError(r.name + ": the plane-shear run has no /bulk/mu or /bulk/inertial_number");
    out.ps_runs.push_back(&r);
    out.ps_points.push_back({b.at("inertial_number").value, b.at("inertial_number").err, b.at("mu").value,
                             b.at("mu").err});
  }
  try {
    out.linear = dem::fit_local_law(out.ps_points);
    out.jop = dem::fit_jop_law(out.ps_points);
    out.have_law = true;
  } catch (const std::invalid_argument& e) {
    out.law_note = std::string("no local law fitted (") + e.what() + ")";
  }
  for (const StudyRun& r : runs)
    if (r.scene.geometry != Geometry::plane_shear) {
      out.law = r.scene.model;  // the other [model] keys (A, nu, wall_bc, ...) of the first flow
      break;
    }
  if (out.have_law) {
    // (with fewer than five runs the three-parameter law passes through the points: not a test)
    out.use_jop = out.jop.ok && out.jop.points >= 5 && out.jop.chi2_per_dof < out.linear.chi2_per_dof;
    if (out.use_jop) {
      out.law.local_law = "jop", out.law.mu_s = out.jop.mu_s, out.law.mu_2 = out.jop.mu_2, out.law.I_0 = out.jop.I_0;
      out.law_note = "the law of Jop et al. (chi2/dof " + num(out.jop.chi2_per_dof) + " against " +
                     num(out.linear.chi2_per_dof) + " for the straight line)";
    } else {
      out.law.local_law = "linear", out.law.mu_s = out.linear.mu_s, out.law.b = out.linear.b;
      out.law_note = "mu = mu_s + b I (chi2/dof " + num(out.linear.chi2_per_dof) + ")";
    }
  }

  // ---- every other flow compared with that law
  const auto& models = continuum::all_model_names();
  for (const StudyRun& r : runs) {
    if (r.scene.geometry == Geometry::plane_shear) continue;
    StudyFlow f;
    f.name = r.name;
    f.geometry = geometry_key(r.scene.geometry);
    f.run = &r;
    f.scene = r.scene;
    if (out.have_law) {
      ModelParams& m = f.scene.model;
      m.local_law = out.law.local_law, m.mu_s = out.law.mu_s, m.b = out.law.b, m.mu_2 = out.law.mu_2,
      m.I_0 = out.law.I_0;
    }
    try {
      f.compare = compare_run(r.data, f.scene, models, true, options.cells, options.wall_margin);
      f.stress.emplace(continuum::stress_of_run(r.data.profiles, true, options.cells));
    } catch (const std::invalid_argument& e) {
      throw InputError(r.name + ": " + e.what());
    }
    f.yield_points = continuum::yield_points(r.data.profiles.y, r.data.profiles.columns.at("mu").value,
                                             f.scene.model.mu_s);
    // a run whose packing never flowed has no flowing layer to drive creep: not a test of the study
    double i_max = 0, mu_max = 0;
    for (std::size_t k : scored_strips(r.data.profiles, f.compare.options)) {
      i_max = std::max(i_max, r.data.profiles.columns.at("inertial_number").value[k]);
      mu_max = std::max(mu_max, r.data.profiles.columns.at("mu").value[k]);
    }
    if (!(i_max >= kStoppedI)) {
      out.stopped.push_back({r.name, "did not flow: the largest I of its scored strips is " + num(i_max) +
                                         " although mu reaches " + num(mu_max) + " (mu_s = " + num(f.scene.model.mu_s) +
                                         "); the packing stayed static from its start at rest"});
      continue;
    }
    out.flows.push_back(std::move(f));
  }
  if (!out.have_law && !out.flows.empty()) out.law = out.flows.front().scene.model;

  // ---- one point per strip
  for (std::size_t fi = 0; fi < out.flows.size(); ++fi) {
    const StudyFlow& f = out.flows[fi];
    const RunData& d = f.run->data;
    const ProfileTable& p = d.profiles;
    const auto col = [&](const char* n) { return column(p, n); };
    const auto *mu = col("mu"), *I = col("inertial_number"), *D = col("diffusivity"), *dv = col("dv"),
               *syy = col("sigma_yy"), *rate = col("shear_rate"), *vx = col("vx_transport"), *phi = col("phi"),
               *onset = col("diffusion_onset_strain"), *onset_t = col("diffusion_onset_time"),
               *amin = col("alpha_min"), *caged = col("caged");
    const auto scored = scored_strips(p, f.compare.options);
    for (std::size_t k = 0; k < p.y.size(); ++k) {
      StripPoint s;
      s.flow = int(fi);
      s.strip = k;
      s.y = p.y[k];
      s.mu = mu->value[k], s.mu_err = mu->err[k];
      s.I = I->value[k], s.I_err = I->err[k];
      s.D = D->value[k], s.D_err = D->err[k];
      s.dv = dv->value[k], s.sigma_yy = syy->value[k], s.shear_rate = rate->value[k];
      s.vx = vx ? vx->value[k] : kNaN;
      s.phi = phi ? phi->value[k] : kNaN;
      s.strain = std::fabs(s.shear_rate) * d.stats.measured_time;
      for (double y0 : f.yield_points)
        s.y0_distance = std::isfinite(s.y0_distance) ? std::min(s.y0_distance, std::fabs(s.y - y0)) : std::fabs(s.y - y0);
      s.onset_strain = onset ? onset->value[k] : kNaN;
      s.alpha_min = amin ? amin->value[k] : kNaN;
      s.caged = caged && caged->value[k] > 0.5;
      if (onset_t && std::isfinite(onset_t->value[k])) s.msd_at_onset = msd_at(d.msd, k, onset_t->value[k]);
      if (s.D > 0 && k < std::size_t(d.msd.strips)) {
        const std::size_t lags = d.msd.t.size();
        for (std::size_t l = 0; l < lags; ++l) {
          const double t = d.msd.t[l], v = d.msd.value[k * lags + l];
          if (t > 0 && v >= 0.5 * 2 * s.D * t) {
            s.crossover_strain = t * std::fabs(s.shear_rate), s.msd_at_crossover = v;
            break;
          }
        }
      }
      s.above = s.mu > f.scene.model.mu_s;
      s.scored = std::find(scored.begin(), scored.end(), k) != scored.end();
      s.quoted = s.scored && s.strain >= options.min_strain && s.D > 0;
      s.in_study = f.scene.geometry == Geometry::plane_shear_gravity || f.scene.geometry == Geometry::poiseuille;
      out.strips.push_back(s);
    }
  }

  // ---- parameters fitted over all walled flows, and each flow with parameters from the others
  const auto fit_runs = [&](int leave_out) {
    std::vector<FitRun> v;
    for (std::size_t fi = 0; fi < out.flows.size(); ++fi)
      if (int(fi) != leave_out)
        v.push_back({&out.flows[fi].run->data.profiles, &*out.flows[fi].stress, out.flows[fi].compare.options});
    return v;
  };
  const auto fitted_params = [&](int leave_out, std::vector<std::pair<std::string, double>>* record,
                                 std::vector<CompareResult::ModelFit>* fits, ScalingFit* scaling) {
    ModelParams p = out.law;
    const auto v = fit_runs(leave_out);
    for (const continuum::ModelSpec* spec : continuum::model_specs()) {
      if (!spec->fitted) continue;
      const ParameterFit fit = fit_model_parameter_pooled(v, out.law, *spec);
      if (fits) fits->push_back({spec->name, spec->fitted, fit});
      if (fit.ok) continuum::model_parameter(p, spec->fitted) = fit.value;
      if (record) record->push_back({spec->fitted, fit.ok ? fit.value : kNaN});
    }
    const ScalingFit s = fit_scaling_pooled(v, out.law);
    if (scaling) *scaling = s;
    if (s.A_s.ok) p.scaling_A = s.A_s.value, p.scaling_B = s.B_s.value;
    if (record) record->push_back({"scaling_A", s.A_s.ok ? s.A_s.value : kNaN}),
        record->push_back({"scaling_B", s.B_s.ok ? s.B_s.value : kNaN});
    return p;
  };
  if (!out.flows.empty()) fitted_params(-1, nullptr, &out.pooled_fits, &out.scaling_pooled);
  for (std::size_t fi = 0; fi < out.flows.size(); ++fi) {
    StudyFlow& f = out.flows[fi];
    ModelParams paper = f.scene.model;
    paper.scaling_A = 0.002, paper.scaling_B = 0.03;
    f.scaling_paper = continuum::timed_prediction(
        [&] { return continuum::predict_on_stress("scaling", f.stress->grid, f.stress->stress, paper, "dem-stress"); });
    f.scaling_paper.model = "scaling@paper";
    if (out.flows.size() < 2) continue;  // nothing to fit on
    const ModelParams p = fitted_params(int(fi), &f.left_out_parameters, nullptr, nullptr);
    for (const auto& m : left_out_models()) {
      ModelPrediction pred = continuum::timed_prediction([&] {
        return continuum::predict_on_stress(m, f.stress->grid, f.stress->stress, p, "dem-stress", {},
                                            f.stress->dv.empty() ? nullptr : &f.stress->dv);
      });
      pred.model += "@others";
      f.left_out_scores.push_back(score_model(f.run->data.profiles, pred, f.compare.options));
      f.left_out_predictions.push_back(std::move(pred));
    }
  }

  // ---- pooled scores over all flows, with bootstrap errors; which model beats which
  {
    std::vector<std::string> variants;  // the predictions every flow has
    const bool loo = out.flows.size() >= 2;
    for (const auto& m : models) variants.push_back(m);  // on the measured stress, scene [model] + fitted law
    if (loo)
      for (const auto& m : left_out_models()) variants.push_back(m + "@others");
    variants.push_back("scaling@paper");
    out.variants = variants;
    const auto prediction_of = flow_prediction;
    struct Key {
      std::string quantity, layer;
    };
    const std::vector<Key> keys = {{"I", "below"}, {"I", "above"}, {"D", "below"}, {"D", "above"}};
    std::mt19937_64 rng(20170102);
    // which model beats which is asked of the predictions made without the flow's own data
    // (local, parameters fitted on the other flows, the study's A_s and B_s)
    const std::vector<std::string> refitted = left_out_models();
    const auto honest = [&](const std::string& v) {
      return !loo || v.find('@') != std::string::npos || std::find(refitted.begin(), refitted.end(), v) == refitted.end();
    };
    for (const auto& v : variants)
      if (honest(v)) out.honest_variants.push_back(v);
    const auto record = [&](const std::string& quantity, const std::string& layer, const std::vector<Residuals>& res,
                            std::size_t n, const std::vector<std::vector<double>>& boot) {
      for (std::size_t v = 0; v < variants.size(); ++v) {
        PooledScore s{variants[v], quantity, layer, kNaN, kNaN, int(res[v].r.size())};
        if (res[v].r.size() == n && n > 0) s.rms = weighted_rms(res[v]), s.err = standard_deviation(boot[v]);
        out.pooled_scores.push_back(s);
      }
    };
    for (const Key& key : keys) {
      std::vector<Residuals> res(variants.size());
      // the strips: scored, on the layer's side; I: DEM I > 0; D: quoted (a diffusive window)
      std::vector<const StripPoint*> picked;
      for (const auto& s : out.strips) {
        if (!s.scored || s.above != (key.layer == "above")) continue;
        if (key.quantity == "I" ? !(s.I > 0) : !s.quoted) continue;
        picked.push_back(&s);
      }
      for (std::size_t v = 0; v < variants.size(); ++v)
        for (const StripPoint* s : picked) {
          const ModelPrediction* p = prediction_of(out.flows[std::size_t(s->flow)], variants[v]);
          if (!p) continue;
          const double dem = key.quantity == "I" ? s->I : s->D, err = key.quantity == "I" ? s->I_err : s->D_err;
          const double model = model_at(p->y, key.quantity == "I" ? p->inertial_number : p->diffusivity, s->y);
          const double rel = std::max(std::isfinite(err) ? err / dem : 0.0, 0.01);
          res[v].r.push_back(std::log10(model > 0 && std::isfinite(model) ? model : 1e-10) - std::log10(dem));
          res[v].w.push_back(1.0 / std::pow(rel / std::log(10.0), 2));
        }
      const std::size_t n = picked.size();
      const auto boot = paired_bootstrap(res, n, options.bootstrap, rng);
      record(key.quantity, key.layer, res, n, boot);
      if (key.quantity == "I" && key.layer == "below")
        for (std::size_t a = 0; a < variants.size(); ++a)
          for (std::size_t b = 0; b < variants.size(); ++b) {
            if (a == b || !honest(variants[a]) || !honest(variants[b]) || boot[a].empty() || boot[a].size() != boot[b].size()) continue;
            int wins = 0;
            for (std::size_t k = 0; k < boot[a].size(); ++k) wins += boot[a][k] < boot[b][k];
            out.beats.push_back({variants[a], variants[b], double(wins) / double(boot[a].size())});
          }
    }
    // vx(y): the model's velocity (integrated from the lowest scored strip, where it is given the
    // DEM's) against the DEM's transport velocity, relative to the flow's range of vx
    std::vector<Residuals> res(variants.size());
    for (std::size_t fi = 0; fi < out.flows.size(); ++fi) {
      std::vector<const StripPoint*> fs;
      double lo = 1e300, hi = -1e300;
      for (const auto& s : out.strips)
        if (s.flow == int(fi) && s.scored && std::isfinite(s.vx)) fs.push_back(&s), lo = std::min(lo, s.vx), hi = std::max(hi, s.vx);
      if (fs.size() < 2 || !(hi - lo > 1e-6 * std::max(std::fabs(hi), std::fabs(lo)))) continue;
      for (std::size_t v = 0; v < variants.size(); ++v) {
        const ModelPrediction* p = prediction_of(out.flows[fi], variants[v]);
        if (!p || p->vx.empty()) continue;
        const double offset = fs.front()->vx - model_at(p->y, p->vx, fs.front()->y);
        for (const StripPoint* s : fs) {
          res[v].r.push_back((model_at(p->y, p->vx, s->y) + offset - s->vx) / (hi - lo));
          res[v].w.push_back(1.0);
        }
      }
    }
    std::size_t n = 0;  // every variant has the vx of every flow: the same strips, in the same order
    for (const auto& r : res) n = std::max(n, r.r.size());
    record("vx", "all", res, n, paired_bootstrap(res, n, options.bootstrap, rng));
  }

  // ---- the ngf equation on the measured fluidity
  {
    const continuum::LocalLaw law = continuum::local_law_of(out.law);
    for (std::size_t fi = 0; fi < out.flows.size(); ++fi) {
      const ProfileTable& p = out.flows[fi].run->data.profiles;
      const auto& mu = p.columns.at("mu").value;
      const auto& rate = p.columns.at("shear_rate").value;
      const auto& syy = p.columns.at("sigma_yy").value;
      const auto scored = scored_strips(p, out.flows[fi].compare.options);
      if (p.y.size() < 3) continue;
      const double h = p.y[1] - p.y[0];
      const auto g = [&](std::size_t k) { return mu[k] > 0 ? std::fabs(rate[k]) / mu[k] : kNaN; };
      for (std::size_t k : scored) {
        if (k == 0 || k + 1 >= p.y.size()) continue;
        const double g0 = g(k), gm = g(k - 1), gp = g(k + 1);
        if (!(g0 > 0) || !std::isfinite(gm) || !std::isfinite(gp)) continue;
        const double curvature = (gp - 2 * g0 + gm) / (h * h) / g0;  // d = 1
        const double gloc = law.fluidity(mu[k], syy[k]);
        const double drive = std::fabs(mu[k] - law.mu_s) * (1 - gloc / g0);
        out.fluidity.push_back({int(fi), p.y[k], curvature, drive, mu[k] > law.mu_s});
      }
    }
    // slope through the origin, with its error from the scatter
    double sxy = 0, sxx = 0;
    for (const auto& q : out.fluidity) sxy += q.drive * q.curvature, sxx += q.drive * q.drive;
    if (out.fluidity.size() >= 3 && sxx > 0 && sxy > 0) {
      const double slope = sxy / sxx;
      double r2 = 0;
      for (const auto& q : out.fluidity) r2 += std::pow(q.curvature - slope * q.drive, 2);
      const double slope_err = std::sqrt(r2 / double(out.fluidity.size() - 1) / sxx);
      out.A_from_fluidity = 1 / std::sqrt(slope);
      out.A_from_fluidity_err = 0.5 * out.A_from_fluidity * slope_err / slope;
    }
  }

  // ---- the claims
  const int B = options.bootstrap;
  const auto pooled = [&](const std::string& model, const std::string& q, const std::string& layer) {
    for (const auto& s : out.pooled_scores)
      if (s.model == model && s.quantity == q && s.layer == layer) return s;
    return PooledScore{};
  };
  {
    Claim c{"local_law_mu_s", "the local law mu = mu_s + b I fits PS with mu_s = 0.26", 0.26};
    if (out.have_law) c.ours = out.linear.mu_s, c.err = out.linear.mu_s_err;
    c.note = out.have_law ? "linear fit over " + std::to_string(out.linear.points) + " PS runs, chi2/dof " +
                                num(out.linear.chi2_per_dof) +
                                (out.jop.ok ? "; Jop et al.: mu_s = " + num(out.jop.mu_s, "%.4f") + " +- " +
                                                  num(out.jop.mu_s_err, "%.2g") + ", chi2/dof " + num(out.jop.chi2_per_dof)
                                            : "")
                          : out.law_note;
    judge_absolute(c, 0.02);
    out.claims.push_back(c);
  }
  {
    Claim c{"local_law_b", "... and b = 1.1", 1.1};
    if (out.have_law) c.ours = out.linear.b, c.err = out.linear.b_err;
    judge_factor(c, 1.25);
    out.claims.push_back(c);
  }
  // the study's claims are about its geometries (PSG, PF); other flows are in the figures and scores
  std::vector<const StripPoint*> study_strips;
  for (const auto& s : out.strips)
    if (s.in_study) study_strips.push_back(&s);
  std::vector<const StripPoint*> below_scored, above_scored, below_quoted, above_quoted;
  for (const StripPoint* p : study_strips) {
    const StripPoint& s = *p;
    if (!s.scored) continue;
    (s.above ? above_scored : below_scored).push_back(&s);
    if (s.quoted) (s.above ? above_quoted : below_quoted).push_back(&s);
  }
  const std::string quoted_note = "strips more than " + num(options.wall_margin) +
                                  " d from the walls with a strain |shear rate| T >= " + num(options.min_strain) +
                                  " over the measurement";
  {
    Claim c{"creep_below_yield", "sub-yield layers creep: I > 0 where mu < mu_s (Fig. 1d, 1f)", 1.0};
    int creeping = 0;
    double span = 0, i_min = 1e300;
    for (const auto* s : below_scored)
      if (s->I > 2 * s->I_err && s->I > 0) {
        ++creeping;
        if (std::isfinite(s->y0_distance)) span = std::max(span, s->y0_distance);
        i_min = std::min(i_min, s->I);
      }
    if (!below_scored.empty()) {
      c.ours = double(creeping) / double(below_scored.size());
      c.err = std::sqrt(c.ours * (1 - c.ours) / double(below_scored.size()));
      c.note = "fraction of the " + std::to_string(below_scored.size()) +
               " scored sub-yield strips with I > 2 errors; creep reaches " + num(span) + " d from the yield point" +
               (creeping ? ", down to I = " + num(i_min) : "");
    } else {
      c.note = "no sub-yield strips";
    }
    judge_absolute(c, 0.1);
    out.claims.push_back(c);
  }
  int ps_strips = 0, ps_caged = 0;
  for (const StudyRun* r : out.ps_runs)
    if (const auto* caged = column(r->data.profiles, "caged"))
      for (double v : caged->value) ++ps_strips, ps_caged += v > 0.5;
  {
    Claim c{"caging_below_yield", "MSDs show a caging plateau in sub-yield layers (Fig. 2b, 2c)", 1.0};
    int n = 0;
    for (const auto* s : below_quoted) n += s->caged;
    if (!below_quoted.empty()) {
      c.ours = double(n) / double(below_quoted.size());
      c.err = std::sqrt(std::max(c.ours * (1 - c.ours), 0.25 / double(below_quoted.size())) / double(below_quoted.size()));
    }
    c.note = "fraction of the " + std::to_string(below_quoted.size()) + " quoted sub-yield strips (" + quoted_note +
             ") that are caged (alpha dips significantly below 0.5 before the onset of diffusion)";
    judge_absolute(c, 0.3);
    out.claims.push_back(c);
  }
  {
    Claim c{"no_caging_above_yield", "no caging above yield, nor in plane shear even at low I", 0.0};
    int n = 0;
    for (const auto* s : above_quoted) n += s->caged;
    const int total = int(above_quoted.size()) + ps_strips;
    if (total > 0) {
      c.ours = double(n + ps_caged) / double(total);
      c.err = std::sqrt(std::max(c.ours * (1 - c.ours), 0.25 / double(total)) / double(total));
    }
    c.note = "caged: " + std::to_string(n) + " of " + std::to_string(above_quoted.size()) +
             " quoted above-yield strips of the walled flows, " + std::to_string(ps_caged) + " of " +
             std::to_string(ps_strips) + " PS strips";
    judge_absolute(c, 0.1);
    out.claims.push_back(c);
  }
  {
    Claim c{"mu_0_from_caging", "caging marks the yield: mu_0 = 0.26 read from where caging starts", 0.26};
    double caged_max = -1, free_min = 1e300;
    for (const auto* s : below_quoted) if (s->caged) caged_max = std::max(caged_max, s->mu);
    for (const auto* s : above_quoted) if (s->caged) caged_max = std::max(caged_max, s->mu);
    for (const StripPoint* s : study_strips)
      if (s->quoted && !s->caged && s->mu > caged_max) free_min = std::min(free_min, s->mu);
    if (caged_max >= 0 && free_min < 1e299) c.ours = 0.5 * (caged_max + free_min), c.err = 0.5 * (free_min - caged_max);
    c.note = caged_max < 0 ? "no quoted strip is caged" : "midway between the largest mu of a caged strip and the next mu of a strip that is not";
    judge_absolute(c, 0.02);
    out.claims.push_back(c);
  }
  // a median over the quoted strips of the study's flows, judged within a factor
  const auto median_claim = [&](Claim c, double StripPoint::*field, double factor, const std::string& what) {
    std::vector<double> v;
    for (const StripPoint* s : study_strips)
      if (s->quoted && s->*field > 0) v.push_back(s->*field);
    const auto m = median_bootstrap(v, B);
    c.ours = m.value, c.err = m.err;
    c.note = "median over " + std::to_string(m.n) + " quoted strips" + what;
    judge_factor(c, factor);
    out.claims.push_back(c);
  };
  {
    // the strict onset of the run files, for the notes
    std::vector<double> strict, strict_msd;
    for (const StripPoint* s : study_strips)
      if (s->quoted && s->onset_strain > 0) strict.push_back(s->onset_strain), strict_msd.push_back(s->msd_at_onset);
    const std::string also = "; the stricter onset of the run files (alpha within 0.1 of 1 at every later lag) gives a median of ";
    median_claim({"diffusion_onset_strain", "diffusion sets in after t shear rate ~ 0.1 in all layers and flows (Fig. 2d)", 0.1},
                 &StripPoint::crossover_strain, 2.0,
                 ", at the crossover (the first lag at which the MSD reaches half of 2 D t, as the curves of Fig. 2d join "
                 "the diffusive line)" + also + num(median(strict)) + " over " + std::to_string(strict.size()) + " strips");
    median_claim({"msd_at_onset", "the MSD at the onset is ~ 1e-2 d^2 (a displacement of 0.1 d)", 0.01},
                 &StripPoint::msd_at_crossover, 3.0, ", d^2, at the crossover" + also + num(median(strict_msd)) + " d^2");
  }
  const auto ratio_claim = [&](const std::string& id, const std::string& paper, double value,
                               const std::vector<const StripPoint*>& strips, bool by_dv, double factor) {
    Claim c{id, paper, value};
    std::vector<double> v;
    for (const auto* s : strips) {
      const double den = by_dv ? s->dv : std::fabs(s->shear_rate);
      if (den > 0 && s->D > 0) v.push_back(s->D / den);
    }
    const auto m = median_bootstrap(v, B);
    c.ours = m.value, c.err = m.err;
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    c.note = "median over " + std::to_string(m.n) + " quoted strips" +
             (sorted.size() >= 4 ? ", quartiles " + num(sorted[sorted.size() / 4]) + " - " +
                                       num(sorted[3 * sorted.size() / 4])
                                 : "");
    judge_factor(c, factor);
    out.claims.push_back(c);
  };
  {
    std::vector<const StripPoint*> all = below_quoted;
    all.insert(all.end(), above_quoted.begin(), above_quoted.end());
    ratio_claim("D_over_d2_shear_rate", "D ~ 0.1 d^2 shear rate in all layers of PSG and PF (Fig. 3c)", 0.1, all,
                false, 2.0);
    ratio_claim("D_over_d2_shear_rate_below", "... including the sub-yield layers", 0.1, below_quoted, false, 2.0);
    ratio_claim("D_over_dv_d_above", "D ~ 0.1 dv d above yield (Fig. 3a)", 0.1, above_quoted, true, 2.0);
  }
  {
    Claim c{"D_over_dv_d_breaks_below", "below yield D falls below 0.1 dv d: the dv scaling breaks down (Fig. 3a)", 0.5};
    std::vector<double> a, b;
    for (const auto* s : above_quoted) if (s->dv > 0 && s->D > 0) a.push_back(s->D / s->dv);
    for (const auto* s : below_quoted) if (s->dv > 0 && s->D > 0) b.push_back(s->D / s->dv);
    const auto ma = median_bootstrap(a, B), mb = median_bootstrap(b, B);
    if (ma.value > 0 && std::isfinite(mb.value)) {
      c.ours = mb.value / ma.value;
      c.err = c.ours * std::hypot(mb.err / mb.value, ma.err / ma.value);
    }
    c.note = "ours: median D/(dv d) below yield over the median above (" + num(mb.value) + " / " + num(ma.value) +
             "); the study's figure puts the sub-yield points well below the line: claimed when <= 0.5";
    c.verdict = !std::isfinite(c.ours) ? "not measured" : c.ours <= 0.5 ? "reproduced" : c.ours <= 0.75 ? "partly" : "not reproduced";
    c.note = "tolerance: <= 0.5 reproduced, <= 0.75 partly; " + c.note;
    out.claims.push_back(c);
  }
  {
    Claim c{"dv_below_yield", "dv ~ d / t_i below yield: dv t_i / d does not depend on I (Fig. 3b)", 0.0};
    std::vector<double> x, y, w;
    for (const auto* s : below_scored)
      if (s->I > 0 && s->dv > 0 && s->sigma_yy > 0) {
        x.push_back(std::log10(s->I));
        y.push_back(std::log10(s->dv / std::sqrt(s->sigma_yy)));
        w.push_back(1.0);
      }
    const LinearFit fit = weighted_linear_fit({x}, y, w);
    if (fit.ok) c.ours = fit.coef[1], c.err = fit.err[1];
    c.note = "slope of log(dv t_i / d) against log I over " + std::to_string(x.size()) +
             " scored sub-yield strips (t_i = d sqrt(rho / sigma_yy) of the strip)";
    judge_absolute(c, 0.15);
    out.claims.push_back(c);
  }
  {
    // I = c |mu - mu_0|^p (|y - y_0| / d)^q over sub-yield strips far from y_0 (x > 0.3, where
    // F-(x) ~ A_s / x^2): the study's p = -1, q = -2
    std::vector<double> a, b, y, w;
    for (const auto* s : below_scored) {
      const double dmu = std::fabs(s->mu - out.law.mu_s);
      if (!(s->I > 0) || !(dmu > 0) || !(s->y0_distance > 0) || dmu * s->y0_distance < 0.3) continue;
      a.push_back(std::log10(dmu));
      b.push_back(std::log10(s->y0_distance));
      y.push_back(std::log10(s->I));
      const double rel = std::max(std::isfinite(s->I_err) ? s->I_err / s->I : 0.0, 0.05);
      w.push_back(1.0 / std::pow(rel / std::log(10.0), 2));
    }
    const LinearFit fit = weighted_linear_fit({a, b}, y, w);
    Claim cp{"collapse_exponent_mu", "far from y_0, I ~ A_s d^2 / (|mu - mu_0| |y - y_0|^2): the exponent of |mu - mu_0| is -1", -1.0};
    Claim cq{"collapse_exponent_y", "... and that of |y - y_0| is -2", -2.0};
    if (fit.ok) cp.ours = fit.coef[1], cp.err = fit.err[1], cq.ours = fit.coef[2], cq.err = fit.err[2];
    cp.note = cq.note = "fit of log I over " + std::to_string(y.size()) +
                        " scored sub-yield strips with x = |mu - mu_0| |y - y_0| / d >= 0.3 of all walled flows";
    judge_absolute(cp, 0.3);
    judge_absolute(cq, 0.5);
    out.claims.push_back(cp);
    out.claims.push_back(cq);
  }
  {
    Claim a{"collapse_A_s", "the collapse F-(x) = A_s / (x^2 + B_s sqrt x) with A_s = 0.002 (Fig. 4c)", 0.002};
    Claim b{"collapse_B_s", "... and B_s = 0.03", 0.03};
    if (out.scaling_pooled.A_s.ok) {
      a.ours = out.scaling_pooled.A_s.value, a.err = out.scaling_pooled.A_s.err;
      b.ours = out.scaling_pooled.B_s.value, b.err = out.scaling_pooled.B_s.err;
    }
    a.note = b.note = "one fit over the " + std::to_string(out.scaling_pooled.A_s.points) +
                      " scored sub-yield strips of all walled flows, chi2/dof " + num(out.scaling_pooled.A_s.chi2_per_dof);
    judge_factor(a, 2.0);
    judge_factor(b, 3.0);
    out.claims.push_back(a);
    out.claims.push_back(b);
  }
  for (const char* q : {"I", "D"}) {
    const PooledScore s = pooled("scaling@paper", q, "below");
    Claim c{std::string("prediction_") + q + "_below_yield",
            std::string("the scaling with A_s = 0.002, B_s = 0.03 predicts ") + (q[0] == 'I' ? "I" : "D = 0.1 d^2 shear rate") +
                " in the sub-yield layers of every flow (Fig. 5)",
            0.0};
    c.ours = s.rms, c.err = s.err;
    const PooledScore o = pooled("scaling@others", q, "below");
    c.note = "RMS of log10(prediction / DEM) over " + std::to_string(s.strips) +
             " sub-yield strips of all flows, error-bar weighted, bootstrap error" +
             (std::isfinite(o.rms) ? "; with A_s, B_s fitted on the other flows: " + num(o.rms) + " +- " + num(o.err, "%.2g") : "");
    judge_absolute(c, 0.3);
    out.claims.push_back(c);
  }
  return out;
}

namespace {
// mean and error of one value over the seeds that have it (NaN for none)
ScalarWithError over_seeds(const std::vector<double>& v, const std::vector<double>& e) {
  if (v.empty()) return {kNaN, kNaN};
  const double n = double(v.size());
  double m = 0, ee = 0;
  for (double x : v) m += x;
  m /= n;
  for (double x : e) ee += std::isfinite(x) ? x * x : 0;
  const double scatter = error_of_mean(v);
  const double blocks = std::sqrt(ee) / n;
  if (v.size() == 1) return {m, e.empty() ? kNaN : e[0]};
  return {m, v.size() == 2 ? std::max(scatter, blocks) : scatter};
}
}  // namespace

RunData merge_seeds(const std::vector<const RunData*>& seeds) {
  if (seeds.empty()) throw std::invalid_argument("merge_seeds: no runs");
  RunData out = *seeds.front();
  if (seeds.size() == 1) return out;
  std::size_t strips = out.profiles.y.size();
  for (const RunData* r : seeds) {
    strips = std::min(strips, r->profiles.y.size());
    if (r->msd.t.size() != out.msd.t.size()) throw InputError("seeds of one flow with different MSD lags");
  }
  out.profiles.y.resize(strips);
  for (auto& [name, col] : out.profiles.columns) {
    col.value.resize(strips), col.err.resize(strips), col.count.resize(strips);
    for (std::size_t k = 0; k < strips; ++k) {
      std::vector<double> v, e;
      std::int64_t count = 0;
      for (const RunData* r : seeds) {
        auto it = r->profiles.columns.find(name);
        if (it == r->profiles.columns.end() || !std::isfinite(it->second.value[k])) continue;
        v.push_back(it->second.value[k]);
        e.push_back(k < it->second.err.size() ? it->second.err[k] : kNaN);
        count += k < it->second.count.size() ? it->second.count[k] : 0;
      }
      const ScalarWithError m = over_seeds(v, e);
      col.value[k] = m.value, col.err[k] = m.err, col.count[k] = count;
    }
  }
  const std::size_t lags = out.msd.t.size();
  out.msd.strips = int(std::min<std::size_t>(std::size_t(out.msd.strips), strips));
  const auto average = [&](std::vector<double> MsdTable::*field, std::size_t n) {
    std::vector<double> acc(n, 0.0);
    std::vector<int> used(n, 0);
    for (const RunData* r : seeds)
      for (std::size_t i = 0; i < n && i < (r->msd.*field).size(); ++i)
        if (std::isfinite((r->msd.*field)[i])) acc[i] += (r->msd.*field)[i], ++used[i];
    for (std::size_t i = 0; i < n; ++i) acc[i] = used[i] ? acc[i] / used[i] : kNaN;
    out.msd.*field = acc;
  };
  const std::size_t cells = std::size_t(out.msd.strips) * lags;
  average(&MsdTable::value, cells);
  average(&MsdTable::alpha, cells);
  average(&MsdTable::alpha_err, cells);
  average(&MsdTable::bulk_value, lags);
  out.msd.count.assign(cells, 0);
  for (const RunData* r : seeds)
    for (std::size_t i = 0; i < cells && i < r->msd.count.size(); ++i) out.msd.count[i] += r->msd.count[i];
  for (auto& [name, b] : out.bulk) {
    std::vector<double> v, e;
    for (const RunData* r : seeds)
      if (r->bulk.count(name) && std::isfinite(r->bulk.at(name).value))  // as the profiles: seeds without one skipped
        v.push_back(r->bulk.at(name).value), e.push_back(r->bulk.at(name).err);
    b = over_seeds(v, e);
  }
  out.stats.wall_seconds = 0;
  for (const RunData* r : seeds) {
    out.stats.wall_seconds += r->stats.wall_seconds;
    out.steady = out.steady && r->steady;
  }
  out.warnings.push_back("merged from " + std::to_string(seeds.size()) + " seeds");
  return out;
}

RunData with_mean_pressure(const RunData& data) {
  RunData out = data;
  const auto recompute = [](double sxx, double syy, double sxy, double rate, double& p, double& mu, double& I) {
    p = 0.5 * (sxx + syy);
    mu = p > 0 ? std::fabs(sxy) / p : kNaN;
    I = p > 0 ? std::fabs(rate) / std::sqrt(p) : kNaN;  // d = rho = 1
  };
  auto& c = out.profiles.columns;
  if (c.count("sigma_xx") && c.count("sigma_yy") && c.count("sigma_xy") && c.count("shear_rate"))
    for (std::size_t k = 0; k < out.profiles.y.size(); ++k) {
      const double syy = c["sigma_yy"].value[k];
      double p, mu, I;
      recompute(c["sigma_xx"].value[k], syy, c["sigma_xy"].value[k], c["shear_rate"].value[k], p, mu, I);
      const double scale = syy > 0 ? p / syy : kNaN;  // relative errors kept
      c["sigma_yy"].value[k] = p, c["sigma_yy"].err[k] *= scale;
      if (c["mu"].value[k] > 0) c["mu"].err[k] *= mu / c["mu"].value[k];
      c["mu"].value[k] = mu;
      if (c["inertial_number"].value[k] > 0) c["inertial_number"].err[k] *= I / c["inertial_number"].value[k];
      c["inertial_number"].value[k] = I;
    }
  auto& b = out.bulk;
  if (b.count("sigma_xx") && b.count("sigma_yy") && b.count("sigma_xy") && b.count("shear_rate")) {
    double p, mu, I;
    recompute(b["sigma_xx"].value, b["sigma_yy"].value, b["sigma_xy"].value, b["shear_rate"].value, p, mu, I);
    if (b["mu"].value > 0) b["mu"].err *= mu / b["mu"].value;
    if (b["inertial_number"].value > 0) b["inertial_number"].err *= I / b["inertial_number"].value;
    b["mu"].value = mu, b["inertial_number"].value = I, b["sigma_yy"].value = p;
  }
  return out;
}

std::vector<SensitivityRow> sensitivity(const std::vector<StudyRun>& runs, const StudyResult& baseline) {
  const auto row = [](const std::string& name, const StudyResult& r) {
    SensitivityRow out{name, {}};
    out.values.push_back({"mu_s", r.linear.mu_s});
    out.values.push_back({"b", r.linear.b});
    for (const auto& f : r.pooled_fits) out.values.push_back({f.key, f.fit.ok ? f.fit.value : kNaN});
    out.values.push_back({"A_s", r.scaling_pooled.A_s.ok ? r.scaling_pooled.A_s.value : kNaN});
    out.values.push_back({"B_s", r.scaling_pooled.B_s.ok ? r.scaling_pooled.B_s.value : kNaN});
    for (const char* id : {"creep_below_yield", "D_over_d2_shear_rate", "D_over_dv_d_above", "prediction_I_below_yield"})
      for (const auto& c : r.claims)
        if (c.id == id) out.values.push_back({id, c.ours});
    for (const auto& s : r.pooled_scores)
      if (s.quantity == "I" && s.layer == "below" && s.model.find("@others") != std::string::npos)
        out.values.push_back({s.model + " I below", s.rms});
    // the predictions from the scene's statics alone: mean over flows of their I score
    for (const auto& m : continuum::all_model_names()) {
      double sum = 0;
      int n = 0;
      for (const auto& f : r.flows)
        for (const auto& sc : f.compare.scores)
          if (sc.model == m + "@scene" && std::isfinite(sc.I.all)) sum += sc.I.all, ++n;
      out.values.push_back({m + "@scene I (mean over flows)", n ? sum / n : kNaN});
    }
    return out;
  };
  std::vector<SensitivityRow> rows = {row("baseline (P = sigma_yy, wall margin " + num(baseline.options.wall_margin) + " d)", baseline)};
  StudyOptions o = baseline.options;
  o.bootstrap = 0;  // scores only
  {
    std::vector<StudyRun> mean = runs;
    for (auto& r : mean) r.data = with_mean_pressure(r.data);
    rows.push_back(row("P = (sigma_xx + sigma_yy) / 2", analyse_study(mean, o)));
  }
  {
    std::vector<StudyRun> measured = runs;
    int changed = 0;
    for (auto& r : measured) {
      const auto it = r.data.series.find("separation");
      if (r.scene.geometry == Geometry::plane_shear || it == r.data.series.end() || it->second.empty()) continue;
      double mean = 0;
      for (double v : it->second) mean += v;
      r.scene.box.height = mean / double(it->second.size());
      ++changed;
    }
    if (changed) rows.push_back(row("statics on the measured wall separation", analyse_study(measured, o)));
  }
  for (double margin : {1.0, 4.0}) {
    StudyOptions m = o;
    m.wall_margin = margin;
    rows.push_back(row("wall margin " + num(margin) + " d", analyse_study(runs, m)));
  }
  return rows;
}

}  // namespace nlgran::compare

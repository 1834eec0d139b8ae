#include "apps/report_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <algorithm>
#include <functional>

#include "apps/plot_script.h"
#include "core/quantities.h"
#include "continuum/scaling_model.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_writer.h"

namespace nlgran::apps {

namespace {
std::string fmt(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void json_rms(JsonWriter& j, const std::string& prefix, const compare::LogRms& r) {
  j.value(prefix + "_log_rms", r.all).value(prefix + "_log_rms_below", r.below).value(prefix + "_log_rms_above", r.above);
  j.value(prefix + "_strips", (long long)r.strips);
}

void json_score(JsonWriter& j, const compare::ModelScore& s) {
  j.begin_object(s.model);
  j.value("mode", s.mode);
  json_rms(j, "I", s.I);
  json_rms(j, "D", s.D);
  j.value("zero_strips", (long long)std::max(s.I.zero_strips, s.D.zero_strips));
  j.value("runtime_seconds", s.runtime_seconds);
  j.value("status", s.status);
  j.end_object();
}

void json_fit(JsonWriter& j, const std::string& name, const compare::ParameterFit& f) {
  j.begin_object(name);
  j.value("value", f.value).value("err", f.err).value("chi2_per_dof", f.chi2_per_dof);
  j.value("points", (long long)f.points).value("status", f.status);
  j.end_object();
}

void write_file(const std::string& path, const std::string& text) { write_text_file(path, "report file", text); }

using plot::dat;
using plot::literal;

// One colour per model, the same in every panel and figure; dashed for the time-dependent ngf
// (it lies on the steady one in a steady flow).
std::string model_style(const std::string& model) {
  const std::string base = model.substr(0, model.find('@'));
  static const char* known[][2] = {{"local", "#000000"}, {"ngf", "#1f77b4"}, {"ngf-dynamic", "#ff7f0e"},
                                   {"scaling", "#d62728"}, {"gradient", "#2ca02c"}};
  for (std::size_t k = 0; k < 5; ++k)
    if (base == known[k][0])
      return std::string("lw 2 lc rgb '") + known[k][1] + "'" + (base == "ngf-dynamic" ? " dt 2" : "");
  return "lw 2 lc rgb '" + plot::colour(int(std::hash<std::string>{}(base) % 10)) + "'";
}
const char* kDem = "lc rgb '#404040'";

// The panels of the model figures: the models on the run's stress with the scene's parameters, with
// their fitted parameter, and on the scene's statics (each at most 5 models beside the DEM).
struct Panel {
  std::string suffix, title;
};
const Panel kPanels[] = {{"", "on the DEM stress, the scene's parameters"},
                         {"@fitted", "on the DEM stress, fitted parameters"},
                         {"@scene", "on the scene's statics"}};
std::string suffix_of(const std::string& model) {
  const auto at = model.find('@');
  return at == std::string::npos ? "" : model.substr(at);
}

/// The yield positions (dashed grey, labelled) and the wall margins left out of the scores (shaded).
std::string marks(const std::vector<double>& yield, double margin, double top, bool walled) {
  std::ostringstream g;
  for (std::size_t k = 0; k < yield.size(); ++k)
    g << "  set arrow " << 10 + k << " from graph 0, first " << dat(yield[k]) << " to graph 1, first " << dat(yield[k])
      << " nohead dt 3 lw 1.5 lc rgb '#707070' front\n"
      << "  set label " << 10 + k << " 'yield' at graph 0.02, first " << dat(yield[k]) << " offset 0,0.6 tc rgb '#707070' front\n";
  if (walled && margin > 0) {
    g << "  set object 1 rect from graph 0, first 0 to graph 1, first " << dat(margin)
      << " fc rgb '#ececec' fs solid 1.0 noborder behind\n"
      << "  set object 2 rect from graph 0, first " << dat(top - margin) << " to graph 1, first " << dat(top)
      << " fc rgb '#ececec' fs solid 1.0 noborder behind\n"
      << "  set label 20 'not scored (wall)' at graph 0.98, first " << dat(0.5 * margin) << " right tc rgb '#909090' font ',8'\n";
  }
  return g.str();
}

void draw_run_figures(plot::Figures& F, const compare::CompareResult& r, const RunFile& run, const Scene& scene) {
  const ProfileTable& p = run.data.profiles;
  const auto has = [&](const char* n) { return p.columns.count(n) > 0; };
  const auto v = [&](const char* n, std::size_t k) { return has(n) ? p.columns.at(n).value[k] : NAN; };
  const auto e = [&](const char* n, std::size_t k) { return has(n) ? p.columns.at(n).err[k] : NAN; };
  const double mu_s = scene.model.mu_s;
  const bool walled = scene.geometry != Geometry::plane_shear;
  const double w = p.y.size() > 1 ? p.y[1] - p.y[0] : 1.0;
  const double top = p.y.empty() ? 0 : p.y.back() + 0.5 * w;
  const std::vector<double> yield = walled && has("mu") ? continuum::yield_points(p.y, p.columns.at("mu").value, mu_s)
                                                          : std::vector<double>{};
  const std::string mark = marks(yield, r.options.wall_margin, top, walled);
  const std::string ylabel = walled ? "  set ylabel 'y / d (from the bottom wall line)'\n  set yrange [0:" + dat(top) + "]\n"
                                    : "  set ylabel 'y / d (in the periodic cell)'\n  set yrange [0:" + dat(top) + "]\n";

  // ---- data: the DEM's strips, one line each (NaN where not measured), and every model
  {
    std::ostringstream d;
    d << "# 1 y, 2 mu, 3 mu_err, 4 I, 5 I_err, 6 D, 7 D_err, 8 dv, 9 dv_err, 10 |shear_rate|, 11 shear_rate_err, "
         "12 caged, 13 vx_transport, 14 vx_transport_err, 15 phi, 16 phi_err, 17 sigma_yy, 18 sigma_yy_err, "
         "19 |sigma_xy|, 20 sigma_xy_err, 21 alpha_min, 22 alpha_min_err, 23 above yield (1/0)\n";
    for (std::size_t k = 0; k < p.y.size(); ++k)
      d << dat(p.y[k]) << ' ' << dat(v("mu", k)) << ' ' << dat(e("mu", k)) << ' ' << dat(v("inertial_number", k)) << ' '
        << dat(e("inertial_number", k)) << ' ' << dat(v("diffusivity", k)) << ' ' << dat(e("diffusivity", k)) << ' '
        << dat(v("dv", k)) << ' ' << dat(e("dv", k)) << ' ' << dat(std::fabs(v("shear_rate", k))) << ' '
        << dat(e("shear_rate", k)) << ' ' << dat(v("caged", k)) << ' ' << dat(v("vx_transport", k)) << ' '
        << dat(e("vx_transport", k)) << ' ' << dat(v("phi", k)) << ' ' << dat(e("phi", k)) << ' '
        << dat(v("sigma_yy", k)) << ' ' << dat(e("sigma_yy", k)) << ' ' << dat(std::fabs(v("sigma_xy", k))) << ' '
        << dat(e("sigma_xy", k)) << ' ' << dat(v("alpha_min", k)) << ' ' << dat(e("alpha_min", k)) << ' '
        << (v("mu", k) > mu_s ? 1 : 0) << '\n';
    F.data("dem.dat", d.str());
  }
  // PS has no wall to fix the velocity: the models' vx (integrated from 0) is drawn shifted to the DEM's mean
  double dem_vx_mean = 0;
  if (!walled && has("vx_transport") && !p.y.empty()) {
    for (double x : p.columns.at("vx_transport").value) dem_vx_mean += x;
    dem_vx_mean /= double(p.y.size());
  }
  for (const auto& m : r.predictions) {
    double shift = 0;
    if (!walled && !m.vx.empty()) {
      double mean = 0;
      for (double x : m.vx) mean += x;
      shift = dem_vx_mean - mean / double(m.vx.size());
    }
    std::ostringstream d;
    d << "# " << m.model << " (" << m.mode << "): 1 y, 2 mu, 3 I, 4 D, 5 vx (PS: shifted to the DEM's mean), 6 pressure\n";
    for (std::size_t k = 0; k < m.y.size(); ++k)
      d << dat(m.y[k]) << ' ' << dat(m.mu[k]) << ' ' << dat(m.inertial_number[k]) << ' ' << dat(m.diffusivity[k]) << ' '
        << dat(m.vx[k] + shift) << ' ' << dat(m.pressure[k]) << '\n';
    F.data("model_" + m.model + ".dat", d.str());
  }
  std::vector<const Panel*> panels;
  for (const Panel& pn : kPanels)
    for (const auto& m : r.predictions)
      if (suffix_of(m.model) == pn.suffix) {
        panels.push_back(&pn);
        break;
      }

  // ---- I(y) and D(y): DEM with error bars beside each panel of models
  auto model_profiles = [&](const std::string& name, const std::string& xlabel, int dem_col, int model_col,
                            const std::string& title, const std::string& caption) {
    std::ostringstream g;
    const int n = int(std::max<std::size_t>(1, panels.size()));
    g << "  set multiplot layout 1," << n << "\n  set bmargin 9; set lmargin 9; set tmargin 3\n";
    for (const Panel* pn : panels) {
      g << "  unset arrow; unset label; unset object\n" << plot::log_axis("x") << "  set xlabel '" << xlabel << "'\n"
        << ylabel << mark << "  set title " << literal(pn->title) << "\n  set key outside below maxrows 3\n"
        << "  plot 'dem.dat' using " << dem_col << ":1:($" << dem_col << "-$" << dem_col + 1 << "):($" << dem_col << "+$"
        << dem_col + 1 << ") with xerrorbars pt 7 ps 0.8 " << kDem << " title 'DEM'";
      for (const auto& m : r.predictions)
        if (suffix_of(m.model) == pn->suffix)
          g << ", \\\n    'model_" << m.model << ".dat' using " << model_col << ":1 with lines " << model_style(m.model)
            << " title " << literal(m.model.substr(0, m.model.find('@')));  // the panel's title says which set
      g << "\n";
    }
    g << "  unset multiplot\n";
    F.add(name, title, caption, g.str(), 80 + 400 * n, 680, true);
  };
  const std::string common = "The shaded bands are the strips within " + plot::fmt(r.options.wall_margin) +
                             " d of a wall, left out of the scores; dashed: where the DEM mu crosses mu_s = " +
                             plot::fmt(mu_s) + ".";
  if (!panels.empty()) {
    model_profiles("profiles_I", "inertial number I", 4, 3, "I(y): the DEM and every model",
                   "DEM strips with their error bars; each panel one set of model runs. " + common);
    model_profiles("profiles_D", "diffusivity D / (d^2/t_i)", 6, 4, "D(y): the DEM and every model",
                   "DEM diffusivity where the strip's MSD has a diffusive window. " + common);
  }

  // ---- the flow: mu, stresses, packing fraction, velocity
  {
    const ModelPrediction* statics = nullptr;
    for (const auto& m : r.predictions)
      if (m.model == "local@scene") statics = &m;
    std::ostringstream g;
    g << "  set multiplot layout 1,4\n  set key outside below maxrows 3\n  set bmargin 9; set lmargin 9\n";
    auto panel = [&](const std::string& xlabel) {
      g << "  unset arrow; unset label; unset object\n  set xlabel '" << xlabel << "'\n" << ylabel << mark
        << "  set format x '%.3g'; set xtics rotate by -40 left\n";
    };
    panel("stress ratio mu");
    g << "  set arrow 1 from " << dat(mu_s) << ", graph 0 to " << dat(mu_s) << ", graph 1 nohead dt 2 lc rgb '#d62728'\n"
      << "  plot 'dem.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.8 " << kDem << " title 'DEM'"
      << (statics ? ", 'model_local@scene.dat' using 2:1 with lines lw 2 lc rgb '#1f77b4' title 'statics of the scene'" : "")
      << ", NaN with lines dt 2 lc rgb '#d62728' title " << literal("mu_s = " + plot::fmt(mu_s)) << "\n";
    panel("stress / P");
    g << "  plot 'dem.dat' using 17:1:($17-$18):($17+$18) with xerrorbars pt 7 ps 0.8 lc rgb '#1f77b4' title 'sigma_{yy}', "
         "'' using 19:1:($19-$20):($19+$20) with xerrorbars pt 5 ps 0.8 lc rgb '#d62728' title '|sigma_{xy}|'"
      << (statics ? ", 'model_local@scene.dat' using 6:1 with lines lw 1.5 lc rgb '#1f77b4' title 'statics sigma_{yy}'" : "") << "\n";
    panel("packing fraction phi");
    g << "  plot 'dem.dat' using 15:1:($15-$16):($15+$16) with xerrorbars pt 7 ps 0.8 " << kDem << " title 'DEM'\n";
    panel("v_x / (d/t_i)");
    g << "  set key inside top left Left reverse\n  plot 'dem.dat' using 13:1:($13-$14):($13+$14) with xerrorbars pt 7 ps 0.8 " << kDem << " title 'DEM (transport)'";
    for (const auto& m : r.predictions)
      if (suffix_of(m.model).empty())
        g << ", \\\n    'model_" << m.model << ".dat' using 5:1 with lines " << model_style(m.model) << " title " << literal(m.model);
    g << "\n  unset multiplot\n";
    F.add("profiles_flow", "mu(y), stresses, packing fraction and velocity",
          "The DEM's stress ratio (with mu_s and the scene's statics), sigma_yy and |sigma_xy| (contact + kinetic), "
          "packing fraction and transport velocity, with the models' velocity on the DEM stress. " + common,
          g.str(), 1500, 680, true);
  }

  // ---- diffusivity against d^2 |shear rate| and dv d; dv against I
  {
    std::ostringstream g;
    const double kD = scene.model.diffusivity_coefficient;
    g << "  set multiplot layout 1,3\n  set key top left\n" << plot::log_axis("xy")
      << "  set ylabel 'D / (d^2/t_i)'\n  set xlabel 'd^2 |shear rate| / (d^2/t_i)'\n"
      << "  plot 'dem.dat' using ($23==1?$10:NaN):6:11:7 with xyerrorbars pt 7 ps 0.8 lc rgb '#1f77b4' title 'above yield', "
         "'' using ($23==0?$10:NaN):6:11:7 with xyerrorbars pt 6 ps 0.8 lc rgb '#1f77b4' title 'below yield', "
      << "x * " << dat(kD) << " lw 1.5 lc rgb '#000000' title " << literal("D = " + plot::fmt(kD) + " d^2 |shear rate|") << "\n"
      << "  set xlabel 'dv d / (d^2/t_i)'\n"
      << "  plot 'dem.dat' using ($23==1?$8:NaN):6:9:7 with xyerrorbars pt 7 ps 0.8 lc rgb '#d62728' title 'above yield', "
         "'' using ($23==0?$8:NaN):6:9:7 with xyerrorbars pt 6 ps 0.8 lc rgb '#d62728' title 'below yield', "
         "x * 0.1 lw 1.5 lc rgb '#000000' title " << literal("D = 0.1 dv d") << "\n"
      << "  set xlabel 'inertial number I'\n  set ylabel 'dv t_i / d'\n"
      << "  plot 'dem.dat' using ($23==1?$4:NaN):8:5:9 with xyerrorbars pt 7 ps 0.8 lc rgb '#2ca02c' title 'above yield', "
         "'' using ($23==0?$4:NaN):8:5:9 with xyerrorbars pt 6 ps 0.8 lc rgb '#2ca02c' title 'below yield'\n"
      << "  unset multiplot\n";
    F.add("diffusivity_scaling", "D against d^2 shear rate and against dv d; dv against I",
          "Each point one strip (filled: mu > mu_s, open: below), with its error bars. The study finds D = 0.1 d^2 "
          "|shear rate| in every strip, and D = 0.1 dv d only above yield (below, dv stays near d/t_i).",
          g.str(), 1500, 560, true);
  }

  // ---- MSD per strip (absolute mu palette) and the smallest local exponent per strip
  const MsdTable& msd = run.data.msd;
  bool msd_points = false;
  {
    std::ostringstream d;
    d << "# per strip (gnuplot index = strip): t msd mu y\n";
    const std::size_t lags = msd.t.size();
    double mu_hi = mu_s + 0.1, mu_lo = mu_s - 0.02;
    for (int s = 0; s < msd.strips && std::size_t(s) < p.y.size(); ++s) {
      int n = 0;
      for (std::size_t l = 0; l < lags; ++l) {
        const double m = msd.value[std::size_t(s) * lags + l];
        if (m > 0 && std::isfinite(m)) {
          d << dat(msd.t[l]) << ' ' << dat(m) << ' ' << dat(v("mu", std::size_t(s))) << ' ' << dat(p.y[std::size_t(s)]) << '\n';
          ++n;
        }
      }
      if (n == 0) d << "NaN NaN NaN NaN\n";
      msd_points = msd_points || n > 0;
      if (std::isfinite(v("mu", std::size_t(s))))
        mu_hi = std::max(mu_hi, v("mu", std::size_t(s))), mu_lo = std::min(mu_lo, v("mu", std::size_t(s)));
      d << "\n\n";
    }
    mu_hi = std::ceil(mu_hi * 20) / 20, mu_lo = std::max(0.0, std::floor(mu_lo * 20) / 20);
    if (msd_points) {
      F.data("msd.dat", d.str());
      std::ostringstream g;
      g << "  set multiplot layout 1,2\n" << plot::log_axis("xy") << "  set xlabel 't / t_i'\n  set ylabel 'MSD of y / d^2'\n"
        << plot::palette_mu(mu_s, mu_hi, mu_lo) << "  set key top left\n"
        << "  plot 'msd.dat' using 1:2:3 with lines lw 1.5 lc palette notitle, x * 0 + 1 dt 3 lc rgb '#909090' title 'd^2'\n"
        << "  unset logscale; set format x '%g'; set format y '%g'; unset colorbox\n"
        << "  set xlabel 'smallest local exponent alpha_{min} of the MSD'\n" << ylabel << mark
        << "  set xrange [0:1.6]\n  set key outside below\n"
        << "  set arrow 1 from " << dat(scene.measure.caging_alpha) << ", graph 0 to " << dat(scene.measure.caging_alpha)
        << ", graph 1 nohead dt 2 lc rgb '#d62728'\n"
        << "  plot 'dem.dat' using 21:1:($21-$22):($21+$22) with xerrorbars pt 7 ps 0.8 " << kDem << " title 'DEM', "
        << "'' using ($12==1?$21:NaN):1 with points pt 6 ps 2 lc rgb '#d62728' title 'caged', "
        << "NaN with lines dt 2 lc rgb '#d62728' title " << literal("caging threshold " + plot::fmt(scene.measure.caging_alpha)) << "\n"
        << "  unset multiplot\n";
      F.add("msd", "MSD per strip and its smallest local exponent",
            "Left: the MSD of y of every strip, coloured by its mu (grey below mu_s). Right: the smallest local "
            "exponent d ln MSD / d ln t before diffusion per strip; a strip is caged when it is significantly "
            "below the threshold. " + common,
            g.str(), 1300, 600, true);
    }
  }

  // ---- collapse below yield: I / |mu - mu_s| against x = |mu - mu_s| |y - y_0| / d, with F-
  {
    std::ostringstream d;
    d << "# sub-yield strips: x I/|dmu| err(I/|dmu|)\n";
    int n = 0;
    for (std::size_t k = 0; k < p.y.size() && !yield.empty(); ++k) {
      if (!(v("mu", k) < mu_s) || !(v("inertial_number", k) > 0)) continue;
      double dist = 1e300;
      for (double y0 : yield) dist = std::min(dist, std::fabs(p.y[k] - y0));
      const double a = std::fabs(v("mu", k) - mu_s);
      d << dat(a * dist) << ' ' << dat(v("inertial_number", k) / a) << ' ' << dat(e("inertial_number", k) / a) << '\n';
      ++n;
    }
    if (n > 0) {
      F.data("collapse.dat", d.str());
      std::ostringstream g;
      g << plot::log_axis("xy") << "  set xlabel 'x = |mu - mu_s| |y - y_0| / d' noenhanced\n"
        << "  set ylabel 'I / |mu - mu_s|' noenhanced\n  F(x, A, B) = A / (x**2 + B * sqrt(x))\n  set samples 400\n"
        << "  set key bottom left\n  plot [1e-4:10] 'collapse.dat' using 1:2:3 with yerrorbars pt 7 ps 0.8 " << kDem
        << " title 'DEM, below yield'";
      if (r.scaling.A_s.ok && r.scaling.B_s.ok)
        g << ", F(x, " << dat(r.scaling.A_s.value) << ", " << dat(r.scaling.B_s.value) << ") lw 2 lc rgb '#d62728' title "
          << literal("F fitted here: A_s = " + plot::fmt(r.scaling.A_s.value) + ", B_s = " + plot::fmt(r.scaling.B_s.value));
      g << ", F(x, " << dat(scene.model.scaling_A) << ", " << dat(scene.model.scaling_B) << ") dt 2 lw 2 lc rgb '#1f77b4' title "
        << literal("F of the scene: A_s = " + plot::fmt(scene.model.scaling_A) + ", B_s = " + plot::fmt(scene.model.scaling_B))
        << "\n";
      F.add("collapse", "The sub-yield collapse",
            "Every sub-yield strip with its error bar; y_0 where the DEM mu crosses mu_s. The study's scaling: "
            "I / |mu - mu_s| = F(x) = A_s / (x^2 + B_s sqrt(x)).",
            g.str(), 900, 650, true);
    }
  }

  // ---- the time series: is the flow steady?
  {
    const auto& series = run.data.series;
    std::vector<std::string> names;
    for (const char* n : {"separation", "height", "top_wall_stress_ratio", "mu_contact", "sigma_yy", "top_wall_normal_stress",
                          "bottom_wall_normal_stress", "kinetic_energy", "mean_vx", "contacts_per_grain", "surface",
                          "base_stress_ratio"})
      if (series.count(n) && names.size() < 6) names.push_back(n);
    if (series.count("t") && !names.empty() && series.at("t").size() > 1) {
      std::ostringstream d;
      d << "# t";
      for (const auto& n : names) d << ' ' << n;
      d << '\n';
      const auto& t = series.at("t");
      for (std::size_t k = 0; k < t.size(); ++k) {
        d << dat(t[k]);
        for (const auto& n : names) d << ' ' << dat(series.at(n)[k]);
        d << '\n';
      }
      F.data("series.dat", d.str());
      std::ostringstream g;
      const int rows = names.size() > 3 ? 2 : 1, cols = int((names.size() + std::size_t(rows) - 1) / std::size_t(rows));
      g << "  set multiplot layout " << rows << "," << cols << "\n  set xlabel 't / t_i (from the start of the run)'\n";
      for (std::size_t k = 0; k < names.size(); ++k) {
        const auto tr = run.data.steadiness.find(names[k]);
        const auto q = run_quantity("series", names[k]);
        std::string title = names[k] + (q && q->units != "1" ? " / " + q->units : "");
        if (tr != run.data.steadiness.end())
          title += tr->second.steady ? " (steady)" : " (drifting: " + plot::fmt(tr->second.change) + " +- " +
                                                         plot::fmt(tr->second.change_err, "%.2g") + ")";
        g << "  set title " << literal(title) << "\n  plot 'series.dat' using 1:" << k + 2 << " with lines lw 1 lc rgb '"
          << plot::colour(int(k)) << "' notitle\n";
      }
      g << "  unset multiplot\n";
      F.add("series", "Time series of the measurement",
            "Sampled over the measurement; the title says whether the series drifted by more than 4 errors "
            "(a linear fit over the measurement).", g.str(), 1300, rows == 2 ? 700 : 400, false);
    }
  }

  // ---- error against run time: one row per model (and the DEM): its errors, and its run time
  {
    std::ostringstream d;
    d << "# row: name I_log_rms D_log_rms runtime_seconds (last row: the DEM, its own statistical error)\n";
    int rows = 0;
    for (const auto* list : {&r.scores, &r.fitted_scores})
      for (const auto& s : *list) {
        d << s.model << ' ' << dat(s.I.all) << ' ' << dat(s.D.all) << ' ' << dat(std::max(s.runtime_seconds, 1e-7)) << '\n';
        ++rows;
      }
    d << "DEM " << dat(std::log10(1 + r.dem.I_rel_err)) << ' ' << dat(std::log10(1 + r.dem.D_rel_err)) << ' '
      << dat(r.dem.wall_seconds) << '\n';
    F.data("error_vs_runtime.dat", d.str());
    std::ostringstream g;
    g << "  set multiplot layout 1,2\n  set yrange [" << rows + 0.7 << ":-0.7]\n  set ytics noenhanced\n"
      << "  set grid ytics lc rgb '#e0e0e0'\n  set key outside below\n  set bmargin 6\n" << plot::log_axis("x")
      << "  set xlabel 'RMS of log10(model / DEM) over the scored strips'\n  set lmargin 20\n"
      << "  plot 'error_vs_runtime.dat' using 2:0:ytic(1) with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'I', "
         "'' using 3:0 with points pt 5 ps 1.3 lc rgb '#d62728' title 'D'\n"
      << "  set xlabel 'run time / s'\n  set format y ''\n  set lmargin 4\n"
      << "  plot 'error_vs_runtime.dat' using 4:0 with points pt 9 ps 1.4 lc rgb '#404040' title 'run time'\n"
      << "  unset multiplot\n";
    F.add("error_vs_runtime", "Error against run time",
          "Each model's log-RMS error against the DEM (1 = a factor 10 off on average) beside its run time; the last "
          "row is the DEM: its own statistical error in the same units, and its wall time.",
          g.str(), 1100, 120 + 28 * (rows + 1), true);
  }
}
}  // namespace

ReportOutput write_report(const std::string& dir, const compare::CompareResult& r, const RunFile& run,
                          const Scene& scene) {
  ReportOutput out;
  ensure_directory(dir);
  plot::Figures F(dir + "/plots");
  draw_run_figures(F, r, run, scene);
  for (const auto& f : F.list()) out.plots.push_back(F.dir() + "/" + f.name + ".png");
  out.plotted = F.plotted();

  // ---- report.json
  JsonWriter j;
  j.begin_object();
  j.value("format", std::string("nlgran-report-1"));
  j.value("run", run.path).value("geometry", run.geometry).value("scene", scene.name);
  j.begin_object("models");
  for (const auto& s : r.scores) json_score(j, s);
  j.end_object();
  j.begin_object("fitted_models");
  for (const auto& s : r.fitted_scores) json_score(j, s);
  j.end_object();
  j.begin_object("dem");
  j.value("wall_seconds", r.dem.wall_seconds).value("simulated_time", r.dem.simulated_time);
  j.value("measured_time", r.dem.measured_time).value("grains", (long long)r.dem.grains);
  j.value("I_rel_err", r.dem.I_rel_err).value("D_rel_err", r.dem.D_rel_err);
  j.end_object();
  j.begin_object("fits");
  for (const auto& f : r.fits) json_fit(j, f.key.c_str(), f.fit);
  json_fit(j, "scaling_A", r.scaling.A_s);
  json_fit(j, "scaling_B", r.scaling.B_s);
  j.end_object();
  j.begin_object("checks");
  for (const auto& [k, v] : r.checks.values) j.value(k, v);
  j.end_object();
  j.begin_object("steadiness");
  j.flag("steady", run.data.steady);
  for (const auto& [name, tr] : run.data.steadiness) {
    j.begin_object(name);
    j.value("mean", tr.mean).value("change", tr.change).value("change_err", tr.change_err);
    j.flag("steady", tr.steady);
    j.end_object();
  }
  j.end_object();
  j.begin_object("parameters");
  j.value("local_law", scene.model.local_law);
  j.value("mu_s", scene.model.mu_s).value("b", scene.model.b).value("A", scene.model.A);
  j.value("mu_2", scene.model.mu_2).value("I_0", scene.model.I_0);
  j.value("scaling_A", scene.model.scaling_A).value("scaling_B", scene.model.scaling_B);
  j.value("diffusivity_coefficient", scene.model.diffusivity_coefficient).value("wall_margin", r.options.wall_margin);
  j.end_object();
  j.end_object();
  out.json = dir + "/report.json";
  write_file(out.json, j.str());

  // ---- report.md
  std::ostringstream md;
  md << "# nlgran report: " << scene.name << " (" << run.geometry << ")\n\n";
  md << "Run `" << run.path << "`: " << r.dem.grains << " grains, " << fmt(r.dem.simulated_time, "%.0f")
     << " t_i simulated (" << fmt(r.dem.measured_time, "%.0f") << " t_i measured) in " << fmt(r.dem.wall_seconds, "%.1f")
     << " s. DEM statistical error (median over strips): I " << fmt(100 * r.dem.I_rel_err, "%.1f") << "%, D "
     << fmt(100 * r.dem.D_rel_err, "%.1f") << "%.\n\n";
  if (!run.data.steadiness.empty()) {
    md << (run.data.steady ? "Steady: every series below changed by less than 4 errors over the measurement.\n\n"
                           : "**Not steady**: a series changed by more than 4 errors over the measurement (scores of "
                             "an unsteady run compare the models with a transient).\n\n");
    md << "| series | mean | change over the measurement | error | steady |\n|---|---|---|---|---|\n";
    for (const auto& [name, tr] : run.data.steadiness)
      md << "| " << name << " | " << fmt(tr.mean) << " | " << fmt(tr.change, "%.3g") << " | " << fmt(tr.change_err, "%.2g")
         << " | " << (tr.steady ? "yes" : "**no**") << " |\n";
    md << "\n";
  }
  md << "Scores: RMS of log10(model / DEM) over the strips more than " << r.options.wall_margin
     << " d from the walls, weighted by the DEM error bars; below / above yield by the DEM mu against mu_s = "
     << scene.model.mu_s << ".\n\n";
  md << "| model | mode | I all | I below | I above | D all | D below | D above | run time (s) | status |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto* list : {&r.scores, &r.fitted_scores})
    for (const auto& s : *list)
      md << "| " << s.model << " | " << s.mode << " | " << fmt(s.I.all, "%.3f") << " | " << fmt(s.I.below, "%.3f")
         << " | " << fmt(s.I.above, "%.3f") << " | " << fmt(s.D.all, "%.3f") << " | " << fmt(s.D.below, "%.3f")
         << " | " << fmt(s.D.above, "%.3f") << " | " << fmt(s.runtime_seconds, "%.2g") << " | " << s.status << " |\n";
  md << "\n(1.0 = a factor 10 off on average.) DEM: " << fmt(r.dem.wall_seconds, "%.1f") << " s, its own error "
     << fmt(std::log10(1 + r.dem.I_rel_err), "%.3f") << " (I) and " << fmt(std::log10(1 + r.dem.D_rel_err), "%.3f")
     << " (D) in the same units.\n\n";
  md << "## Fits\n\n| parameter | value | error | chi2/dof | strips | status |\n|---|---|---|---|---|---|\n";
  std::vector<std::pair<std::string, const compare::ParameterFit*>> fits;
  for (const auto& f : r.fits) fits.push_back({f.key + " (" + f.model + ")", &f.fit});
  fits.push_back({"A_s (scaling)", &r.scaling.A_s});
  fits.push_back({"B_s (scaling)", &r.scaling.B_s});
  for (const auto& [name, f] : fits)
    md << "| " << name << " | " << fmt(f->value) << " | " << fmt(f->err, "%.2g") << " | "
       << fmt(f->chi2_per_dof, "%.2f") << " | " << f->points << " | " << f->status << " |\n";
  md << "\nThe local law: from plane-shear runs with `nlgran fit-local` (this scene uses "
     << (scene.model.local_law == "jop"
             ? "the law of Jop et al., mu_s = " + fmt(scene.model.mu_s) + ", mu_2 = " + fmt(scene.model.mu_2) +
                   ", I_0 = " + fmt(scene.model.I_0)
             : "mu = mu_s + b I, mu_s = " + fmt(scene.model.mu_s) + ", b = " + fmt(scene.model.b))
     << ").\n\n## The study's checks\n\n| check | value |\n|---|---|\n";
  for (const auto& [k, v] : r.checks.values) md << "| " << k << " | " << fmt(v) << " |\n";
  md << "\n## Plots\n\nEach as PNG and PDF in plots/, with its data (.dat) and gnuplot script (.gp): "
        "`gnuplot NAME.gp` there redraws it.\n\n";
  for (const auto& f : F.list())
    md << "### " << f.title << "\n\n![" << f.name << "](plots/" << f.name << ".png)\n\n" << f.caption << "\n\n";
  if (run.data.msd.t.empty()) md << "No MSD was recorded: no MSD figure.\n\n";
  if (!out.plotted) md << "\ngnuplot was not found or failed: the scripts and data are in plots/.\n";
  out.markdown = dir + "/report.md";
  write_file(out.markdown, md.str());
  return out;
}

}  // namespace nlgran::apps

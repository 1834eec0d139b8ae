#include "apps/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <map>
#include <sstream>

#include "apps/plot_script.h"
#include "apps/report_writer.h"
#include "continuum/model.h"
#include "continuum/predict.h"
#include "core/atomic_file.h"
#include "core/json_writer.h"
#include "core/run_file.h"

namespace nlgran::apps {

namespace {
using compare::StripPoint;
using compare::StudyResult;

using plot::colour;
using plot::dat;
using plot::Figures;
using plot::filled_pt;
using plot::fmt;
using plot::open_pt;
using plot::palette_mu;

// Per-flow points split by side of the yield: block 2k = flow k above, 2k + 1 = below; one line
// per point with the given columns.
std::string flow_blocks(const StudyResult& r, const std::function<bool(const StripPoint&)>& keep,
                        const std::function<std::vector<double>(const StripPoint&)>& columns, const std::string& header) {
  std::ostringstream d;
  d << "# " << header << "\n# blocks (gnuplot index): 2k = flow k above yield, 2k+1 = below yield\n";
  for (std::size_t f = 0; f < r.flows.size(); ++f)
    for (int below = 0; below < 2; ++below) {
      d << "# " << r.flows[f].name << (below ? " below yield\n" : " above yield\n");
      int n = 0;
      for (const auto& s : r.strips) {
        if (s.flow != int(f) || s.above == bool(below) || !keep(s)) continue;
        bool finite = true;
        const auto c = columns(s);
        for (double v : c) finite = finite && std::isfinite(v);
        if (!finite) continue;
        for (std::size_t i = 0; i < c.size(); ++i) d << (i ? " " : "") << dat(c[i]);
        d << "\n";
        ++n;
      }
      if (n == 0) d << "NaN NaN NaN NaN NaN\n";  // keeps the block numbering
      d << "\n\n";
    }
  return d.str();
}

// The plot clauses of flow_blocks data: filled symbols above yield, open below, one title per flow.
std::string flow_clauses(const StudyResult& r, const std::string& file, const std::string& using_,
                         const std::string& with = "points") {
  std::string s;
  for (std::size_t f = 0; f < r.flows.size(); ++f) {
    const int k = int(f);
    s += std::string(s.empty() ? "" : ", \\\n    ") + "'" + file + "' index " + std::to_string(2 * k) + " using " +
         using_ + " with " + with + " pt " + std::to_string(filled_pt(k)) + " ps 0.9 lc rgb '" + colour(k) +
         "' title '" + r.flows[f].name + "'";
    s += ", \\\n    '" + file + "' index " + std::to_string(2 * k + 1) + " using " + using_ + " with " + with + " pt " +
         std::to_string(open_pt(k)) + " ps 0.9 lc rgb '" + colour(k) + "' notitle";
  }
  return s;
}

const std::string kFilledOpen = "filled: above yield (mu > mu_s), open: below yield";

void draw_figures(Figures& F, const StudyResult& r) {
  const double mu_s = r.law.mu_s;
  const continuum::LocalLaw law = continuum::local_law_of(r.law);
  double mu_hi = mu_s + 0.1;
  for (const auto& s : r.strips) if (std::isfinite(s.mu)) mu_hi = std::max(mu_hi, s.mu);
  mu_hi = std::ceil(mu_hi * 20) / 20;

  // ---- 1b: mu(I) of the PS runs with the fits
  if (!r.ps_points.empty())
    plot::local_law_figure(F, "fig1b_mu_I", "Fig. 1b: the local law",
                           "mu(I) of the plane-shear runs (error bars: block averages) with the two fits and the study's line.",
                           r.ps_points, r.have_law ? &r.linear : nullptr, r.have_law && r.jop.ok ? &r.jop : nullptr);

  // ---- 1d/1f: I(y) of every walled flow with the local law, sub-yield band shaded
  if (!r.flows.empty()) {
    const int n = int(r.flows.size()), cols = std::min(n, 3), rows = (n + cols - 1) / cols;
    std::ostringstream g;
    g << "  set multiplot layout " << rows << "," << cols << " title 'I(y): DEM (points) and the local law on the measured mu (line); grey: mu < mu_s'\n";
    for (int f = 0; f < n; ++f) {
      const auto& flow = r.flows[std::size_t(f)];
      const auto& p = flow.run->data.profiles;
      std::ostringstream d;
      d << "# " << flow.name << ": y I I_err mu I_local\n";
      for (std::size_t k = 0; k < p.y.size(); ++k) {
        const double mu = p.columns.at("mu").value[k];
        d << dat(p.y[k]) << ' ' << dat(p.columns.at("inertial_number").value[k]) << ' '
          << dat(p.columns.at("inertial_number").err[k]) << ' ' << dat(mu) << ' ' << dat(law.inertial_number(mu)) << '\n';
      }
      const std::string file = "fig1df_I_y_" + flow.name + ".dat";
      F.data(file, d.str());
      const double w = p.y.size() > 1 ? p.y[1] - p.y[0] : 1;
      g << "  unset object\n";
      int obj = 1;
      for (std::size_t k = 0; k < p.y.size(); ++k)
        if (p.columns.at("mu").value[k] < mu_s)
          g << "  set object " << obj++ << " rect from graph 0, first " << dat(p.y[k] - 0.5 * w) << " to graph 1, first "
            << dat(p.y[k] + 0.5 * w) << " fc rgb '#e4e4e4' fs solid 1.0 noborder behind\n";
      g << "  set logscale x\n  set xtics 100\n  set format x '%.0e'\n  set xlabel 'I'\n  set ylabel 'y / d'\n  set title '" << flow.name
        << "'\n  plot '" << file << "' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 ps 0.6 lc rgb '" << colour(f)
        << "' notitle, '' using ($5 > 0 ? $5 : NaN):1 with lines lw 2 dt 2 lc rgb 'black' notitle\n";
    }
    g << "  unset multiplot\n";
    F.add("fig1df_I_y", "Fig. 1d, 1f: I(y) of every walled flow", "Measured I (error bars) and the local law on the measured mu (dashed, zero below yield); the grey band is where mu < mu_s.", g.str(),
          420 * cols, 360 * rows);
  }

  // ---- 2a: MSD of the PS runs, one curve per I
  if (!r.ps_runs.empty()) {
    std::ostringstream d, g;
    d << "# PS runs, one block each: t MSD I\n";
    for (const auto* run : r.ps_runs) {
      const auto& m = run->data.msd;
      d << "# " << run->name << "\n";
      for (std::size_t l = 0; l < m.t.size(); ++l)
        if (l < m.bulk_value.size() && m.bulk_value[l] > 0)
          d << dat(m.t[l]) << ' ' << dat(m.bulk_value[l]) << ' ' << dat(run->data.bulk.at("inertial_number").value) << '\n';
      d << "\n\n";
    }
    F.data("fig2a_msd_ps.dat", d.str());
    g << "  set logscale xy\n  set logscale cb\n  set xlabel 't / t_i'\n  set ylabel 'MSD of y / d^2'\n"
      << "  set cblabel 'I of the run'\n  set palette defined (0 '#2ca02c', 1 '#1f3fb4')\n  set key top left\n"
      << "  plot for [k=0:" << r.ps_runs.size() - 1 << "] 'fig2a_msd_ps.dat' index k using 1:2:3 with lines lw 2 lc palette notitle, "
      << "1e-3 * x**2 dt 2 lc rgb 'gray40' title 't^2', 1e-2 * x dt 3 lc rgb 'gray40' title 't'\n";
    F.add("fig2a_msd_ps", "Fig. 2a: MSD in plane shear", "Mean square displacement across the flow of every PS run, coloured by its I.", g.str());
  }

  // ---- 2b/2c: MSD per strip of every walled flow, coloured by mu (grey below yield)
  if (!r.flows.empty()) {
    const int n = int(r.flows.size()), cols = std::min(n, 3), rows = (n + cols - 1) / cols;
    std::ostringstream g;
    g << "  set multiplot layout " << rows << "," << cols << " title 'MSD per strip (trusted lags), coloured by mu of the strip'\n";
    for (int f = 0; f < n; ++f) {
      const auto& flow = r.flows[std::size_t(f)];
      const auto& d0 = flow.run->data;
      const auto& m = d0.msd;
      const auto& trusted = d0.profiles.columns.count("msd_trusted_until") ? d0.profiles.columns.at("msd_trusted_until").value
                                                                            : std::vector<double>();
      std::ostringstream d;
      d << "# " << flow.name << ", one block per strip: t MSD mu y\n";
      int blocks = 0;
      const auto scored = compare::scored_strips(d0.profiles, flow.compare.options);
      for (int s = 0; s < m.strips && std::size_t(s) < d0.profiles.y.size(); ++s) {
        if (std::find(scored.begin(), scored.end(), std::size_t(s)) == scored.end()) continue;
        const double mu = d0.profiles.columns.at("mu").value[std::size_t(s)];
        const double until = std::size_t(s) < trusted.size() && std::isfinite(trusted[std::size_t(s)]) ? trusted[std::size_t(s)] : 1e300;
        for (std::size_t l = 0; l < m.t.size(); ++l) {
          const double v = m.value[std::size_t(s) * m.t.size() + l];
          if (v > 0 && m.t[l] <= until) d << dat(m.t[l]) << ' ' << dat(v) << ' ' << dat(mu) << ' ' << dat(d0.profiles.y[std::size_t(s)]) << '\n';
        }
        d << "\n\n";
        ++blocks;
      }
      const std::string file = "fig2bc_msd_walled_" + flow.name + ".dat";
      F.data(file, d.str());
      g << "  set logscale xy\n  set xlabel 't / t_i'\n  set ylabel 'MSD / d^2'\n  set title '" << flow.name << "'\n"
        << palette_mu(mu_s, mu_hi) << "  plot '" << file << "' using 1:2:3 with lines lw 1.2 lc palette notitle\n";
    }
    g << "  unset multiplot\n";
    F.add("fig2bc_msd_walled", "Fig. 2b, 2c: MSD in the walled flows", "MSD per scored strip (more than the wall margin from the walls) up to its last trusted lag, coloured by the strip's mu in absolute units: grey below mu_s, green to blue above.",
          g.str(), 500 * cols, 400 * rows);
  }

  // ---- 2d: all walled MSDs against t |shear rate|
  {
    std::ostringstream d;
    d << "# every scored strip of every walled flow, one block each: t|shear rate| MSD mu\n";
    for (const auto& s : r.strips) {
      if (!s.scored || !(std::fabs(s.shear_rate) > 0)) continue;
      const auto& data = r.flows[std::size_t(s.flow)].run->data;
      const auto& m = data.msd;
      const double until = data.profiles.columns.count("msd_trusted_until") ? data.profiles.columns.at("msd_trusted_until").value[s.strip] : 1e300;
      for (std::size_t l = 0; l < m.t.size(); ++l) {
        const double v = s.strip < std::size_t(m.strips) ? m.value[s.strip * m.t.size() + l] : NAN;
        if (v > 0 && m.t[l] <= (std::isfinite(until) ? until : 1e300))
          d << dat(m.t[l] * std::fabs(s.shear_rate)) << ' ' << dat(v) << ' ' << dat(s.mu) << '\n';
      }
      d << "\n\n";
    }
    F.data("fig2d_msd_strain.dat", d.str());
    std::ostringstream g;
    g << "  set logscale xy\n  set xlabel 't |shear rate| (strain)'\n  set ylabel 'MSD / d^2'\n" << palette_mu(mu_s, mu_hi)
      << "  set arrow from 0.1, graph 0 to 0.1, graph 1 nohead dt 2 lc rgb 'black'\n"
      << "  set arrow from graph 0, first 0.01 to graph 1, first 0.01 nohead dt 3 lc rgb 'black'\n"
      << "  set label 'the study: onset at t shear rate ~ 0.1, MSD ~ 0.01 d^2' at graph 0.02, graph 0.95\n"
      << "  plot 'fig2d_msd_strain.dat' using 1:2:3 with lines lw 1 lc palette notitle\n";
    F.add("fig2d_msd_strain", "Fig. 2d: MSD against strain", "Every scored strip of every walled flow against t |shear rate|, coloured by mu.", g.str());
  }

  // ---- 3a-c, 4a-b: one point per strip
  const auto ti = [](const StripPoint& s) { return 1.0 / std::sqrt(s.sigma_yy); };  // t_i / (d sqrt(rho)) of the strip
  F.data("fig3a_D_dv.dat", flow_blocks(r, [](const StripPoint& s) { return s.quoted && s.dv > 0; },
                                         [&](const StripPoint& s) { return std::vector<double>{s.dv * ti(s), s.D * ti(s)}; },
                                         "quoted strips: dv t_i / d, D t_i / d^2 (t_i of the strip)"));
  F.add("fig3a_D_dv", "Fig. 3a: D against dv d",
        "D against the velocity fluctuation, both in units of the strip's t_i = d sqrt(rho / sigma_yy); " + kFilledOpen + "; line: D = 0.1 dv d.",
        "  set logscale xy\n  set xlabel 'dv t_i / d'\n  set ylabel 'D t_i / d^2'\n  set key outside right\n  plot " +
            flow_clauses(r, "fig3a_D_dv.dat", "1:2") + ", \\\n    0.1 * x lw 2 dt 2 lc rgb 'black' title 'D = 0.1 dv d'\n");
  F.data("fig3b_dv_I.dat", flow_blocks(r, [](const StripPoint& s) { return s.scored && s.I > 0 && s.dv > 0; },
                                         [&](const StripPoint& s) { return std::vector<double>{s.I, s.dv * ti(s)}; },
                                         "scored strips: I, dv t_i / d"));
  F.add("fig3b_dv_I", "Fig. 3b: dv against I",
        "Velocity fluctuation in units of d / t_i of the strip against I; " + kFilledOpen + ".",
        "  set logscale xy\n  set xlabel 'I'\n  set ylabel 'dv t_i / d'\n  set key outside right\n  plot " +
            flow_clauses(r, "fig3b_dv_I.dat", "1:2") + "\n");
  F.data("fig3c_D_shear.dat", flow_blocks(r, [](const StripPoint& s) { return s.quoted; },
                                            [&](const StripPoint& s) {
                                              return std::vector<double>{std::fabs(s.shear_rate) * ti(s), s.D * ti(s),
                                                                         s.D_err * ti(s)};
                                            },
                                            "quoted strips: |shear rate| t_i (= I), D t_i / d^2, its error"));
  F.add("fig3c_D_shear", "Fig. 3c: D against d^2 shear rate",
        "D against d^2 |shear rate|, both in units of the strip's t_i; " + kFilledOpen + "; line: D = 0.1 d^2 shear rate.",
        "  set logscale xy\n  set xlabel 'd^2 |shear rate| t_i / d^2 = I'\n  set ylabel 'D t_i / d^2'\n  set key outside right\n  plot " +
            flow_clauses(r, "fig3c_D_shear.dat", "1:2:3", "yerrorbars") +
            ", \\\n    0.1 * x lw 2 dt 2 lc rgb 'black' title 'D = 0.1 d^2 shear rate'\n");
  F.data("fig4a_mu_I.dat", flow_blocks(r, [](const StripPoint& s) { return s.scored && s.I > 0; },
                                         [](const StripPoint& s) { return std::vector<double>{s.I, s.mu, s.I_err, s.mu_err}; },
                                         "scored strips: I, mu, I_err, mu_err"));
  {
    std::string lawf = r.law.local_law == "jop" ? dat(law.mu_s) + " + (" + dat(law.mu_2) + " - " + dat(law.mu_s) + ") / (1 + " + dat(law.I_0) + " / x)"
                                                 : dat(law.mu_s) + " + " + dat(law.b) + " * x";
    F.add("fig4a_mu_I", "Fig. 4a: mu against I, every strip",
          "mu against I in every scored strip of every flow; " + kFilledOpen + "; line: the fitted local law.",
          "  set logscale x\n  set xlabel 'I'\n  set ylabel 'mu'\n  set key outside right\n  set samples 300\n  plot " +
              flow_clauses(r, "fig4a_mu_I.dat", "1:2") + ", \\\n    [1e-4:1] " + lawf +
              " lw 2 lc rgb 'black' title 'the local law (PS fit)', " + dat(mu_s) +
              " dt 2 lc rgb 'gray40' title 'mu_s'\n");
  }
  F.data("fig4b_y0_I.dat", flow_blocks(r, [](const StripPoint& s) { return s.scored && s.I > 0 && s.y0_distance > 0; },
                                         [](const StripPoint& s) { return std::vector<double>{s.y0_distance, s.I}; },
                                         "scored strips with a yield point: |y - y_0| / d, I"));
  F.add("fig4b_y0_I", "Fig. 4b: I against the distance to the yield point",
        "I against |y - y_0| (y_0: nearest point where mu = mu_s); " + kFilledOpen + ".",
        "  set logscale xy\n  set xlabel '|y - y_0| / d'\n  set ylabel 'I'\n  set key outside right\n  plot " +
            flow_clauses(r, "fig4b_y0_I.dat", "1:2") + "\n");
  {
    F.data("fig4c_collapse.dat",
           flow_blocks(r, [&](const StripPoint& s) { return s.scored && !s.above && s.I > 0 && s.y0_distance > 0; },
                       [&](const StripPoint& s) {
                         const double a = std::fabs(s.mu - mu_s);
                         return std::vector<double>{a * s.y0_distance, s.I / a, s.I_err / a};
                       },
                       "scored sub-yield strips: x = |mu - mu_s| |y - y_0| / d, I / |mu - mu_s|, its error"));
    const auto& A = r.scaling_pooled.A_s;
    const auto& Bf = r.scaling_pooled.B_s;
    std::string body = "  set logscale xy\n  set xlabel 'x = |mu - mu_0| |y - y_0| / d'\n  set ylabel 'I / |mu - mu_0|'\n"
                       // the collapse falls from the top left to the bottom right: the bottom left is empty
                       "  set key inside bottom left\n  set samples 400\n  F(x, A, B) = A / (x**2 + B * sqrt(x))\n  plot " +
                       flow_clauses(r, "fig4c_collapse.dat", "1:2:3", "yerrorbars");
    if (A.ok)
      body += ", \\\n    [1e-3:10] F(x, " + dat(A.value) + ", " + dat(Bf.value) + ") lw 2 lc rgb 'black' title 'F_- fitted on all flows: A_s = " +
              fmt(A.value) + ", B_s = " + fmt(Bf.value) + "'";
    body += ", \\\n    [1e-3:10] F(x, 0.002, 0.03) lw 2 dt 2 lc rgb 'gray40' title 'the study: A_s = 0.002, B_s = 0.03'\n";
    F.add("fig4c_collapse", "Fig. 4c: the collapse below yield",
          "I / |mu - mu_0| against x in every sub-yield strip (open symbols), with F_-(x) = A_s / (x^2 + B_s sqrt x) fitted once over all flows and the study's.",
          body);
  }

  // ---- 5: predicted against measured I and D in the sub-yield layers, every flow, every model
  {
    const std::vector<std::string>& variants = r.honest_variants;
    std::ostringstream d;
    d << "# sub-yield scored strips, one block per model: I_DEM I_model D_DEM D_model (D: quoted strips only)\n";
    int zeros = 0;
    for (const auto& v : variants) {
      d << "# " << v << "\n";
      for (const auto& s : r.strips) {
        if (!s.scored || s.above || !(s.I > 0)) continue;
        const auto& f = r.flows[std::size_t(s.flow)];
        const ModelPrediction* p = compare::flow_prediction(f, v);
        if (!p) continue;
        const double Im = compare::model_at(p->y, p->inertial_number, s.y);
        const double Dm = compare::model_at(p->y, p->diffusivity, s.y);
        if (!(Im > 0)) ++zeros;
        d << dat(s.I) << ' ' << dat(Im > 0 ? Im : NAN) << ' ' << dat(s.quoted ? s.D : NAN) << ' '
          << dat(s.quoted && Dm > 0 ? Dm : NAN) << '\n';
      }
      d << "NaN NaN NaN NaN\n\n\n";  // an empty block would shift gnuplot's index
    }
    F.data("fig5_predictions.dat", d.str());
    std::ostringstream g;
    g << "  set multiplot layout 1,2 title 'sub-yield strips of every flow: prediction against DEM (" +
             std::string(r.flows.size() >= 2 ? "parameters fitted on the other flows" : "the scene's parameters") + ")'\n";
    for (int panel = 0; panel < 2; ++panel) {
      g << "  set logscale xy\n  set size ratio -1\n  set xlabel '" << (panel ? "D, DEM (d^2 / t_i)" : "I, DEM") << "'\n  set ylabel '"
        << (panel ? "D, model (d^2 / t_i)" : "I, model") << "'\n  set key bottom right font ',8'\n  plot ";
      for (std::size_t k = 0; k < variants.size(); ++k)
        g << (k ? ", \\\n    " : "") << "'fig5_predictions.dat' index " << k << " using " << (panel ? "3:4" : "1:2")
          << " pt " << filled_pt(int(k)) << " ps 0.8 lc rgb '" << colour(int(k)) << "' title '" << variants[k] << "'";
      g << ", \\\n    x lc rgb 'black' title 'equal', 2 * x dt 2 lc rgb 'gray50' title 'x 2', 0.5 * x dt 2 lc rgb 'gray50' notitle\n";
    }
    g << "  unset multiplot\n";
    F.add("fig5_predictions", "Fig. 5: predictions in the sub-yield layers",
          "Every model's I and D against the DEM in the sub-yield strips of every flow, each flow predicted with parameters fitted on the others (local predicts I = 0 below yield: not drawn, " +
              std::to_string(zeros) + " model-strip pairs with no flow predicted).",
          g.str(), 1300, 650);
  }

  // ---- beyond the study: the fluidity measured in the DEM, g = |shear rate| / mu against dv / d
  F.data("fluidity_dv.dat", flow_blocks(r, [](const StripPoint& s) { return s.scored && s.I > 0 && s.dv > 0 && s.mu > 0; },
                                          [&](const StripPoint& s) {
                                            return std::vector<double>{s.dv * ti(s), std::fabs(s.shear_rate) / s.mu * ti(s), s.phi};
                                          },
                                          "scored strips: dv t_i / d, g t_i = |shear rate| t_i / mu, phi"));
  F.add("fluidity_dv", "Fluidity against velocity fluctuations (Zhang & Kamrin 2017)",
        "The fluidity g = |shear rate| / mu measured in every strip against dv / d, both in units of the strip's t_i; " + kFilledOpen +
            ". Zhang & Kamrin (PRL 118, 058001) find g d / dv a function of phi alone.",
        "  set logscale xy\n  set xlabel 'dv t_i / d'\n  set ylabel 'g t_i = |shear rate| t_i / mu'\n  set key outside right\n  plot " +
            flow_clauses(r, "fluidity_dv.dat", "1:2") + "\n");
  // ---- beyond the study: the steady ngf equation on the measured fluidity
  {
    std::ostringstream d;
    d << "# strips (blocks: 2k = flow k above yield, 2k+1 below): |mu - mu_s| (1 - g_loc / g), d^2 g'' / g, y\n";
    for (std::size_t f = 0; f < r.flows.size(); ++f)
      for (int below = 0; below < 2; ++below) {
        d << "# " << r.flows[f].name << (below ? " below yield\n" : " above yield\n");
        int n = 0;
        for (const auto& q : r.fluidity)
          if (q.flow == int(f) && q.above != bool(below)) d << dat(q.drive) << ' ' << dat(q.curvature) << ' ' << dat(q.y) << '\n', ++n;
        if (!n) d << "NaN NaN NaN\n";
        d << "\n\n";
      }
    F.data("ngf_fluidity_residual.dat", d.str());
    // g'' / g of the strips where g is near zero (a plug's centre) is noise many times the rest:
    // the y range spans the central 96% of the points (and 0), widened by half, and the title
    // says how many points fall outside it
    std::vector<double> ys;
    for (const auto& q : r.fluidity)
      if (std::isfinite(q.drive) && std::isfinite(q.curvature)) ys.push_back(q.curvature);
    std::string range;
    if (ys.size() >= 20) {
      std::sort(ys.begin(), ys.end());
      const double lo = ys[ys.size() / 50], hi = ys[ys.size() - 1 - ys.size() / 50], pad = 0.5 * (hi - lo);
      const double y_min = std::min(0.0, lo - pad), y_max = std::max(0.0, hi + pad);
      const auto outside = std::count_if(ys.begin(), ys.end(), [&](double v) { return v < y_min || v > y_max; });
      if (hi > lo && outside > 0)
        range = "  set yrange [" + dat(y_min) + ":" + dat(y_max) + "]\n  set title '" + std::to_string(outside) + " of " +
                std::to_string(ys.size()) + " points lie beyond the y range'\n";
    }
    std::string body = "  set xlabel '|mu - mu_s| (1 - g_loc / g)'\n  set ylabel 'd^2 g″ / g (measured g = |shear rate| / mu)'\n" + range +
                       "  set key inside top left\n  set xzeroaxis\n  set yzeroaxis\n  plot " +
                       flow_clauses(r, "ngf_fluidity_residual.dat", "1:2");
    for (const auto& f : r.pooled_fits)
      if (f.key == "A" && f.fit.ok)
        body += ", \\\n    x / " + dat(f.fit.value * f.fit.value) + " lw 2 lc rgb 'black' title 'ngf with A = " + fmt(f.fit.value) +
                " (fitted on I over all flows)'";
    if (std::isfinite(r.A_from_fluidity))
      body += ", \\\n    x / " + dat(r.A_from_fluidity * r.A_from_fluidity) + " lw 2 dt 2 lc rgb 'gray40' title 'slope of these points: A = " +
              fmt(r.A_from_fluidity) + "'";
    F.add("ngf_fluidity_residual", "The steady ngf equation on the measured fluidity",
          "Each scored strip: the two sides of A^2 d^2 g'' = |mu - mu_s| (g - g_loc) divided by g, with g = |shear rate| / mu measured and g'' by central differences over the strips; "
          "ngf puts the points on a line of slope 1 / A^2 through the origin. " + kFilledOpen + ".",
          body + "\n");
  }
}

void write_claims_md(std::ostringstream& md, const StudyResult& r) {
  md << "| claim | the study | ours | error | verdict | how |\n|---|---|---|---|---|---|\n";
  for (const auto& c : r.claims)
    md << "| `" << c.id << "` | " << c.paper << " | " << fmt(c.ours, "%.4g") << " | " << fmt(c.err, "%.2g") << " | **"
       << c.verdict << "** | " << c.note << " |\n";
}
}  // namespace

StudyOutput write_study(const std::string& dir, const StudyResult& r, const std::vector<StudyRunInfo>& info) {
  StudyOutput out;
  Figures F(dir + "/figures");
  draw_figures(F, r);
  out.plotted = F.plotted();
  for (const auto& f : F.list()) out.figures.push_back(dir + "/figures/" + f.name + ".png");
  // the per-run reports of compare, with the study's law
  ensure_directory(dir + "/reports");
  for (std::size_t k = 0; k < r.flows.size(); ++k) {
    const auto& f = r.flows[k];
    RunFile rf;
    rf.geometry = f.geometry;
    for (const auto& i : info)
      if (i.studied_as == f.name) rf.path = i.run_path;
    rf.data = f.run->data;
    const ReportOutput rep = write_report(dir + "/reports/" + f.name, f.compare, rf, f.scene);
    out.plotted = out.plotted && rep.plotted;
  }

  // ---- study.json
  JsonWriter j;
  j.begin_object();
  j.value("format", std::string("nlgran-study-1"));
  j.value("version", std::string(NLGRAN_VERSION));
  {
    char date[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    j.value("date", std::string(date));
  }
  j.begin_array("claims");
  for (const auto& c : r.claims) {
    j.begin_object();
    j.value("id", c.id).value("paper", c.paper).value("paper_value", c.paper_value);
    j.value("ours", c.ours).value("err", c.err).value("verdict", c.verdict).value("note", c.note);
    j.end_object();
  }
  j.end_array();
  j.begin_array("runs");
  for (const auto& i : info) {
    j.begin_object();
    j.value("scene", i.scene_path).value("run", i.run_path).value("key", i.key).value("geometry", i.geometry);
    j.value("wall_seconds", i.stats.wall_seconds);
    j.value("grains", (long long)i.stats.grains);
    j.value("simulated_time", i.stats.simulated_time).value("measured_time", i.stats.measured_time);
    j.value("threads", (long long)i.stats.threads);
    j.flag("steady", i.steady).flag("reused", i.reused).value("studied_as", i.studied_as);
    j.end_object();
  }
  j.end_array();
  j.begin_array("left_out");
  for (const auto& [name, why] : r.stopped) j.begin_object().value("run", name).value("why", why).end_object();
  j.end_array();
  j.begin_array("figures");
  for (const auto& f : F.list()) {
    j.begin_object();
    j.value("name", f.name).value("title", f.title).value("caption", f.caption);
    j.value("png", "figures/" + f.name + ".png").value("pdf", "figures/" + f.name + ".pdf");
    j.value("script", "figures/" + f.name + ".gp");
    j.end_object();
  }
  j.end_array();
  j.begin_object("local_law");
  j.value("used", r.law.local_law).value("note", r.law_note);
  j.value("mu_s", r.linear.mu_s).value("mu_s_err", r.linear.mu_s_err).value("b", r.linear.b).value("b_err", r.linear.b_err);
  j.value("linear_chi2_per_dof", r.linear.chi2_per_dof);
  j.flag("jop_ok", r.jop.ok);
  j.value("jop_mu_s", r.jop.mu_s).value("jop_mu_2", r.jop.mu_2).value("jop_I_0", r.jop.I_0);
  j.value("jop_chi2_per_dof", r.jop.chi2_per_dof);
  j.end_object();
  j.begin_object("pooled_fits");
  for (const auto& f : r.pooled_fits)
    j.begin_object(f.key).value("model", f.model).value("value", f.fit.value).value("err", f.fit.err)
        .value("chi2_per_dof", f.fit.chi2_per_dof).value("points", (long long)f.fit.points).value("status", f.fit.status).end_object();
  for (const auto* p : {&r.scaling_pooled.A_s, &r.scaling_pooled.B_s})
    j.begin_object(p == &r.scaling_pooled.A_s ? "scaling_A" : "scaling_B").value("model", std::string("scaling"))
        .value("value", p->value).value("err", p->err).value("chi2_per_dof", p->chi2_per_dof)
        .value("points", (long long)p->points).value("status", p->status).end_object();
  j.begin_object("A_from_fluidity").value("value", r.A_from_fluidity).value("err", r.A_from_fluidity_err)
      .value("points", (long long)r.fluidity.size()).end_object();
  j.end_object();
  j.begin_array("pooled_scores");
  for (const auto& s : r.pooled_scores)
    j.begin_object().value("model", s.model).value("quantity", s.quantity).value("layer", s.layer)
        .value("log_rms", s.rms).value("err", s.err).value("strips", (long long)s.strips).end_object();
  j.end_array();
  j.begin_array("beats");
  for (const auto& b : r.beats) j.begin_object().value("model", b.x).value("over", b.y).value("confidence", b.confidence).end_object();
  j.end_array();
  j.begin_array("sensitivity");
  for (const auto& row : r.sensitivity) {
    j.begin_object().value("variant", row.variant);
    for (const auto& [k, v] : row.values) j.value(k, v);
    j.end_object();
  }
  j.end_array();
  j.begin_object("flows");
  for (const auto& f : r.flows) {
    j.begin_object(f.name);
    j.value("geometry", f.geometry);
    j.begin_object("scores");
    for (const auto* list : {&f.compare.scores, &f.compare.fitted_scores, &f.left_out_scores})
      for (const auto& s : *list)
        j.begin_object(s.model).value("mode", s.mode).value("I_log_rms", s.I.all).value("I_log_rms_below", s.I.below)
            .value("I_log_rms_above", s.I.above).value("D_log_rms", s.D.all).value("status", s.status).end_object();
    j.end_object();
    j.begin_object("left_out_parameters");
    for (const auto& [k, v] : f.left_out_parameters) j.value(k, v);
    j.end_object();
    j.end_object();
  }
  j.end_object();
  j.end_object();
  out.json = dir + "/study.json";
  write_text_file(out.json, "study", j.str());

  // ---- study.md
  std::ostringstream md;
  md << "# nlgran study\n\n";
  double wall = 0;
  for (const auto& i : info) wall += i.stats.wall_seconds;
  md << info.size() << " runs (studied as " << r.ps_runs.size() << " plane-shear points and " << r.flows.size() << " other flows), "
     << fmt(wall / 60, "%.1f") << " minutes of run wall time in total (summed over runs; `runs` below). "
     << "The study: Kharel & Rognon, *Shear-induced diffusion in non-local granular flows*.\n\n";
  if (!r.stopped.empty()) {
    md << "**Left out** (not a flow):\n\n";
    for (const auto& [name, why] : r.stopped) md << "- " << name << ": " << why << ".\n";
    md << "\n";
  }
  md << "## The study's findings against ours\n\n";
  int n[4] = {0, 0, 0, 0};
  for (const auto& c : r.claims)
    ++n[c.verdict == "reproduced" ? 0 : c.verdict == "partly" ? 1 : c.verdict == "not reproduced" ? 2 : 3];
  md << n[0] << " reproduced, " << n[1] << " partly, " << n[2] << " not reproduced, " << n[3] << " not measured.\n\n";
  write_claims_md(md, r);
  md << "\nQuoted strips (MSD-based values): scored strips (more than the wall margin from the walls) whose strain "
        "|shear rate| T over the measurement reaches "
     << fmt(r.options.min_strain) << ", with a measured D. Errors of medians: bootstrap over strips (" << r.options.bootstrap
     << " resamples). Local law used for the comparisons: " << r.law_note << ".\n\n";
  md << "## Models over all flows\n\nRMS of log10(model / DEM) over the scored strips of every flow, weighted by the "
        "DEM error bars, ± its bootstrap error (strips resampled). `@others`: each flow predicted with the parameters "
        "fitted on the other flows (leave one out); no suffix: the scene's parameters with the fitted local law; "
        "`scaling@paper`: A_s = 0.002, B_s = 0.03. vx: RMS of (model - DEM) / (the flow's range of vx) over its scored "
        "strips, the model's velocity integrated from the lowest scored strip where it is given the DEM's (no model "
        "predicts phi(y), so it is not scored).\n\n";
  md << "| model | I below yield | I above | D below | D above | vx (all strips) |\n|---|---|---|---|---|---|\n";
  std::vector<std::string> names;
  for (const auto& s : r.pooled_scores)
    if (std::find(names.begin(), names.end(), s.model) == names.end()) names.push_back(s.model);
  for (const auto& m : names) {
    md << "| " << m;
    for (const char* key : {"I below", "I above", "D below", "D above", "vx all"}) {
      const std::string text(key), q = text.substr(0, text.find(' ')), layer = text.substr(text.find(' ') + 1);
      for (const auto& s : r.pooled_scores)
        if (s.model == m && s.quantity == q && s.layer == layer)
          md << " | " << fmt(s.rms, "%.3f") << " ± " << fmt(s.err, "%.3f") << " (" << s.strips << ")";
    }
    md << " |\n";
  }
  // A prediction that is not a flowing steady state (a model that arrests, a field that decays, a
  // solve that failed) explains a score a reader would otherwise take for a bad fit.
  std::ostringstream unusual;
  for (const auto& f : r.flows)
    for (const auto* list : {&f.compare.scores, &f.compare.fitted_scores, &f.left_out_scores})
      for (const auto& s : *list)
        if (!compare::flowing_steady_state(s))
          unusual << "- " << s.model << " on " << f.name << ": " << s.status << "\n";
  if (!unusual.str().empty())
    md << "\nPredictions that are not a flowing steady state (the scores above include them):\n\n" << unusual.str();
  std::vector<std::string> beat_names;
  for (const auto& b : r.beats)
    if (std::find(beat_names.begin(), beat_names.end(), b.x) == beat_names.end()) beat_names.push_back(b.x);
  if (!r.beats.empty()) {
    md << "\nConfidence that the row model's sub-yield I score is better than the column model's (fraction of "
          "bootstrap resamples), among the predictions that do not use the flow's own DEM profile beyond its stress:\n\n| | ";
    for (const auto& m : beat_names) md << m << " | ";
    md << "\n|---|";
    for (std::size_t k = 0; k < beat_names.size(); ++k) md << "---|";
    md << "\n";
    for (const auto& a : beat_names) {
      md << "| " << a << " | ";
      for (const auto& b : beat_names) {
        double c = NAN;
        for (const auto& x : r.beats)
          if (x.x == a && x.y == b) c = x.confidence;
        md << fmt(c, "%.2f") << " | ";
      }
      md << "\n";
    }
  }
  md << "\n## Parameters fitted over all walled flows\n\n| parameter | model | value | error | chi2/dof | strips |\n|---|---|---|---|---|---|\n";
  for (const auto& f : r.pooled_fits)
    md << "| " << f.key << " | " << f.model << " | " << fmt(f.fit.value, "%.4g") << " | " << fmt(f.fit.err, "%.2g") << " | "
       << fmt(f.fit.chi2_per_dof, "%.2f") << " | " << f.fit.points << " |\n";
  md << "| A from the ngf equation on the measured g (no solve) | ngf | " << fmt(r.A_from_fluidity, "%.4g") << " | "
     << fmt(r.A_from_fluidity_err, "%.2g") << " | – | " << r.fluidity.size() << " |\n";
  md << "| A_s | scaling | " << fmt(r.scaling_pooled.A_s.value, "%.4g") << " | " << fmt(r.scaling_pooled.A_s.err, "%.2g") << " | "
     << fmt(r.scaling_pooled.A_s.chi2_per_dof, "%.2f") << " | " << r.scaling_pooled.A_s.points << " |\n";
  md << "| B_s | scaling | " << fmt(r.scaling_pooled.B_s.value, "%.4g") << " | " << fmt(r.scaling_pooled.B_s.err, "%.2g") << " | "
     << fmt(r.scaling_pooled.B_s.chi2_per_dof, "%.2f") << " | " << r.scaling_pooled.B_s.points << " |\n";
  if (!r.sensitivity.empty()) {
    md << "\n## Sensitivity\n\nThe study redone with one choice changed (the strip width is fixed by the runs: "
          "changing it means running again).\n\n| quantity |";
    for (const auto& row : r.sensitivity) md << " " << row.variant << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < r.sensitivity.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t q = 0; q < r.sensitivity.front().values.size(); ++q) {
      const std::string& name = r.sensitivity.front().values[q].first;
      md << "| " << name << " |";
      for (const auto& row : r.sensitivity) {
        double v = NAN;
        for (const auto& [k, x] : row.values)
          if (k == name) v = x;
        md << " " << fmt(v, "%.4g") << " |";
      }
      md << "\n";
    }
  }
  md << "\n## Runs\n\n| scene | geometry | grains | simulated t | wall time (s) | threads | steady | report |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& i : info) {
    const bool flow = i.geometry != "plane_shear";
    md << "| " << i.name << " | " << i.geometry << " | " << i.stats.grains << " | " << fmt(i.stats.simulated_time, "%.0f")
       << " | " << fmt(i.stats.wall_seconds, "%.0f") << " | " << i.stats.threads << " | " << (i.steady ? "yes" : "**no**")
       << " | "
       << (std::any_of(r.stopped.begin(), r.stopped.end(), [&](const auto& x) { return x.first == i.studied_as; })
               ? std::string("left out: did not flow")
           : flow ? "[report](reports/" + i.studied_as + "/report.md)"
                  : std::string("–"))
       << (i.studied_as != i.name ? " (seeds merged as " + i.studied_as + ")" : "") << " |\n";
  }
  md << "\n## Figures\n\n";
  for (const auto& f : F.list())
    md << "### " << f.title << "\n\n" << f.caption << " ([PDF](figures/" << f.name << ".pdf), [script](figures/" << f.name
       << ".gp))\n\n![" << f.name << "](figures/" << f.name << ".png)\n\n";
  if (!out.plotted) md << "gnuplot was not found or failed: the scripts and data are in figures/.\n";
  out.markdown = dir + "/study.md";
  write_text_file(out.markdown, "study", md.str());
  return out;
}

}  // namespace nlgran::apps

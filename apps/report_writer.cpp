#include "apps/report_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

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
  j.value("zero_strips", (long long)s.zero_strips);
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

const char* kTerminal = "set terminal pngcairo size 900,650 noenhanced font 'Sans,11'\n";  // model names contain @ and _
}  // namespace

bool run_gnuplot(const std::string& plots_dir, const std::string& name) {
  const std::string cmd = "cd '" + plots_dir + "' && gnuplot '" + name + ".gp' > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

ReportOutput write_report(const std::string& dir, const compare::CompareResult& r, const RunFile& run,
                          const Scene& scene) {
  ReportOutput out;
  ensure_directory(dir);
  const std::string plots = dir + "/plots";
  ensure_directory(plots);
  const ProfileTable& p = run.data.profiles;
  const auto col = [&](const char* n) -> const ProfileColumn& { return p.columns.at(n); };

  // ---- data files
  {
    std::ostringstream d;
    d << "# y mu mu_err inertial_number inertial_number_err diffusivity diffusivity_err dv shear_rate caged\n";
    for (std::size_t k = 0; k < p.y.size(); ++k)
      d << p.y[k] << ' ' << col("mu").value[k] << ' ' << col("mu").err[k] << ' ' << col("inertial_number").value[k]
        << ' ' << col("inertial_number").err[k] << ' ' << col("diffusivity").value[k] << ' '
        << col("diffusivity").err[k] << ' ' << col("dv").value[k] << ' ' << col("shear_rate").value[k] << ' '
        << col("caged").value[k] << '\n';
    write_file(plots + "/dem.dat", d.str());
  }
  std::vector<std::string> model_files;
  for (const auto& m : r.predictions) {
    std::ostringstream d;
    d << "# " << m.model << " (" << m.mode << "): y mu inertial_number diffusivity\n";
    for (std::size_t k = 0; k < m.y.size(); ++k)
      d << m.y[k] << ' ' << m.mu[k] << ' ' << m.inertial_number[k] << ' ' << m.diffusivity[k] << '\n';
    const std::string f = "model_" + m.model + ".dat";
    write_file(plots + "/" + f, d.str());
    model_files.push_back(f);
  }
  auto model_curves = [&](int column) {
    std::string s;
    for (std::size_t k = 0; k < r.predictions.size(); ++k)
      s += ", '" + model_files[k] + "' using " + std::to_string(column) + ":1 with lines lw 2 title '" +
           r.predictions[k].model + "'";
    return s;
  };
  const std::string yl = "set ylabel 'y / d (from the bottom wall line)'\n";
  write_file(plots + "/profiles_I.gp", std::string(kTerminal) + "set output 'profiles_I.png'\nset logscale x\n" +
                                           "set xlabel 'inertial number I'\n" + yl + "set key outside right\n" +
                                           "plot 'dem.dat' using 4:1:($4-$5):($4+$5) with xerrorbars pt 7 title 'DEM'" +
                                           model_curves(3) + "\n");
  write_file(plots + "/profiles_D.gp", std::string(kTerminal) + "set output 'profiles_D.png'\nset logscale x\n" +
                                           "set xlabel 'diffusivity D / (d^2 / t_i)'\n" + yl + "set key outside right\n" +
                                           "plot 'dem.dat' using 6:1:($6-$7):($6+$7) with xerrorbars pt 7 title 'DEM'" +
                                           model_curves(4) + "\n");
  {
    std::ostringstream g;
    g << kTerminal << "set output 'profiles_mu.png'\nset xlabel 'stress ratio mu'\n" << yl
      << "set arrow from " << scene.model.mu_s << ", graph 0 to " << scene.model.mu_s
      << ", graph 1 nohead dt 2\nplot 'dem.dat' using 2:1:($2-$3):($2+$3) with xerrorbars pt 7 title 'DEM'\n";
    write_file(plots + "/profiles_mu.gp", g.str());
  }
  {  // MSD curves coloured by mu
    std::ostringstream d;
    d << "# per strip (blocks): t msd mu y\n";
    const std::size_t lags = run.data.msd.t.size();
    for (int s = 0; s < run.data.msd.strips && std::size_t(s) < p.y.size(); ++s) {
      for (std::size_t l = 0; l < lags; ++l) {
        const double v = run.data.msd.value[std::size_t(s) * lags + l];
        if (v > 0 && std::isfinite(v)) d << run.data.msd.t[l] << ' ' << v << ' ' << col("mu").value[std::size_t(s)] << ' ' << p.y[std::size_t(s)] << '\n';
      }
      d << "\n\n";
    }
    write_file(plots + "/msd.dat", d.str());
    write_file(plots + "/msd.gp", std::string(kTerminal) + "set output 'msd.png'\nset logscale xy\n" +
                                      "set xlabel 't / t_i'\nset ylabel 'MSD of y / d^2'\nset cblabel 'mu of the strip'\n" +
                                      "set palette defined (0 'gray30', " + fmt(scene.model.mu_s) +
                                      " 'gray80', " + fmt(scene.model.mu_s + 1e-3) + " 'green', 0.6 'blue')\n" +
                                      "plot 'msd.dat' using 1:2:3 with lines lc palette lw 1.5 notitle\n");
  }
  {  // collapse below yield: I / |dmu| against x = |dmu| |y - y0| / d, with F-
    const auto& mu = col("mu").value;
    const auto roots = continuum::yield_points(p.y, mu, scene.model.mu_s);
    std::ostringstream d;
    d << "# sub-yield strips: x I/|dmu|\n";
    for (std::size_t k = 0; k < p.y.size() && !roots.empty(); ++k) {
      if (!(mu[k] < scene.model.mu_s) || !(col("inertial_number").value[k] > 0)) continue;
      double s = 1e300;
      for (double y0 : roots) s = std::min(s, std::fabs(p.y[k] - y0));
      const double a = std::fabs(mu[k] - scene.model.mu_s);
      d << a * s << ' ' << col("inertial_number").value[k] / a << '\n';
    }
    write_file(plots + "/collapse.dat", d.str());
    const double As = r.scaling.A_s.ok ? r.scaling.A_s.value : scene.model.scaling_A;
    const double Bs = r.scaling.B_s.ok ? r.scaling.B_s.value : scene.model.scaling_B;
    std::ostringstream g;
    g << kTerminal << "set output 'collapse.png'\nset logscale xy\nset xlabel 'x = |mu - mu_0| |y - y_0| / d'\n"
      << "set ylabel 'I / |mu - mu_0|'\nF(x, A, B) = A / (x**2 + B * sqrt(x))\nset samples 400\n"
      << "plot [1e-4:10] 'collapse.dat' using 1:2 pt 7 title 'DEM, below yield', F(x, " << As << ", " << Bs
      << ") lw 2 title 'F_- fitted (A_s = " << fmt(As) << ", B_s = " << fmt(Bs) << ")', F(x, "
      << scene.model.scaling_A << ", " << scene.model.scaling_B << ") dt 2 lw 2 title 'F_- of the scene'\n";
    write_file(plots + "/collapse.gp", g.str());
  }
  {  // error against run time
    std::ostringstream d;
    d << "# model runtime_seconds I_log_rms D_log_rms\n";
    for (const auto& s : r.scores)
      d << s.model << ' ' << std::max(s.runtime_seconds, 1e-7) << ' ' << s.I.all << ' ' << s.D.all << '\n';
    d << "DEM " << r.dem.wall_seconds << ' ' << std::log10(1 + r.dem.I_rel_err) << ' '
      << std::log10(1 + r.dem.D_rel_err) << '\n';
    write_file(plots + "/error_vs_runtime.dat", d.str());
    write_file(plots + "/error_vs_runtime.gp",
               std::string(kTerminal) + "set output 'error_vs_runtime.png'\nset logscale xy\n" +
                   "set xlabel 'run time / s'\nset ylabel 'RMS of log10(model / DEM)'\nset key top left\n" +
                   "plot 'error_vs_runtime.dat' using 2:3:1 with labels offset 0,1 notitle, '' using 2:3 pt 7 "
                   "title 'I', '' using 2:4 pt 5 title 'D'\n");
  }
  for (const char* name : {"profiles_I", "profiles_D", "profiles_mu", "msd", "collapse", "error_vs_runtime"}) {
    out.plots.push_back(plots + "/" + name + ".png");
    out.plotted = run_gnuplot(plots, name) && out.plotted;
  }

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
  md << "\n## Plots\n\n";
  for (const char* name : {"profiles_I", "profiles_D", "profiles_mu", "msd", "collapse", "error_vs_runtime"})
    md << "![" << name << "](plots/" << name << ".png)\n";
  if (!out.plotted) md << "\ngnuplot was not found or failed: the scripts and data are in plots/.\n";
  out.markdown = dir + "/report.md";
  write_file(out.markdown, md.str());
  return out;
}

}  // namespace nlgran::apps

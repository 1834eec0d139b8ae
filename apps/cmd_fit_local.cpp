// nlgran fit-local RUN.h5... [-o FIT.json] [--plots DIR] [--i-max I]: the local law from PS runs, linear
// (mu_s + b I) and concave (Jop et al.), with a [model] table for scenes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "apps/commands.h"
#include "apps/plot_script.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_writer.h"
#include "core/run_file.h"
#include "dem/local_law_fit.h"

namespace nlgran::apps {

namespace {
struct FitOptions {
  std::vector<std::string> runs;
  std::string output, plots;
  double i_max = 1e300;
  bool quiet = false;
};

std::string fixed4(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

int fit_local_command(const FitOptions& o) {
  if (!o.output.empty()) check_output_path(o.output, "fit", OutputKind::file, o.runs);
  if (!o.plots.empty()) check_output_path(o.plots, "plots", OutputKind::directory, o.runs);
  std::vector<dem::LocalLawPoint> points;
  for (std::size_t k = 0; k < o.runs.size(); ++k) {
    const std::string& path = o.runs[k];
    for (std::size_t before = 0; before < k; ++before)
      if (same_file(o.runs[before], path))
        throw InputError(path + ": listed twice (one run is one point of the fit)");
    const RunFile run = read_run_file(path);
    if (run.geometry != "plane_shear")
      throw InputError(path + ": geometry '" + run.geometry + "': fit-local takes plane_shear runs");
    for (const char* key : {"mu", "inertial_number"})
      if (!run.data.bulk.count(key)) throw InputError(path + ": missing dataset /bulk/" + std::string(key));
    const auto& b = run.data.bulk;
    for (const char* key : {"mu", "inertial_number"})
      if (!std::isfinite(b.at(key).value) || !std::isfinite(b.at(key).err) || b.at(key).err < 0)
        throw InputError(path + ": dataset /bulk/" + std::string(key) + " (or its _err) is not a finite value");
    points.push_back({b.at("inertial_number").value, b.at("inertial_number").err, b.at("mu").value,
                      b.at("mu").err});
  }
  // the range to fit (--i-max): the runs outside it are listed but not fitted
  std::vector<dem::LocalLawPoint> fitted;
  for (const auto& q : points)
    if (q.inertial_number <= o.i_max) fitted.push_back(q);
  dem::LocalLawFit fit;
  try {
    fit = dem::fit_local_law(fitted);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("fit-local: ") + e.what() + " (with I <= --i-max)");
  }
  const dem::JopLawFit jop = dem::fit_jop_law(fitted);
  const bool use_jop = jop.ok && jop.chi2_per_dof < fit.chi2_per_dof;
  FILE* out = o.quiet ? nullptr : stdout;  // -q: the JSON only
  const auto say = [out](const char* format, auto... args) {
    if (out) std::fprintf(out, format, args...);
  };
  say("%-40s %12s %10s %10s %10s\n", "run", "I", "I_err", "mu", "mu_err");
  for (std::size_t k = 0; k < points.size(); ++k)
    say("%-40s %12.5g %10.2g %10.5f %10.5f%s\n", o.runs[k].c_str(), points[k].inertial_number,
                points[k].inertial_number_err, points[k].mu, points[k].mu_err,
                points[k].inertial_number <= o.i_max ? "" : "  (not fitted: I > --i-max)");
  say("linear  mu = mu_s + b I:                      mu_s = %.4f +- %.4f   b = %.3f +- %.3f   chi2/dof = %.2f (%d runs)\n",
              fit.mu_s, fit.mu_s_err, fit.b, fit.b_err, fit.chi2_per_dof, fit.points);
  if (jop.ok)
    say("jop     mu = mu_s + (mu_2 - mu_s)/(1 + I_0/I): mu_s = %.4f +- %.4f   mu_2 = %.3f +- %.3f   I_0 = %.3g +- %.2g   chi2/dof = %.2f\n",
                jop.mu_s, jop.mu_s_err, jop.mu_2, jop.mu_2_err, jop.I_0, jop.I_0_err, jop.chi2_per_dof);
  else
    say("jop     not fitted (needs three different I and a fit that converges)\n");
  // a [model] table for a scene: the law with the smaller chi2/dof, the other one as comments
  std::ostringstream snippet;
  snippet << "[model]\n";
  const std::string lin = "mu_s = " + fixed4(fit.mu_s) + "\nb = " + fixed4(fit.b) + "\n";
  std::string jop_text;
  if (jop.ok)
    jop_text = "local_law = \"jop\"\nmu_s = " + fixed4(jop.mu_s) + "\nmu_2 = " + fixed4(jop.mu_2) + "\nI_0 = " +
               fixed4(jop.I_0) + "\n";
  auto commented = [](const std::string& text) {
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out += "# " + line + "\n";
    return out;
  };
  if (use_jop) snippet << "# mu(I) of Jop, Forterre & Pouliquen (smaller chi2/dof than the linear law)\n" << jop_text << "# the linear law:\n" << commented(lin);
  else snippet << "# mu = mu_s + b I\n" << lin << (jop.ok ? "# the law of Jop, Forterre & Pouliquen:\n" + commented(jop_text) : "");
  say("\n%s", snippet.str().c_str());
  if (!o.output.empty()) {
    JsonWriter j;
    j.begin_object();
    j.value("i_max", o.i_max);
    j.begin_object("linear");
    j.value("law", std::string("mu = mu_s + b I"));
    j.value("mu_s", fit.mu_s).value("mu_s_err", fit.mu_s_err);
    j.value("b", fit.b).value("b_err", fit.b_err);
    j.value("chi2_per_dof", fit.chi2_per_dof).value("runs", (long long)fit.points);
    j.end_object();
    j.begin_object("jop");
    j.value("law", std::string("mu = mu_s + (mu_2 - mu_s) / (1 + I_0 / I)"));
    j.flag("ok", jop.ok);
    j.value("mu_s", jop.mu_s).value("mu_s_err", jop.mu_s_err);
    j.value("mu_2", jop.mu_2).value("mu_2_err", jop.mu_2_err);
    j.value("I_0", jop.I_0).value("I_0_err", jop.I_0_err);
    j.value("chi2_per_dof", jop.chi2_per_dof).value("runs", (long long)jop.points);
    j.end_object();
    j.value("model_snippet", snippet.str());
    j.begin_object("points");
    for (std::size_t k = 0; k < points.size(); ++k) {
      j.begin_object(o.runs[k]);
      j.value("inertial_number", points[k].inertial_number).value("inertial_number_err", points[k].inertial_number_err);
      j.value("mu", points[k].mu).value("mu_err", points[k].mu_err);
      j.flag("fitted", points[k].inertial_number <= o.i_max);
      j.end_object();
    }
    j.end_object();
    j.end_object();
    write_text_file(o.output, "fit", j.str());
  }
  if (!o.plots.empty()) {
    plot::Figures F(o.plots);
    plot::local_law_figure(F, "mu_I", "The local law", "mu(I) of the plane-shear runs with both fits", fitted, &fit,
                           jop.ok ? &jop : nullptr);
    if (!F.plotted()) std::fprintf(stderr, "nlgran: warning: gnuplot failed or is missing: the script is in %s\n", o.plots.c_str());
    say("plot: %s/mu_I.png (and .pdf)\n", o.plots.c_str());
  }
  return 0;
}
}  // namespace

void add_fit_local_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand("fit-local", "Fit the local law mu(I) (linear and Jop et al.) to plane-shear runs");
  cmd->add_option("runs", opts->runs, "Run files (HDF5) of plane_shear scenes")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->output, "Write the fits (both laws, the [model] snippet) as JSON");
  cmd->add_option("--plots", opts->plots, "Draw mu(I) with both fits into this folder (PNG, PDF, data, gnuplot script)");
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing on success");
  cmd->add_option("--i-max", opts->i_max, "Fit only the runs with I <= this (the others are listed)")
      ->check(CLI::PositiveNumber);
  cmd->callback([opts, &action] { action = [opts] { return fit_local_command(*opts); }; });
}

}  // namespace nlgran::apps

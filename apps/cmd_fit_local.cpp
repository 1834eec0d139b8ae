// nlgran fit-local RUN.h5... [-o FIT.json]: mu_s and b of mu = mu_s + b I from PS runs.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "apps/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_writer.h"
#include "core/run_file.h"
#include "dem/local_law_fit.h"

namespace nlgran::apps {

namespace {
struct FitOptions {
  std::vector<std::string> runs;
  std::string output;
};

int fit_local_command(const FitOptions& o) {
  if (!o.output.empty()) check_output_path(o.output, "fit", OutputKind::file, o.runs);
  std::vector<dem::LocalLawPoint> points;
  std::vector<std::pair<dev_t, ino_t>> files;
  for (const auto& path : o.runs) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
      const auto key = std::make_pair(st.st_dev, st.st_ino);
      if (std::find(files.begin(), files.end(), key) != files.end())
        throw InputError(path + ": listed twice (one run is one point of the fit)");
      files.push_back(key);
    }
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
  dem::LocalLawFit fit;
  try {
    fit = dem::fit_local_law(points);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("fit-local: ") + e.what());
  }
  std::printf("%-40s %12s %10s %10s %10s\n", "run", "I", "I_err", "mu", "mu_err");
  for (std::size_t k = 0; k < points.size(); ++k)
    std::printf("%-40s %12.5g %10.2g %10.5f %10.5f\n", o.runs[k].c_str(), points[k].inertial_number,
                points[k].inertial_number_err, points[k].mu, points[k].mu_err);
  std::printf("mu_s = %.4f +- %.4f   b = %.3f +- %.3f   chi2/dof = %.2f (%d runs)\n", fit.mu_s,
              fit.mu_s_err, fit.b, fit.b_err, fit.chi2_per_dof, fit.points);
  if (!o.output.empty()) {
    JsonWriter j;
    j.begin_object();
    j.value("model", std::string("mu = mu_s + b I"));
    j.value("mu_s", fit.mu_s).value("mu_s_err", fit.mu_s_err);
    j.value("b", fit.b).value("b_err", fit.b_err);
    j.value("chi2_per_dof", fit.chi2_per_dof).value("runs", (long long)fit.points);
    j.begin_object("points");
    for (std::size_t k = 0; k < points.size(); ++k) {
      j.begin_object(o.runs[k]);
      j.value("inertial_number", points[k].inertial_number).value("inertial_number_err", points[k].inertial_number_err);
      j.value("mu", points[k].mu).value("mu_err", points[k].mu_err);
      j.end_object();
    }
    j.end_object();
    j.end_object();
    write_text_file(o.output, "fit", j.str());
  }
  return 0;
}
}  // namespace

void add_fit_local_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand("fit-local", "Fit mu = mu_s + b I to a set of plane-shear runs");
  cmd->add_option("runs", opts->runs, "Run files (HDF5) of plane_shear scenes")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->output, "Write the fit as JSON");
  cmd->callback([opts, &action] { action = [opts] { return fit_local_command(*opts); }; });
}

}  // namespace nlgran::apps

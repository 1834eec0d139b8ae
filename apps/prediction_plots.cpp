#include "apps/prediction_plots.h"

#include <cmath>
#include <sstream>

namespace nlgran::apps {

using plot::dat;
using plot::literal;

void draw_prediction_figures(plot::Figures& F, const std::vector<ModelPrediction>& predictions,
                             const std::vector<ConvergenceRow>& convergence, const ProfileTable* dem) {
  // ---- profiles: one data file per model, the DEM's strips when there is a run
  for (std::size_t k = 0; k < predictions.size(); ++k) {
    const auto& m = predictions[k];
    std::ostringstream d;
    d << "# " << m.model << " (" << m.mode << "): 1 y, 2 I, 3 D, 4 mu, 5 pressure (sigma_yy), 6 fluidity\n";
    for (std::size_t i = 0; i < m.y.size(); ++i)
      d << dat(m.y[i]) << ' ' << dat(m.inertial_number[i]) << ' ' << dat(m.diffusivity[i]) << ' ' << dat(m.mu[i]) << ' '
        << dat(m.pressure[i]) << ' ' << dat(m.fluidity.empty() ? NAN : m.fluidity[i]) << '\n';
    F.data("model_" + m.model + ".dat", d.str());
  }
  const bool with_dem = dem && dem->columns.count("inertial_number") && dem->columns.count("mu");
  if (with_dem) {
    auto col = [&](const char* n, std::size_t i, bool err) {
      const auto it = dem->columns.find(n);
      return it == dem->columns.end() ? NAN : err ? it->second.err[i] : it->second.value[i];
    };
    std::ostringstream d;
    d << "# the run's strips: 1 y, 2 I, 3 I_err, 4 D, 5 D_err, 6 mu, 7 mu_err, 8 sigma_yy, 9 sigma_yy_err\n";
    for (std::size_t i = 0; i < dem->y.size(); ++i)
      d << dat(dem->y[i]) << ' ' << dat(col("inertial_number", i, false)) << ' ' << dat(col("inertial_number", i, true))
        << ' ' << dat(col("diffusivity", i, false)) << ' ' << dat(col("diffusivity", i, true)) << ' '
        << dat(col("mu", i, false)) << ' ' << dat(col("mu", i, true)) << ' ' << dat(col("sigma_yy", i, false)) << ' '
        << dat(col("sigma_yy", i, true)) << '\n';
    F.data("dem.dat", d.str());
  }
  if (!predictions.empty()) {
    std::ostringstream g;
    g << "  set multiplot layout 1,4\n  set ylabel 'y / d'\n  set key outside below maxrows 3\n  set bmargin 9\n";
    auto panel = [&](const std::string& xlabel, bool log, int model_col, int dem_col) {
      g << (log ? plot::log_axis("x") : "  unset logscale x; set format x '%.3g'\n") << "  set xlabel '" << xlabel << "'\n  plot ";
      std::string sep;
      if (with_dem && dem_col > 0) {
        g << "'dem.dat' using " << dem_col << ":1:($" << dem_col << "-$" << dem_col + 1 << "):($" << dem_col << "+$"
          << dem_col + 1 << ") with xerrorbars pt 7 ps 0.8 lc rgb '#404040' title 'DEM'";
        sep = ", \\\n    ";
      }
      for (std::size_t k = 0; k < predictions.size(); ++k) {
        g << sep << "'model_" << predictions[k].model << ".dat' using " << model_col << ":1 with lines lw 2 lc rgb '"
          << plot::colour(int(k)) << "'" << (k % 2 ? " dt 2" : "") << " title " << literal(predictions[k].model);
        sep = ", \\\n    ";
      }
      g << "\n";
    };
    panel("inertial number I", true, 2, 2);
    panel("diffusivity D / (d^2/t_i)", true, 3, 4);
    panel("stress ratio {/Symbol m} given", false, 4, 6);
    panel("pressure {/Symbol s}_{yy} given / P", false, 5, 8);
    g << "  unset multiplot\n";
    F.add("prediction_profiles", "Every model's I(y) and D(y), and the stress they were given",
          std::string("Each model on the same stress") + (with_dem ? ", beside the run's strips with their error bars." : "."),
          g.str(), 1500, 650, true);
  }

  // ---- convergence: error against grid and against run time, one series per model
  if (!convergence.empty()) {
    std::vector<std::string> models;
    for (const auto& r : convergence)
      if (models.empty() || models.back() != r.model) models.push_back(r.model);
    std::ostringstream d;
    d << "# per model (gnuplot index): grid runtime_seconds error order\n";
    for (const auto& name : models) {
      d << "# " << name << "\n";
      for (const auto& r : convergence)
        if (r.model == name) d << r.grid << ' ' << dat(r.runtime_seconds) << ' ' << dat(r.error) << ' ' << dat(r.order) << '\n';
      d << "\n\n";
    }
    F.data("convergence.dat", d.str());
    std::ostringstream g;
    g << "  set multiplot layout 1,2\n" << plot::log_axis("xy") << "  set ylabel 'error: max |shear rate - reference| / max |reference|'\n"
      << "  set key bottom left\n";
    for (int q = 0; q < 2; ++q) {
      g << "  set xlabel '" << (q == 0 ? "grid cells N" : "run time per solve / s") << "'\n  plot ";
      for (std::size_t k = 0; k < models.size(); ++k)
        g << (k ? ", \\\n    " : "") << "'convergence.dat' index " << k << " using " << (q == 0 ? 1 : 2)
          << ":3 with linespoints lw 1.5 pt " << plot::filled_pt(int(k)) << " lc rgb '" << plot::colour(int(k)) << "' title "
          << literal(models[k]);
      if (q == 0) g << ", \\\n    10 / x**2 dt 3 lc rgb '#909090' title 'slope -2'";
      g << "\n";
    }
    g << "  unset multiplot\n";
    F.add("convergence", "Error against grid and against run time",
          "Each model on grids 25 ... 6400 cells; the reference is the analytic shear rate where one exists, else the "
          "finest grid (its own point is not drawn: error 0).",
          g.str(), 1300, 600, true);
  }

  // ---- g(y, t) of a transient
  for (const auto& m : predictions) {
    if (m.transient.t.empty() || m.y.empty()) continue;
    const std::size_t nodes = m.y.size(), times = m.transient.t.size();
    std::ostringstream d;
    d << "# " << m.model << " transient: per time (gnuplot index): y fluidity log10(t)\n";
    int blocks = 0;
    for (std::size_t k = 0; k < times; k += std::max<std::size_t>(1, times / 8)) {
      d << "# t = " << dat(m.transient.t[k]) << "\n";
      for (std::size_t i = 0; i < nodes; ++i)
        d << dat(m.y[i]) << ' ' << dat(m.transient.fluidity[k * nodes + i]) << ' ' << dat(std::log10(m.transient.t[k])) << '\n';
      d << "\n\n";
      ++blocks;
    }
    const std::string name = "transient_" + m.model;
    F.data(name + ".dat", d.str());
    std::ostringstream g;
    g << plot::log_axis("x") << "  set xlabel 'fluidity g / (1/t_i)'\n  set ylabel 'y / d'\n"
      << "  set cblabel 'log_{10}(t / t_i)'\n  set palette defined (0 '#fde725', 0.5 '#21918c', 1 '#440154')\n"
      << "  plot for [k=0:" << blocks - 1 << "] '" << name << ".dat' index k using 2:1:3 with lines lw 2 lc palette notitle";
    if (!m.fluidity.empty()) g << ", 'model_" << m.model << ".dat' using 6:1 with lines dt 2 lw 2 lc rgb 'black' title 'final profile'";
    g << "\n";
    F.add(name, "g(y, t): " + m.model, "The fluidity profile at " + std::to_string(blocks) +
          " log-spaced times (colour: log10 t), with the final profile dashed.", g.str(), 900, 650, true);
  }
}

}  // namespace nlgran::apps

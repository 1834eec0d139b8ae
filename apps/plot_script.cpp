#include "apps/plot_script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/atomic_file.h"

namespace nlgran::apps::plot {

std::string fmt(double v, const char* f) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string dat(double v) {
  if (!std::isfinite(v)) return "NaN";
  char b[32];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}

namespace {
const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                          "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
const int kFilled[] = {7, 5, 9, 11, 13, 15};
}  // namespace

std::string colour(int k) { return kColours[k % 10]; }
int filled_pt(int k) { return kFilled[k % 6]; }
int open_pt(int k) { return kFilled[k % 6] - 1; }

std::string script(const std::string& name, const std::string& body, int w, int h, bool enhanced) {
  const char* text = enhanced ? "enhanced" : "noenhanced";
  std::ostringstream s;
  s << "# " << name << ": redraw with `gnuplot " << name << ".gp` in this directory (PNG and PDF)\n"
    << "do for [format in \"png pdf\"] {\n"
    << "  if (format eq \"png\") { set terminal pngcairo size " << w << "," << h << " " << text
    << " font 'Sans,11'; set output '" << name << ".png' }\n"
    << "  if (format eq \"pdf\") { set terminal pdfcairo size " << w / 100.0 << "in," << h / 100.0 << "in " << text
    << " font 'Sans,9'; set output '" << name << ".pdf' }\n"
    << "  reset\n"
    << "  set format x '%g'; set format y '%g'\n"
    << "  set key noautotitle\n"
    << body << "  set output\n}\n";
  return s.str();
}

std::string literal(const std::string& text) {
  std::string q;
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return "'" + q + "' noenhanced";
}

std::string log_axis(const std::string& axis) {
  std::string s;
  for (char a : axis) s += std::string("  set logscale ") + a + "; set format " + a + " '10^{%L}'\n";
  return s;
}

std::string palette_mu(double mu_s, double mu_hi, double mu_lo) {
  return "  set cbrange [" + dat(mu_lo) + ":" + dat(mu_hi) + "]\n  set palette defined (" + dat(mu_lo) + " '#404040', " + dat(mu_s) + " '#d9d9d9', " +
         dat(mu_s + 1e-4) + " '#2ca02c', " + dat(mu_hi) + " '#1f3fb4')\n  set cblabel 'mu (grey: < mu_s = " +
         fmt(mu_s, "%.3f") + ")' noenhanced\n";
}

bool run_gnuplot(const std::string& plots_dir, const std::string& name) {
  const std::string cmd = "cd '" + plots_dir + "' && gnuplot '" + name + ".gp' > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

Figures::Figures(std::string dir) : dir_(std::move(dir)) { ensure_directory(dir_); }

void Figures::data(const std::string& file, const std::string& text) {
  write_text_file(dir_ + "/" + file, "figure data", text);
}

void Figures::add(const std::string& name, const std::string& title, const std::string& caption,
                  const std::string& body, int w, int h, bool enhanced) {
  write_text_file(dir_ + "/" + name + ".gp", "figure script", script(name, body, w, h, enhanced));
  plotted_ = run_gnuplot(dir_, name) && plotted_;
  list_.push_back({name, title, caption});
}

void local_law_figure(Figures& F, const std::string& name, const std::string& title, const std::string& caption,
                      const std::vector<dem::LocalLawPoint>& points, const dem::LocalLawFit* linear,
                      const dem::JopLawFit* jop) {
  std::ostringstream d;
  d << "# PS runs: I I_err mu mu_err\n";
  double lo = 1e300, hi = 0;
  for (const auto& p : points) {
    d << dat(p.inertial_number) << ' ' << dat(p.inertial_number_err) << ' ' << dat(p.mu) << ' ' << dat(p.mu_err) << '\n';
    lo = std::min(lo, p.inertial_number), hi = std::max(hi, p.inertial_number);
  }
  F.data(name + ".dat", d.str());
  std::ostringstream g;
  g << log_axis("x") << "  set xrange [" << dat(lo / 2) << ":" << dat(hi * 2) << "]\n"
    << "  set xlabel 'inertial number I'\n  set ylabel 'stress ratio {/Symbol m}'\n  set key top left\n  set samples 300\n";
  if (linear) g << "  lin(x) = " << dat(linear->mu_s) << " + " << dat(linear->b) << " * x\n";
  if (jop)
    g << "  jop(x) = " << dat(jop->mu_s) << " + (" << dat(jop->mu_2) << " - " << dat(jop->mu_s) << ") / (1 + " << dat(jop->I_0)
      << " / x)\n";
  g << "  paper(x) = 0.26 + 1.1 * x\n  plot '" << name << ".dat' using 1:3:2:4 with xyerrorbars pt 7 lc rgb '#1f77b4' title 'DEM, PS runs'";
  if (linear)
    g << ", lin(x) lw 2 lc rgb '#d62728' title "
      << literal("mu_s + b I: mu_s = " + fmt(linear->mu_s, "%.4f") + " +- " + fmt(linear->mu_s_err, "%.2g") + ", b = " +
                 fmt(linear->b, "%.3f") + " +- " + fmt(linear->b_err, "%.2g") + " (chi2/dof " + fmt(linear->chi2_per_dof, "%.2g") + ")");
  if (jop)
    g << ", jop(x) lw 2 lc rgb '#2ca02c' title "
      << literal("Jop et al.: mu_s = " + fmt(jop->mu_s, "%.4f") + ", mu_2 = " + fmt(jop->mu_2, "%.3f") + ", I_0 = " +
                 fmt(jop->I_0, "%.3g") + " (chi2/dof " + fmt(jop->chi2_per_dof, "%.2g") + ")");
  g << ", paper(x) dt 2 lw 2 lc rgb 'gray40' title " << literal("the study: 0.26 + 1.1 I") << "\n";
  F.add(name, title, caption, g.str(), 1150, 650, true);
}

}  // namespace nlgran::apps::plot

#pragma once
// What every nlgran figure shares: gnuplot scripts that draw PNG and PDF with the same commands,
// numbers for data files, a fixed set of distinguishable colours and symbols, the absolute mu
// palette (grey below mu_s, colour above) and 10^x ticks on log axes. Each figure is written as
// NAME.gp and its data beside NAME.png / NAME.pdf, so a reader can restyle it (`gnuplot NAME.gp`).
#include <string>
#include <vector>

#include "dem/local_law_fit.h"

namespace nlgran::apps::plot {

/// A number for text: NaN/inf as "–".
std::string fmt(double v, const char* f = "%.3g");
/// A number for a data file: full precision, NaN/inf as gnuplot's missing value NaN.
std::string dat(double v);

/// Ten distinguishable colours (Tableau 10), never reused before ten series.
std::string colour(int k);
/// Filled symbols (gnuplot point types) and their open counterparts.
int filled_pt(int k);
int open_pt(int k);

/// The script of figure `name`: `body` drawn as a w x h PNG and as a PDF of the same proportions.
/// `enhanced`: gnuplot's enhanced text (10^{x} ticks, d^2, t_i); then every text holding _, ^ or @
/// that must show as typed goes through literal().
std::string script(const std::string& name, const std::string& body, int w = 900, int h = 650,
                   bool enhanced = false);
/// A quoted gnuplot string shown as typed under enhanced text: "'text' noenhanced".
std::string literal(const std::string& text);
/// "set logscale x; set format x '10^{%L}'" for `axis` (x, y or xy): under enhanced text.
std::string log_axis(const std::string& axis);

/// The absolute mu palette: cbrange [mu_lo, mu_hi], dark grey to light grey below mu_s, green to
/// blue above (cbrange and the palette's ends are the same numbers, so gnuplot does not rescale).
std::string palette_mu(double mu_s, double mu_hi, double mu_lo = 0);

/// gnuplot NAME.gp in `dir`; false if it failed or gnuplot is missing.
bool run_gnuplot(const std::string& dir, const std::string& name);

struct Figure {
  std::string name, title, caption;
};

/// A folder of figures: data files and scripts written, each script run as it is added.
class Figures {
 public:
  explicit Figures(std::string dir);
  void data(const std::string& file, const std::string& text);
  void add(const std::string& name, const std::string& title, const std::string& caption, const std::string& body,
           int w = 1150, int h = 650, bool enhanced = false);
  const std::vector<Figure>& list() const { return list_; }
  bool plotted() const { return plotted_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::vector<Figure> list_;
  bool plotted_ = true;
};

/// mu(I) of plane-shear runs with their error bars, the fitted laws (either may be null) and the
/// study's line 0.26 + 1.1 I (Fig. 1b).
void local_law_figure(Figures& F, const std::string& name, const std::string& title, const std::string& caption,
                      const std::vector<dem::LocalLawPoint>& points, const dem::LocalLawFit* linear,
                      const dem::JopLawFit* jop);

}  // namespace nlgran::apps::plot

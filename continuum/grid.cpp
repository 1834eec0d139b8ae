#include "continuum/grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nlgran::continuum {

Grid::Grid(std::vector<double> y) : y_(std::move(y)) {
  if (y_.size() < 3) throw std::invalid_argument("a grid needs at least 2 cells");
  for (std::size_t i = 0; i + 1 < y_.size(); ++i)
    if (!(y_[i + 1] > y_[i]) || !std::isfinite(y_[i + 1]))
      throw std::invalid_argument("grid nodes must be finite and strictly increasing (node " +
                                  std::to_string(i + 1) + ")");
}

Grid Grid::uniform(double y_bottom, double y_top, int cells) {
  if (cells < 2) throw std::invalid_argument("a grid needs at least 2 cells");
  std::vector<double> y(cells + 1);
  for (int i = 0; i <= cells; ++i) y[i] = y_bottom + (y_top - y_bottom) * i / cells;
  y[cells] = y_top;
  return Grid(std::move(y));
}

Grid Grid::clustered(double y_bottom, double y_top, int cells, double ratio) {
  if (cells < 2) throw std::invalid_argument("a grid needs at least 2 cells");
  if (!(ratio > 0)) throw std::invalid_argument("grid clustering ratio must be > 0");
  // Link length w(s) = ratio + (1 - ratio) sin(pi s), s = position / height: `ratio` at the walls,
  // 1 in the middle, smooth in between (so the scheme stays second order).
  std::vector<double> w(cells);
  const double pi = std::acos(-1.0);
  double total = 0;
  for (int i = 0; i < cells; ++i) {
    const double s = (i + 0.5) / cells;
    w[i] = ratio + (1 - ratio) * std::sin(pi * s);
    total += w[i];
  }
  std::vector<double> y(cells + 1);
  y[0] = y_bottom;
  double acc = 0;
  for (int i = 0; i < cells; ++i) {
    acc += w[i];
    y[i + 1] = y_bottom + (y_top - y_bottom) * acc / total;
  }
  y[cells] = y_top;
  return Grid(std::move(y));
}

Grid Grid::from_nodes(std::vector<double> y) { return Grid(std::move(y)); }

double Grid::control_volume(std::size_t i) const {
  const double left = i > 0 ? link(i - 1) : 0.0;
  const double right = i + 1 < y_.size() ? link(i) : 0.0;
  return 0.5 * (left + right);
}

double Grid::smallest_link() const {
  double h = link(0);
  for (std::size_t i = 1; i + 1 < y_.size(); ++i) h = std::min(h, link(i));
  return h;
}

}  // namespace nlgran::continuum

#pragma once
// A 1D grid across the flow, y from the bottom wall line to the top one (units: d = 1).
// Vertex-centred finite volumes: unknowns live on the nodes y[0..cells], the walls are nodes 0
// and `cells`, and node i owns the control volume between the midpoints of its two links
// (half a link at a wall). The nodes may be non-uniform.
#include <cstddef>
#include <vector>

namespace nlgran::continuum {

class Grid {
 public:
  /// `cells` equal links on [y_bottom, y_top].
  static Grid uniform(double y_bottom, double y_top, int cells);
  /// Links that shrink geometrically towards both walls by `ratio` (link at a wall / link in the
  /// middle), for resolving wall layers; ratio = 1 is uniform.
  static Grid clustered(double y_bottom, double y_top, int cells, double ratio);
  /// Nodes given explicitly (strictly increasing, at least 3).
  static Grid from_nodes(std::vector<double> y);

  const std::vector<double>& y() const { return y_; }
  std::size_t nodes() const { return y_.size(); }
  int cells() const { return static_cast<int>(y_.size()) - 1; }
  double bottom() const { return y_.front(); }
  double top() const { return y_.back(); }
  double link(std::size_t i) const { return y_[i + 1] - y_[i]; }  ///< length of link i, i+1
  double control_volume(std::size_t i) const;                      ///< node i's share of y
  double smallest_link() const;

 private:
  explicit Grid(std::vector<double> y);
  std::vector<double> y_;
};

}  // namespace nlgran::continuum

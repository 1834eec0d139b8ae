#pragma once
// Verlet neighbour list built from a cell grid, with the tangential contact history stored per
// listed pair. Half list: each pair once, as (i, j) with i < j, partners of a row sorted.
// A pair is listed when |x_i - x_j| < a_i + a_j + skin (minimum image). The history of every
// pair that stays listed is carried across rebuilds, including reorderings of the grains.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/state_archive.h"
#include "dem/grains.h"
#include "dem/thread_team.h"

namespace nlgran::dem {

/// dx moved by a multiple of the period `length` to its nearest image. Multiplies by 1 / length: in
/// a loop over pairs with `length` held in a local, the reciprocal is computed once (the 3.6k PS
/// bench was 5% slower dividing per pair with the box read through a reference); the image is the
/// same as dividing for every pair closer than length / 2 less a rounding.
inline void nearest_periodic_image(double& dx, double length) { dx -= length * std::nearbyint(dx * (1.0 / length)); }

/// What the neighbour search needs to know about the box: periodic in x always; in y either
/// periodic with the x shift of the image above (Lees-Edwards), or open (walls, free space).
struct BoxImages {
  double length = 0;
  double height = 0;
  bool periodic_y = false;
  double x_shift_above = 0;

  /// Minimum image of a pair separation (the same images as the boundary policies use).
  void minimum_image(double& dx, double& dy) const {
    if (periodic_y) {
      if (dy > 0.5 * height) dy -= height, dx -= x_shift_above;
      else if (dy < -0.5 * height) dy += height, dx += x_shift_above;
    }
    nearest_periodic_image(dx, length);
  }
};

class NeighborList {
 public:
  std::vector<std::uint32_t> row_start;  ///< size N+1; partners of i are [row_start[i], row_start[i+1])
  std::vector<std::uint32_t> partner;
  std::vector<std::uint32_t> row_of;  ///< the row (grain i) of every listed pair: derived, index_rows()
  std::vector<double> tangential_displacement;  ///< contact history xi per listed pair
  std::vector<std::uint8_t> touching;           ///< 1 if the pair was in contact at the last force pass

  std::size_t immobile_begin = SIZE_MAX;  ///< pairs of two grains from here on are not listed (walls)

  std::size_t pairs() const { return partner.size(); }

  /// Derive row_of from row_start (build() does; after loading a checkpoint, once the list is
  /// checked).
  void index_rows();

  /// Build from positions and radii. `old_index_of` maps a grain's new index to its index in the
  /// previous list (empty: unchanged order), so history follows grains that were reordered.
  /// The search and the carrying of the history run on `team`'s threads (none: this thread).
  /// Throws std::invalid_argument if the box is narrower than three cells.
  void build(const GrainArray<double>& x, const GrainArray<double>& y,
             const GrainArray<double>& radius, const BoxImages& box, double skin,
             const std::vector<std::uint32_t>& old_index_of = {}, ThreadTeam* team = nullptr);

  /// The order that sorts grains by cell (row-major), from the last build: for locality.
  const std::vector<std::uint32_t>& cell_order() const { return cell_order_; }

  /// Everything a later step reads (the build's scratch arrays are rebuilt).
  template <class A>
  void state(A& a) {
    a.tag("neighbor_list");
    a.io(immobile_begin);
    a.io(row_start);
    a.io(partner);
    a.io(tangential_displacement);
    a.io(touching);
    a.io(cell_order_);
    row_of.clear();  // derived: index_rows() after the load is checked
  }

  /// After loading a checkpoint: rows, partners and histories consistent with n grains.
  void check_state(std::size_t n) const {
    require_state(row_start.size() == n + 1 && row_start[0] == 0, "neighbour list rows do not match the grains");
    for (std::size_t i = 0; i < n; ++i) require_state(row_start[i] <= row_start[i + 1], "neighbour list rows are not ordered");
    require_state(row_start[n] == partner.size(), "neighbour list rows do not match its pairs");
    require_state(tangential_displacement.size() == partner.size() && touching.size() == partner.size(),
                  "contact histories do not match the pairs");
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = row_start[i]; k < row_start[i + 1]; ++k)
        require_state(partner[k] < n && partner[k] > i, "a neighbour index out of range");
    require_state(cell_order_.empty() || cell_order_.size() == n, "the cell order does not match the grains");
    for (auto c : cell_order_) require_state(c < n, "a cell-order index out of range");
  }

  /// The row ranges [bounds[t], bounds[t+1]) that split the pairs evenly over `parts` threads.
  std::vector<std::size_t> balanced_rows(int parts) const;

 private:
  std::vector<std::uint32_t> cell_order_;
  std::vector<std::uint32_t> cell_start_, cell_of_;
  std::vector<std::uint32_t> old_row_start_, old_partner_;
  std::vector<std::vector<std::uint32_t>> part_partner_;  ///< per-thread rows during a build
  std::vector<double> old_history_;
  std::vector<std::uint8_t> old_touching_;
};

}  // namespace nlgran::dem

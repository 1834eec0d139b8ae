#pragma once
// Time-averaged strip profiles (docs/measurements.md) with block error bars.
//
// Each sample adds, per strip of width w (strip k covers [y0 + k w, y0 + (k+1) w)):
//  - the area of the disk pieces inside it (phi = area / (L w));
//  - per grain centre: sums for a linear regression of v_x and v_y on y within the strip, so
//    that dv^2 = <|v - vbar(y)|^2> is the residual about the time-averaged local profile (the
//    mean-flow gradient inside a strip does not count as fluctuation);
//  - the kinetic stress sum m dv (x) dv and the contact stress sum F (x) l, each contact's dipole
//    shared among the strips its branch vector crosses in proportion to the length inside each.
// Compression is positive. The stress of a strip is its sum / (L w samples).
// Error bars: the measurement is cut into blocks in time; err = std(block values)/sqrt(blocks).
// Shear rate (column shear_rate, and inertial_number = |shear_rate| / sqrt(sigma_yy)): the slope
// of the transport velocity profile vx_transport by least squares over the strip and `window`
// neighbours on each side (measure.shear_rate_strips; default 1, the central difference, which
// overstates I by 21% on an exponential profile falling 3x per strip, against 86% with two on
// each side, computed); fewer near an open end, the three strips at the end for the end strip
// itself; across a Lees-Edwards boundary the image velocity jump is added. The transport
// velocity of a strip is measured from grain displacements, not sampled velocities: between two
// samples every grain's x displacement counts for the strip of its mid-point, and the strip's
// mean displacement over the interval / interval is averaged over intervals with equal weight.
// Displacements integrate the velocity over every step, so the rattling of caged grains cancels
// instead of adding noise, and equal weights per interval keep a coherent plug motion (the whole
// plug speeding up and slowing down while its layers move in and out of the strips) from
// appearing as a gradient. The grain-weighted vx column (the mean momentum / mass) is kept.
#include <cmath>
#include <optional>
#include <vector>

#include "core/run_data.h"
#include "core/state_archive.h"
#include "dem/force_loop.h"
#include "dem/grains.h"

namespace nlgran::dem {

struct StripGrid {
  double y0 = 0;     ///< bottom of strip 0
  double width = 1;  ///< strip width
  int count = 0;
  bool periodic = false;  ///< PS: strips wrap in y (height = count * width)

  /// Unwrapped index of the strip holding y (may be < 0 or >= count).
  int raw_index(double y) const { return int(std::floor((y - y0) / width)); }
  /// Index of a raw index in the grid: wrapped if periodic, else -1 outside.
  int fold(int k) const {
    if (periodic) return ((k % count) + count) % count;
    return k >= 0 && k < count ? k : -1;
  }
  /// Strip of y, or -1 outside a non-periodic grid.
  int index(double y) const { return fold(raw_index(y)); }
};

class StripProfiles {
 public:
  StripProfiles(int strips, int blocks, double length);

  /// Add one sample of the state (contacts: the records of the force pass at this state). Only
  /// grains [0, counted) count as grains of the flow (walls are not); every contact counts.
  /// `t`: the time of the sample (transport velocity from the displacements since the last one).
  void add_sample(int block, double t, const StripGrid& grid, const Grains& g,
                  const std::vector<ContactRecord>& contacts, std::size_t counted = SIZE_MAX);

  /// Profiles over the strips. `velocity_jump`: for PS the velocity of the image above
  /// (shear rate * H), used by the shear-rate stencil across the periodic boundary.
  /// `window`: strips on each side of the least-squares slope of the shear rate.
  ProfileTable profiles(const StripGrid& mean_grid, std::optional<double> velocity_jump, int window = 1) const;

  /// Whole-cell values (PS): mu, inertial_number (shear rate from the regression slope of v_x on
  /// y over all grains), phi, dv, sigma_*.
  std::map<std::string, ScalarWithError> bulk() const;

  int blocks_with_data() const;

  /// After loading a checkpoint: the scene's strips and blocks, sums of that size.
  void check_state(int strips, int blocks, std::size_t grains) const {
    require_state(strips_ == strips && blocks_ == blocks, "the strip or block count differs from the scene's");
    require_state(sums_.size() == std::size_t(strips_) * std::size_t(blocks_), "profile sums do not match the strips");
    require_state(transport_.size() == sums_.size(), "transport sums do not match the strips");
    require_state(prev_x_.size() == prev_y_.size() && (prev_x_.empty() || prev_x_.size() == grains),
                  "the previous positions do not match the grains");
  }

  template <class A>
  void state(A& a) {
    a.tag("strip_profiles");
    a.io(strips_), a.io(blocks_), a.io(length_), a.io(mean_width_sum_), a.io(mean_width_samples_), a.io(sums_);
    a.io(transport_), a.io(prev_t_), a.io(prev_x_), a.io(prev_y_);
  }

 private:
  struct Sums {
    double samples = 0;
    double n = 0, sy = 0, syy = 0, svx = 0, svxy = 0, svxx = 0, svy = 0, svyy = 0, svyv = 0;
    double area = 0;
    double m = 0, mvx = 0, mvy = 0, mvxvx = 0, mvxvy = 0, mvyvy = 0;
    double cxx = 0, cxy = 0, cyy = 0;  ///< contact sums F_a l_b
    void add(const Sums& o);
  };
  struct Transport {
    double intervals = 0;  ///< intervals with grains in the strip
    double v = 0;          ///< sum over them of the strip's mean displacement / interval
  };
  struct Values {
    double phi, vx, sxx, sxy, syy, dvx, dvy, dv, count;
  };
  struct Kinetic {
    double xx = 0, xy = 0, yy = 0;  ///< sum m dv_a dv_b about the mean velocity of the strip
  };
  static Kinetic kinetic(const Sums& s);
  /// Values of pooled sums; `kinetic_override`: the kinetic sums to use instead of those of `s`
  /// (whole cell: the sum of the strips' own fluctuations, not the variance of the mean flow).
  static Values values(const Sums& s, const Kinetic* kinetic_override = nullptr);
  void add_transport(int block, double t, const StripGrid& grid, const Grains& g, std::size_t counted);
  Transport& transport_at(int block, int strip) { return transport_[std::size_t(block) * strips_ + strip]; }
  const Transport& transport_at(int block, int strip) const {
    return transport_[std::size_t(block) * strips_ + strip];
  }
  Sums& at(int block, int strip) { return sums_[std::size_t(block) * strips_ + strip]; }
  const Sums& at(int block, int strip) const { return sums_[std::size_t(block) * strips_ + strip]; }

  int strips_, blocks_;
  double length_;
  double mean_width_sum_ = 0, mean_width_samples_ = 0;
  std::vector<Sums> sums_;  ///< [block][strip]
  std::vector<Transport> transport_;  ///< [block][strip]
  double prev_t_ = 0;
  std::vector<double> prev_x_, prev_y_;  ///< by grain id at the last sample (empty before the first)
};

}  // namespace nlgran::dem

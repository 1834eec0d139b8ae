#pragma once
// Cage-escape events (docs/measurements.md; optional: measure.cage_events). Each grain's cage is
// the mean of its positions since it last escaped; an escape is a position farther than cage_radius
// from that mean, after which the cage restarts at the grain. Positions are followed in the frame
// of the local mean flow: x advances by (v_x - mean v_x of its strip) per sample interval, so shear
// advection is not counted as escaping. The rate nu(y) = escapes / (grain-samples x interval), per
// grain per t_i, with a Poisson error.
#include <cstdint>
#include <vector>

#include "core/run_data.h"
#include "core/state_archive.h"
#include "dem/grains.h"
#include "dem/strip_profiles.h"

namespace nlgran::dem {

struct CageEvent {
  double t, y;
  std::uint32_t grain;
};

class CageTracker {
 public:
  CageTracker() = default;
  CageTracker(std::size_t grains, int strips, double cage_radius, double interval);

  /// One sample at time t: grains [0, counted) of g, strips by `grid`, y measured from `y_origin`.
  void sample(double t, const StripGrid& grid, const Grains& g, std::size_t counted, double y_origin);

  const std::vector<CageEvent>& events() const { return events_; }
  /// nu per strip with error and the grain-samples behind it.
  ProfileColumn rate() const;

  /// After loading a checkpoint (when cage events are on): per-grain and per-strip arrays.
  void check_state(int strips, std::size_t grains) const {
    require_state(strips_ == strips, "the cage tracker's strip count differs from the scene's");
    for (auto* v : {&x_, &cx_, &cy_, &n_}) require_state(v->size() == grains, "cage arrays do not match the grains");
    require_state(escapes_.size() == std::size_t(strips) && grain_samples_.size() == std::size_t(strips),
                  "cage rates do not match the strips");
  }

  template <class A>
  void state(A& a) {
    a.tag("cage_tracker");
    a.io(radius_), a.io(interval_), a.io(strips_), a.io(started_), a.io(x_), a.io(cx_), a.io(cy_), a.io(n_);
    a.io(events_), a.io(escapes_), a.io(grain_samples_);
  }

 private:
  double radius_ = 0.3, interval_ = 0.1;
  int strips_ = 1;
  bool started_ = false;
  std::vector<double> x_, cx_, cy_, n_;  ///< by grain id: co-moving x; cage sums of x, y; count
  std::vector<CageEvent> events_;
  std::vector<double> escapes_, grain_samples_;  ///< by strip
};

}  // namespace nlgran::dem

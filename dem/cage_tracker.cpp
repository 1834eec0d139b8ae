#include "dem/cage_tracker.h"

#include <cmath>

namespace nlgran::dem {

CageTracker::CageTracker(std::size_t grains, int strips, double cage_radius, double interval)
    : radius_(cage_radius), interval_(interval), strips_(strips), x_(grains, 0.0), cx_(grains, 0.0),
      cy_(grains, 0.0), n_(grains, 0.0), escapes_(std::size_t(strips), 0.0), grain_samples_(std::size_t(strips), 0.0) {}

void CageTracker::sample(double t, const StripGrid& grid, const Grains& g, std::size_t counted, double y_origin) {
  // mean v_x per strip at this sample
  std::vector<double> sum(std::size_t(strips_), 0.0), cnt(std::size_t(strips_), 0.0);
  for (std::size_t i = 0; i < counted; ++i) {
    const int k = grid.index(g.y[i]);
    if (k >= 0 && k < strips_) sum[std::size_t(k)] += g.vx[i], cnt[std::size_t(k)] += 1;
  }
  for (std::size_t i = 0; i < counted; ++i) {
    const std::uint32_t id = g.id[i];
    const int k = grid.index(g.y[i]);
    const double mean_vx = (k >= 0 && k < strips_ && cnt[std::size_t(k)] > 0) ? sum[std::size_t(k)] / cnt[std::size_t(k)] : 0.0;
    if (started_) x_[id] += (g.vx[i] - mean_vx) * interval_;
    const double y = g.y[i] - y_origin;
    if (n_[id] > 0) {
      const double dx = x_[id] - cx_[id] / n_[id], dy = y - cy_[id] / n_[id];
      if (dx * dx + dy * dy > radius_ * radius_) {
        events_.push_back({t, y, id});
        if (k >= 0 && k < strips_) escapes_[std::size_t(k)] += 1;
        cx_[id] = cy_[id] = n_[id] = 0;
      }
    }
    cx_[id] += x_[id], cy_[id] += y, n_[id] += 1;
    if (k >= 0 && k < strips_) grain_samples_[std::size_t(k)] += 1;
  }
  started_ = true;
}

ProfileColumn CageTracker::rate() const {
  ProfileColumn c;
  for (int k = 0; k < strips_; ++k) {
    const double exposure = grain_samples_[std::size_t(k)] * interval_;
    const double e = escapes_[std::size_t(k)];
    c.value.push_back(exposure > 0 ? e / exposure : 0.0);
    c.err.push_back(exposure > 0 ? std::sqrt(std::max(e, 1.0)) / exposure : 0.0);
    c.count.push_back(std::int64_t(grain_samples_[std::size_t(k)]));
  }
  return c;
}

}  // namespace nlgran::dem

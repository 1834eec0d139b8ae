#pragma once
// Mean square displacement of unwrapped y, per strip of origin, on the fly (docs/measurements.md):
//   Delta^2(t, y) = < (y_i(t_j + t) - y_i(t_j))^2 >  over grains i in strip y at t_j and over
//   M reference times t_j drawn at random in the measurement, on log-spaced lags t.
// Only the positions at the M origins are stored (freed after the origin's last lag), never a
// trajectory. Origins are dealt into `groups` groups so that the diffusivity fit can be repeated
// per group for an error bar.
// Long lags from fewer origins: every origin serves every lag up to `all_origins_until` and the
// first lag past it (the diffusivity fit's trusted lags and the neighbour its local exponent
// reads). A longer lag t is served by every s-th origin in time order, s the largest power of two
// that keeps those origins' mean spacing within t / 4 (at most 8, and at most the origins per
// group, so that every group keeps an origin at every lag): windows that far apart and that long
// overlap by more than 3/4, so the dropped origins added little that the kept ones do not carry.
// An origin is freed after its own last lag: with 100 origins over half the measurement, some 30
// are live at mid-measurement instead of all 100.
// Storage: each grain's y at the first origin in double (8 B per grain), and per live origin the
// grain's y relative to that reference in float and its strip in 16 bits (6 B per grain): 608 B
// per grain at 100 live origins, ~230 B with the long lags thinned (bench_msd). The relative
// float keeps the displacement's error at |y0 - y_ref| 2^-24 (6e-7 d after a wander of 10 d), so
// a creeping grain keeps its precision: in test_msd, grains 500 d from the cell moving 1e-6 d in
// the smallest lag give the exact MSD to 1.7e-6 (relative).
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/run_data.h"
#include "core/state_archive.h"

namespace nlgran::dem {

struct MsdSchedule {
  int origins = 100;
  int lags = 48;
  std::int64_t first_step = 0;  ///< first step of the measurement
  std::int64_t steps = 0;       ///< length of the measurement in steps
  double dt = 1;
  double min_lag = 0.01;        ///< t_i
  double max_lag = 0;           ///< t_i; 0 = half the measurement
  /// t_i; lags up to this (and the first past it) from every origin, longer ones from a thinned
  /// subset (infinite: every origin at every lag)
  double all_origins_until = std::numeric_limits<double>::infinity();
  int strips = 1;
  int groups = 10;
};

class MsdRecorder {
 public:
  MsdRecorder() = default;
  MsdRecorder(const MsdSchedule& schedule, std::mt19937_64& rng);

  /// Step of the next origin or lag event (INT64_MAX when done).
  std::int64_t next_step() const {
    return cursor_ < events_.size() ? events_[cursor_].step : INT64_MAX;
  }

  /// Handle all events of `step`: `y_unwrapped` and `strip` are indexed by grain id (strip < 0:
  /// in no strip, counted in the bulk only).
  void process(std::int64_t step, const std::vector<double>& y_unwrapped,
               const std::vector<int>& strip);

  const std::vector<double>& lag_times() const { return lag_time_; }
  /// Bytes held now by the reference and the live origins' snapshots.
  std::size_t snapshot_bytes() const {
    std::size_t b = reference_y_.capacity() * sizeof(double);
    for (std::size_t o = 0; o < snapshot_y_.size(); ++o)
      b += snapshot_y_[o].capacity() * sizeof(float) + snapshot_strip_[o].capacity() * sizeof(std::int16_t);
    return b;
  }
  /// Origins serving each lag [lag] (each origin serves a first run of the lags).
  std::vector<int> origins_per_lag() const;
  /// The most strips the 16-bit snapshots can hold.
  static constexpr int kMaxStrips = std::numeric_limits<std::int16_t>::max();
  /// The sparsest thinning of the long lags: every 8th origin.
  static constexpr int kMaxOriginStride = 8;
  int groups() const { return groups_; }
  int strips() const { return strips_; }

  /// Pooled table over all origins.
  MsdTable table() const;
  /// MSD of one group for one strip (strip = -1: bulk), [lag]; NaN where empty.
  std::vector<double> group_curve(int group, int strip) const;

  /// After loading a checkpoint: strips as the scene's, every event, snapshot and sum in range
  /// for `grains` grains.
  void check_state(int strips, std::size_t grains) const {
    require_state(strips_ == strips && groups_ >= 1 && groups_ <= 1000, "the MSD strip or group count is out of range");
    const std::size_t origins = lags_left_.size();
    require_state(snapshot_y_.size() == origins && snapshot_strip_.size() == origins, "MSD origins disagree");
    require_state(reference_y_.empty() || reference_y_.size() == grains, "the MSD reference does not match the grains");
    require_state(lag_steps_.size() == lag_time_.size() && cursor_ <= events_.size(), "MSD lags or cursor out of range");
    for (const Event& e : events_)
      require_state(e.origin >= 0 && std::size_t(e.origin) < origins && e.lag >= -1 &&
                        e.lag < int(lag_time_.size()),
                    "an MSD event out of range");
    for (std::size_t o = 0; o < origins; ++o) {
      require_state(lags_left_[o] >= 0 && lags_left_[o] <= int(lag_time_.size()), "MSD lags left out of range");
      require_state(snapshot_y_[o].size() == snapshot_strip_[o].size() &&
                        (snapshot_y_[o].empty() || (snapshot_y_[o].size() == grains && reference_y_.size() == grains)),
                    "an MSD snapshot does not match the grains");
      for (int s : snapshot_strip_[o]) require_state(s >= -1 && s < strips_, "an MSD strip index out of range");
    }
    const std::size_t cells = std::size_t(groups_) * std::size_t(strips_ + 1) * lag_time_.size();
    require_state(sum_.size() == cells && count_.size() == cells, "MSD sums do not match strips and lags");
  }

  template <class A>
  void state(A& a) {
    a.tag("msd");
    a.io(events_), a.io(cursor_), a.io(lag_time_), a.io(lag_steps_), a.io(strips_), a.io(groups_);
    a.io(reference_y_), a.io(snapshot_y_), a.io(snapshot_strip_), a.io(lags_left_), a.io(sum_), a.io(count_);
  }

 private:
  struct Event {
    std::int64_t step;
    int origin;
    int lag;  ///< -1: take the snapshot
  };
  std::size_t index(int group, int strip, int lag) const {
    return (std::size_t(group) * (strips_ + 1) + std::size_t(strip + 1)) * lag_time_.size() +
           std::size_t(lag);
  }

  std::vector<Event> events_;
  std::size_t cursor_ = 0;
  std::vector<double> lag_time_;
  std::vector<std::int64_t> lag_steps_;
  int strips_ = 1, groups_ = 1;
  std::vector<double> reference_y_;              ///< [grain]: y at the first origin
  std::vector<std::vector<float>> snapshot_y_;   ///< [origin][grain]: y - reference_y_
  std::vector<std::vector<std::int16_t>> snapshot_strip_;
  std::vector<int> lags_left_;
  std::vector<double> sum_;          ///< [group][strip+1][lag], strip+1 = 0 is the bulk
  std::vector<std::int64_t> count_;
};

}  // namespace nlgran::dem

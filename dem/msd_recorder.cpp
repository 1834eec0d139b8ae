#include "dem/msd_recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace nlgran::dem {

MsdRecorder::MsdRecorder(const MsdSchedule& s, std::mt19937_64& rng) {
  if (s.strips < 1 || s.strips > kMaxStrips)
    throw std::invalid_argument("the MSD needs 1 to " + std::to_string(kMaxStrips) + " strips, not " + std::to_string(s.strips));
  strips_ = s.strips;
  groups_ = std::max(1, std::min(s.groups, s.origins));
  const double max_lag = s.max_lag > 0 ? s.max_lag : 0.5 * double(s.steps) * s.dt;
  const double min_lag = std::min(std::max(s.min_lag, s.dt), max_lag);
  // log-spaced lags rounded to whole steps, duplicates removed
  for (int k = 0; k < s.lags; ++k) {
    const double f = s.lags > 1 ? double(k) / (s.lags - 1) : 1.0;
    const double t = min_lag * std::pow(max_lag / min_lag, f);
    const std::int64_t st = std::max<std::int64_t>(1, std::llround(t / s.dt));
    if (lag_steps_.empty() || st > lag_steps_.back()) lag_steps_.push_back(st);
  }
  for (auto st : lag_steps_) lag_time_.push_back(double(st) * s.dt);
  const std::int64_t last_origin = s.steps - lag_steps_.back();
  if (last_origin < 0) throw std::invalid_argument("MSD lags longer than the measurement");
  std::uniform_int_distribution<std::int64_t> pick(0, last_origin);
  std::vector<std::int64_t> origin_step(std::size_t(s.origins));
  for (auto& o : origin_step) o = s.first_step + pick(rng);
  std::sort(origin_step.begin(), origin_step.end());
  // the stride of origins serving each lag (header): 1 up to all_origins_until and one lag past it
  int max_stride = 1;
  while (2 * max_stride <= std::min(kMaxOriginStride, s.origins / groups_)) max_stride *= 2;
  const double span = double(last_origin) * s.dt;  // origins fall in [0, span]
  std::vector<int> stride(lag_steps_.size(), 1);
  bool past = false;
  for (std::size_t k = 0; k < lag_steps_.size(); ++k) {
    if (!(lag_time_[k] > s.all_origins_until)) continue;
    if (!past) {
      past = true;
      continue;
    }
    const double fit = span > 0 ? double(s.origins) * lag_time_[k] / (4 * span) : double(max_stride);
    while (2 * stride[k] <= std::min(double(max_stride), fit)) stride[k] *= 2;
  }
  for (int o = 0; o < s.origins; ++o) {
    events_.push_back({origin_step[std::size_t(o)], o, -1});
    int lags = 0;
    for (std::size_t k = 0; k < lag_steps_.size() && o % stride[k] == 0; ++k, ++lags)
      events_.push_back({origin_step[std::size_t(o)] + lag_steps_[k], o, int(k)});
    lags_left_.push_back(lags);
  }
  std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) {
    return a.step != b.step ? a.step < b.step : a.lag < b.lag;  // snapshots before lags
  });
  snapshot_y_.resize(std::size_t(s.origins));
  snapshot_strip_.resize(std::size_t(s.origins));
  sum_.assign(std::size_t(groups_) * (strips_ + 1) * lag_time_.size(), 0.0);
  count_.assign(sum_.size(), 0);
}

void MsdRecorder::process(std::int64_t step, const std::vector<double>& y_unwrapped,
                          const std::vector<int>& strip) {
  while (cursor_ < events_.size() && events_[cursor_].step == step) {
    const Event e = events_[cursor_++];
    const std::size_t o = std::size_t(e.origin);
    if (e.lag < 0) {
      if (reference_y_.empty()) reference_y_ = y_unwrapped;
      if (reference_y_.size() != y_unwrapped.size() || strip.size() != y_unwrapped.size())
        throw std::logic_error("MSD snapshot of another grain count");
      auto& y0 = snapshot_y_[o];
      auto& s0 = snapshot_strip_[o];
      y0.resize(y_unwrapped.size());
      s0.resize(y_unwrapped.size());
      for (std::size_t i = 0; i < y0.size(); ++i) {
        y0[i] = float(y_unwrapped[i] - reference_y_[i]);
        s0[i] = std::int16_t(strip[i]);
      }
      continue;
    }
    // origins are numbered in time order: contiguous groups come from separate stretches of the
    // run, so their spread estimates the error (interleaved groups shared the same trajectories)
    const int group = int(std::int64_t(e.origin) * groups_ / std::int64_t(lags_left_.size()));
    const auto& y0 = snapshot_y_[o];
    const auto& s0 = snapshot_strip_[o];
    double bulk = 0;
    for (std::size_t i = 0; i < y0.size(); ++i) {
      const double d = (y_unwrapped[i] - reference_y_[i]) - double(y0[i]);
      const double d2 = d * d;
      bulk += d2;
      if (s0[i] >= 0) {
        const std::size_t at = index(group, s0[i], e.lag);
        sum_[at] += d2;
        ++count_[at];
      }
    }
    sum_[index(group, -1, e.lag)] += bulk;
    count_[index(group, -1, e.lag)] += std::int64_t(y0.size());
    if (--lags_left_[o] == 0) {
      std::vector<float>().swap(snapshot_y_[o]);
      std::vector<std::int16_t>().swap(snapshot_strip_[o]);
    }
  }
}

std::vector<int> MsdRecorder::origins_per_lag() const {
  std::vector<int> n(lag_time_.size(), 0);
  for (const Event& e : events_)
    if (e.lag >= 0) ++n[std::size_t(e.lag)];
  return n;
}

MsdTable MsdRecorder::table() const {
  MsdTable t;
  t.t = lag_time_;
  t.strips = strips_;
  const std::size_t nl = lag_time_.size();
  t.value.assign(std::size_t(strips_) * nl, 0.0);
  t.count.assign(t.value.size(), 0);
  t.bulk_value.assign(nl, 0.0);
  t.bulk_count.assign(nl, 0);
  for (int g = 0; g < groups_; ++g)
    for (int s = -1; s < strips_; ++s)
      for (std::size_t k = 0; k < nl; ++k) {
        const std::size_t at = index(g, s, int(k));
        if (s < 0) {
          t.bulk_value[k] += sum_[at];
          t.bulk_count[k] += count_[at];
        } else {
          t.value[std::size_t(s) * nl + k] += sum_[at];
          t.count[std::size_t(s) * nl + k] += count_[at];
        }
      }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < t.value.size(); ++i)
    t.value[i] = t.count[i] > 0 ? t.value[i] / double(t.count[i]) : nan;
  for (std::size_t k = 0; k < nl; ++k)
    t.bulk_value[k] = t.bulk_count[k] > 0 ? t.bulk_value[k] / double(t.bulk_count[k]) : nan;
  return t;
}

std::vector<double> MsdRecorder::group_curve(int group, int strip) const {
  std::vector<double> c(lag_time_.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::size_t at = index(group, strip, int(k));
    c[k] = count_[at] > 0 ? sum_[at] / double(count_[at]) : std::numeric_limits<double>::quiet_NaN();
  }
  return c;
}

}  // namespace nlgran::dem

#include "dem/strip_profiles.h"

#include <algorithm>
#include <cmath>

#include "core/statistics.h"

namespace nlgran::dem {

namespace {
/// Area of the disk (centre yc, radius a) below the line y = u.
double disk_area_below(double u, double yc, double a) {
  const double h = std::clamp(u - yc, -a, a);
  return h * std::sqrt(std::max(0.0, a * a - h * h)) + a * a * std::asin(h / a) +
         0.5 * units::pi * a * a;
}

/// Error bar of block values (0 with fewer than two blocks).
double block_error(const std::vector<double>& v) { return v.size() < 2 ? 0.0 : error_of_mean(v); }
}  // namespace

void StripProfiles::Sums::add(const Sums& o) {
  samples += o.samples;
  n += o.n, sy += o.sy, syy += o.syy, svx += o.svx, svxy += o.svxy, svxx += o.svxx;
  svy += o.svy, svyy += o.svyy, svyv += o.svyv;
  area += o.area;
  m += o.m, mvx += o.mvx, mvy += o.mvy, mvxvx += o.mvxvx, mvxvy += o.mvxvy, mvyvy += o.mvyvy;
  cxx += o.cxx, cxy += o.cxy, cyy += o.cyy;
}

StripProfiles::StripProfiles(int strips, int blocks, double length)
    : strips_(strips),
      blocks_(blocks),
      length_(length),
      sums_(std::size_t(strips) * blocks),
      transport_(std::size_t(strips) * blocks) {}

void StripProfiles::add_transport(int block, double t, const StripGrid& grid, const Grains& g, std::size_t counted) {
  const std::size_t n = std::min(counted, g.size());
  const bool first = prev_x_.empty();
  if (first) prev_x_.assign(n, 0.0), prev_y_.assign(n, 0.0);
  const double interval = t - prev_t_;
  if (!first && interval > 0) {
    std::vector<double> count(std::size_t(strips_), 0.0), sum(std::size_t(strips_), 0.0);
    const double height = grid.count * grid.width;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t id = g.id[i];  // flowing grains have ids below `counted` (walls come last)
      const double dy = g.y[i] - prev_y_[id];
      if (grid.periodic && std::fabs(dy) > 0.5 * height) continue;  // crossed the Lees-Edwards boundary
      double dx = g.x[i] - prev_x_[id];
      dx -= length_ * std::round(dx / length_);
      const int k = grid.index(prev_y_[id] + 0.5 * dy);
      if (k < 0) continue;
      count[std::size_t(k)] += 1, sum[std::size_t(k)] += dx;
    }
    for (int k = 0; k < strips_; ++k)
      if (count[std::size_t(k)] > 0) {
        Transport& tr = transport_at(block, k);
        tr.intervals += 1;
        tr.v += sum[std::size_t(k)] / count[std::size_t(k)] / interval;
      }
  }
  for (std::size_t i = 0; i < n; ++i) prev_x_[g.id[i]] = g.x[i], prev_y_[g.id[i]] = g.y[i];
  prev_t_ = t;
}

void StripProfiles::add_sample(int block, double t, const StripGrid& grid, const Grains& g,
                               const std::vector<ContactRecord>& contacts, std::size_t counted) {
  block = std::clamp(block, 0, blocks_ - 1);
  add_transport(block, t, grid, g, counted);
  const double w = grid.width;
  const int n = grid.count;
  for (int k = 0; k < n; ++k) at(block, k).samples += length_ * w;  // area-time of the strip
  mean_width_sum_ += w;
  mean_width_samples_ += 1;

  for (std::size_t i = 0; i < std::min(counted, g.size()); ++i) {
    const double yi = g.y[i], a = g.radius[i];
    const int k = grid.index(yi);
    if (k >= 0) {
      Sums& s = at(block, k);
      const double vx = g.vx[i], vy = g.vy[i], m = g.mass[i];
      s.n += 1, s.sy += yi, s.syy += yi * yi;
      s.svx += vx, s.svxy += vx * yi, s.svxx += vx * vx;
      s.svy += vy, s.svyv += vy * yi, s.svyy += vy * vy;
      s.m += m, s.mvx += m * vx, s.mvy += m * vy;
      s.mvxvx += m * vx * vx, s.mvxvy += m * vx * vy, s.mvyvy += m * vy * vy;
    }
    // area pieces: the disk's area below each strip line it crosses, differenced (a disk inside
    // one strip adds pi a^2 there; the pieces of a disk add up to pi a^2)
    const int k_lo = grid.raw_index(yi - a), k_hi = grid.raw_index(yi + a);
    double below = 0;  // the disk's area below strip kk
    for (int kk = k_lo; kk <= k_hi; ++kk) {
      const double up_to = kk < k_hi ? disk_area_below(grid.y0 + (kk + 1) * w, yi, a) : units::pi * a * a;
      const int kw = grid.fold(kk);
      if (kw >= 0) at(block, kw).area += up_to - below;
      below = up_to;
    }
  }

  for (const ContactRecord& c : contacts) {
    const double y_i = g.y[c.i];
    const double y_j = y_i - c.ly;  // image of j as seen from i
    const double lo = std::min(y_i, y_j), hi = std::max(y_i, y_j);
    const double cxx = c.fx * c.lx, cxy = c.fx * c.ly, cyy = c.fy * c.ly;
    const int k_lo = grid.raw_index(lo), k_hi = grid.raw_index(hi);
    for (int kk = k_lo; kk <= k_hi; ++kk) {
      const int kw = grid.fold(kk);
      if (kw < 0) continue;
      double frac = 1.0;
      if (k_hi > k_lo) {
        const double s_lo = std::max(lo, grid.y0 + kk * w), s_hi = std::min(hi, grid.y0 + (kk + 1) * w);
        frac = std::max(0.0, s_hi - s_lo) / (hi - lo);
      }
      Sums& s = at(block, kw);
      s.cxx += frac * cxx, s.cxy += frac * cxy, s.cyy += frac * cyy;
    }
  }
}

StripProfiles::Kinetic StripProfiles::kinetic(const Sums& s) {
  Kinetic k;
  if (s.m > 0) {
    k.xx = s.mvxvx - s.mvx * s.mvx / s.m;
    k.xy = s.mvxvy - s.mvx * s.mvy / s.m;
    k.yy = s.mvyvy - s.mvy * s.mvy / s.m;
  }
  return k;
}

StripProfiles::Values StripProfiles::values(const Sums& s, const Kinetic* kinetic_override) {
  Values v{};
  v.count = s.n;
  if (s.samples <= 0) return v;
  v.phi = s.area / s.samples;
  const Kinetic k = kinetic_override ? *kinetic_override : kinetic(s);
  v.sxx = (s.cxx + k.xx) / s.samples;
  v.sxy = (s.cxy + k.xy) / s.samples;
  v.syy = (s.cyy + k.yy) / s.samples;
  if (s.n > 0) {
    v.vx = s.svx / s.n;
    const double var_y = s.syy - s.sy * s.sy / s.n;
    auto residual = [&](double sv, double svy, double svv) {
      double r = svv - sv * sv / s.n;
      if (var_y > 1e-12 * s.n) {
        const double cov = svy - sv * s.sy / s.n;
        r -= cov * cov / var_y;
      }
      return std::max(0.0, r / s.n);
    };
    const double rx = residual(s.svx, s.svxy, s.svxx), ry = residual(s.svy, s.svyv, s.svyy);
    v.dvx = std::sqrt(rx);
    v.dvy = std::sqrt(ry);
    v.dv = std::sqrt(rx + ry);
  }
  return v;
}

int StripProfiles::blocks_with_data() const {
  int used = 0;
  for (int b = 0; b < blocks_; ++b) used += at(b, 0).samples > 0;
  return used;
}

ProfileTable StripProfiles::profiles(const StripGrid& grid, std::optional<double> velocity_jump, int window) const {
  const int n = strips_;
  ProfileTable table;
  table.y.resize(std::size_t(n));
  const double w = mean_width_samples_ > 0 ? mean_width_sum_ / mean_width_samples_ : grid.width;
  for (int k = 0; k < n; ++k) table.y[std::size_t(k)] = grid.y0 + (k + 0.5) * w;

  // per block values, then pooled values
  std::vector<int> used;
  for (int b = 0; b < blocks_; ++b)
    if (at(b, 0).samples > 0) used.push_back(b);
  std::vector<std::vector<Values>> block_values(used.size(), std::vector<Values>(std::size_t(n)));
  std::vector<Values> pooled(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    Sums total;
    for (std::size_t u = 0; u < used.size(); ++u) {
      block_values[u][std::size_t(k)] = values(at(used[u], k));
      total.add(at(used[u], k));
    }
    pooled[std::size_t(k)] = values(total);
  }

  // transport velocity per block and pooled (equal weight per interval), and its counts
  std::vector<std::vector<double>> block_vt(used.size(), std::vector<double>(std::size_t(n), 0.0));
  std::vector<double> pooled_vt(std::size_t(n), 0.0), intervals(std::size_t(n), 0.0);
  for (int k = 0; k < n; ++k) {
    double v = 0;
    for (std::size_t u = 0; u < used.size(); ++u) {
      const Transport& tr = transport_at(used[u], k);
      block_vt[u][std::size_t(k)] = tr.intervals > 0 ? tr.v / tr.intervals : 0.0;
      v += tr.v, intervals[std::size_t(k)] += tr.intervals;
    }
    pooled_vt[std::size_t(k)] = intervals[std::size_t(k)] > 0 ? v / intervals[std::size_t(k)] : 0.0;
  }
  const StripGrid ring{grid.y0, w, n, true};  // the strips seen through the periodic boundary
  // least-squares slope of the transport velocity over strips k-window..k+window (fewer near an
  // open end; the end strip and its two neighbours at the end), each weighted by its intervals
  window = std::max(1, velocity_jump ? std::min(window, (n - 1) / 2) : window);
  auto rates_of = [&](const std::vector<double>& vt) {
    std::vector<double> rate(std::size_t(n), 0.0);
    for (int k = 0; k < n; ++k) {
      int lo = k - window, hi = k + window;
      if (!velocity_jump) {
        const int half = std::min({window, k, n - 1 - k});
        lo = half > 0 ? k - half : k == 0 ? 0 : std::max(0, n - 3);
        hi = half > 0 ? k + half : k == 0 ? std::min(2, n - 1) : n - 1;
      }
      double sw = 0, sy = 0, sv = 0, syy = 0, syv = 0;
      for (int kk = lo; kk <= hi; ++kk) {
        const int kw = velocity_jump ? ring.fold(kk) : kk;
        const double jump = !velocity_jump ? 0.0 : kk >= n ? *velocity_jump : kk < 0 ? -*velocity_jump : 0.0;
        const double wt = intervals[std::size_t(kw)], y = (kk - k) * w, v = vt[std::size_t(kw)] + jump;
        sw += wt, sy += wt * y, sv += wt * v, syy += wt * y * y, syv += wt * y * v;
      }
      const double spread = sw * syy - sy * sy;
      rate[std::size_t(k)] = spread > 0 ? (sw * syv - sy * sv) / spread : 0.0;
    }
    return rate;
  };
  std::vector<std::vector<double>> block_rate;
  for (const auto& vt : block_vt) block_rate.push_back(rates_of(vt));
  const std::vector<double> pooled_rate = rates_of(pooled_vt);

  auto values_of = [&](int u) -> const std::vector<Values>& { return u < 0 ? pooled : block_values[std::size_t(u)]; };
  auto vt_of = [&](int u) -> const std::vector<double>& { return u < 0 ? pooled_vt : block_vt[std::size_t(u)]; };
  auto rate_of = [&](int u) -> const std::vector<double>& { return u < 0 ? pooled_rate : block_rate[std::size_t(u)]; };

  using Getter = double (*)(const Values&);
  const std::vector<std::pair<std::string, Getter>> direct = {
      {"phi", [](const Values& v) { return v.phi; }},
      {"vx", [](const Values& v) { return v.vx; }},
      {"sigma_xx", [](const Values& v) { return v.sxx; }},
      {"sigma_xy", [](const Values& v) { return v.sxy; }},
      {"sigma_yy", [](const Values& v) { return v.syy; }},
      {"mu", [](const Values& v) { return v.syy > 0 ? std::fabs(v.sxy) / v.syy : 0.0; }},
      {"dv", [](const Values& v) { return v.dv; }},
      {"dvx", [](const Values& v) { return v.dvx; }},
      {"dvy", [](const Values& v) { return v.dvy; }},
  };
  // value_of(u, k): strip k of block u, or of the pooled sums for u = -1
  auto fill = [&](const std::string& name, auto value_of) {
    ProfileColumn col;
    for (int k = 0; k < n; ++k) {
      std::vector<double> bv;
      for (std::size_t u = 0; u < used.size(); ++u) bv.push_back(value_of(int(u), k));
      col.value.push_back(value_of(-1, k));
      col.err.push_back(block_error(bv));
      col.count.push_back(std::int64_t(pooled[std::size_t(k)].count));
    }
    table.columns[name] = std::move(col);
  };
  for (const auto& [name, get] : direct)
    fill(name, [&, get = get](int u, int k) { return get(values_of(u)[std::size_t(k)]); });
  fill("vx_transport", [&](int u, int k) { return vt_of(u)[std::size_t(k)]; });
  fill("shear_rate", [&](int u, int k) { return rate_of(u)[std::size_t(k)]; });
  fill("inertial_number", [&](int u, int k) {
    const double p = values_of(u)[std::size_t(k)].syy;
    return p > 0 ? std::fabs(rate_of(u)[std::size_t(k)]) / std::sqrt(p) : 0.0;
  });
  return table;
}

std::map<std::string, ScalarWithError> StripProfiles::bulk() const {
  std::vector<int> used;
  for (int b = 0; b < blocks_; ++b)
    if (at(b, 0).samples > 0) used.push_back(b);
  // whole cell: sums over strips, with the kinetic stress of each strip's own fluctuations
  struct Whole {
    Sums sums;
    Kinetic kin;
  };
  auto add_strip = [](Whole& w, const Sums& s) {
    w.sums.add(s);
    const Kinetic k = kinetic(s);
    w.kin.xx += k.xx, w.kin.xy += k.xy, w.kin.yy += k.yy;
  };
  struct Bulk {
    double mu, inertial_number, phi, dv, sxx, sxy, syy, shear_rate;
  };
  auto bulk_of = [&](const Whole& w) {
    const Sums& s = w.sums;
    Values v = values(s, &w.kin);  // the velocity regression is over all grains
    Bulk r{};
    r.phi = v.phi, r.sxx = v.sxx, r.sxy = v.sxy, r.syy = v.syy, r.dv = v.dv;
    r.mu = v.syy > 0 ? std::fabs(v.sxy) / v.syy : 0.0;
    const double var_y = s.syy - s.sy * s.sy / s.n;
    r.shear_rate = var_y > 0 ? (s.svxy - s.svx * s.sy / s.n) / var_y : 0.0;
    r.inertial_number = v.syy > 0 ? std::fabs(r.shear_rate) / std::sqrt(v.syy) : 0.0;
    return r;
  };
  Whole total;
  std::vector<Bulk> per_block;
  for (int b : used) {
    Whole w;
    for (int k = 0; k < strips_; ++k) add_strip(w, at(b, k));
    per_block.push_back(bulk_of(w));
  }
  for (int k = 0; k < strips_; ++k) {  // pooled: each strip over all blocks, as the profiles
    Sums strip;
    for (int b : used) strip.add(at(b, k));
    add_strip(total, strip);
  }
  const Bulk pooled = bulk_of(total);
  std::map<std::string, ScalarWithError> out;
  auto put = [&](const std::string& name, double Bulk::*field) {
    std::vector<double> bv;
    for (const auto& b : per_block) bv.push_back(b.*field);
    out[name] = {pooled.*field, block_error(bv)};
  };
  put("mu", &Bulk::mu);
  put("inertial_number", &Bulk::inertial_number);
  put("phi", &Bulk::phi);
  put("dv", &Bulk::dv);
  put("sigma_xx", &Bulk::sxx);
  put("sigma_xy", &Bulk::sxy);
  put("sigma_yy", &Bulk::syy);
  put("shear_rate", &Bulk::shear_rate);
  return out;
}

}  // namespace nlgran::dem

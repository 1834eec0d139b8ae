#include "dem/walled_channel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/error.h"
#include "dem/packing.h"
#include "dem/rough_wall.h"

namespace nlgran::dem {

namespace {
constexpr double kWallGap = 0.05;  // d, between the loose packing and the wall grains' tops
}

WalledChannel::WalledChannel(const Scene& scene, bool bottom_pressure_controlled, UniformBodyForce compaction_force)
    : scene_(scene), bottom_pressure_controlled_(bottom_pressure_controlled), compaction_force_(compaction_force) {}

void WalledChannel::build(EngineType& e, std::mt19937_64& rng, const std::function<bool()>& stop) {
  const double L = scene_.box.length, H = scene_.box.height;
  const double p = scene_.grains.polydispersity;
  wall_radius_max_ = 1 + p;
  PackingRequest req;
  req.length = L;
  req.height = H;
  req.y_min = wall_radius_max_ + kWallGap;
  req.periodic_y = false;
  req.packing_fraction = scene_.box.packing_fraction;
  req.polydispersity = p;
  req.stop = stop;
  Grains flow;
  generate_loose_packing(req, rng, flow);
  flowing_ = flow.size();
  const auto bottom = rough_wall(L, p, rng);
  const auto top = rough_wall(L, p, rng);
  Grains& g = e.grains;
  g.resize(flowing_ + bottom.size() + top.size());
  for (std::size_t i = 0; i < flowing_; ++i) {
    g.x[i] = flow.x[i], g.y[i] = flow.y[i];
    g.set_diameter(i, 2 * flow.radius[i]);
  }
  bottom_ = Wall{flowing_, bottom.size(), 0.0};
  top_ = Wall{flowing_ + bottom.size(), top.size(), req.y_min + H + kWallGap + wall_radius_max_};
  for (const auto* w : {&bottom_, &top_}) {
    const auto& row = w == &bottom_ ? bottom : top;
    for (std::size_t k = 0; k < w->count; ++k) {
      const std::size_t i = w->first + k;
      g.x[i] = row[k].x, g.y[i] = w->line;
      g.set_diameter(i, row[k].diameter);
      g.inv_mass[i] = 0, g.inv_inertia[i] = 0;  // rigid: moved by this geometry, not by the kicks
    }
  }
  for (Wall* w : {&bottom_, &top_})
    for (std::size_t k = 0; k < w->count; ++k) w->mass += g.mass[w->first + k];
  top_.pressure_controlled = true;
  top_.external_force = -L;  // P_w = 1
  bottom_.pressure_controlled = bottom_pressure_controlled_;
  bottom_.external_force = L;
  e.mobile_count = flowing_;
  e.box = PeriodicXBox{L, H, 0.0};
  e.body_force = compaction_force_;
}

void WalledChannel::adopt(EngineType& e, const Configuration& c) {
  const std::size_t nf = c.count(Configuration::flowing), nb = c.count(Configuration::bottom_wall),
                    nt = c.count(Configuration::top_wall);
  if (nf == 0 || nb == 0 || nt == 0)
    throw InputError(c.source + ": a walled flow needs flowing grains, bottom-wall grains and top-wall grains (" +
                     std::to_string(nf) + ", " + std::to_string(nb) + ", " + std::to_string(nt) + " here)");
  set_grains(c, e.grains);
  Grains& g = e.grains;
  flowing_ = nf;
  bottom_ = Wall{nf, nb, c.y[nf]};
  top_ = Wall{nf + nb, nt, c.y[nf + nb]};
  wall_radius_max_ = 0;
  for (Wall* w : {&bottom_, &top_}) {
    w->vx = c.vx[w->first], w->vy = c.vy[w->first];
    for (std::size_t i = w->first; i < w->first + w->count; ++i) {
      if (std::fabs(c.y[i] - w->line) > 1e-6 || std::fabs(c.vx[i] - w->vx) > 1e-6 || std::fabs(c.vy[i] - w->vy) > 1e-6)
        throw InputError(c.source + ": grain " + std::to_string(i + 1) + ": a wall's grains must share one line and one velocity");
      w->mass += g.mass[i];
      wall_radius_max_ = std::max(wall_radius_max_, g.radius[i]);
    }
  }
  if (!(top_.line > bottom_.line)) throw InputError(c.source + ": the top wall is not above the bottom wall");
  for (std::size_t i = 0; i < nf; ++i)
    if (!(g.y[i] > bottom_.line && g.y[i] < top_.line))
      throw InputError(c.source + ": grain " + std::to_string(i + 1) + " is not between the walls");
  top_.pressure_controlled = true;
  top_.external_force = -scene_.box.length;  // P_w = 1
  bottom_.pressure_controlled = bottom_pressure_controlled_;
  bottom_.external_force = scene_.box.length;
  e.mobile_count = flowing_;
  e.box = PeriodicXBox{scene_.box.length, separation(), 0.0};
  e.body_force = compaction_force_;
}

void WalledChannel::half_kick_walls(double dt) {
  const double half = 0.5 * dt;
  for (Wall* w : {&bottom_, &top_})
    if (w->pressure_controlled) w->vy += half * (w->fy + w->external_force) / w->mass;
}

void WalledChannel::set_wall_velocities(EngineType& e) const {
  Grains& g = e.grains;
  for (const Wall* w : {&bottom_, &top_})
    for (std::size_t i = w->first; i < w->first + w->count; ++i) g.vx[i] = w->vx, g.vy[i] = w->vy, g.omega[i] = 0;
}

void WalledChannel::sum_wall_forces(const EngineType& e) {
  const Grains& g = e.grains;
  for (Wall* w : {&bottom_, &top_}) {
    w->fx = w->fy = 0;
    for (std::size_t i = w->first; i < w->first + w->count; ++i) w->fx += g.fx[i], w->fy += g.fy[i];
    w->line = g.y[w->first];
  }
}

void WalledChannel::check_guards(const EngineType& e, const GuardContext& at) const {
  if (!std::isfinite(top_.line) || !std::isfinite(bottom_.line)) at.fail("a wall position became NaN or inf");
  if (separation() < 2 * wall_radius_max_ + 0.5) {
    std::ostringstream o;
    o << "the walls met (separation " << separation() << " d)";
    at.fail(o.str());
  }
  if (at.step % 64 != 0) return;
  const Grains& g = e.grains;
  for (std::size_t i = 0; i < flowing_; ++i)
    if (!(g.y[i] > bottom_.line - 0.5) || !(g.y[i] < top_.line + 0.5)) {
      std::ostringstream o;
      o << "grain " << g.id[i] << " left the flow through the " << (g.y[i] > top_.line ? "top" : "bottom")
        << " wall (y = " << g.y[i] << ", walls at " << bottom_.line << " and " << top_.line << ")";
      at.fail(o.str());
    }
}

void WalledChannel::start_wall_drive(EngineType& e, std::optional<double> top_velocity, UniformBodyForce body_force,
                                     bool start_profile) {
  if (top_velocity) {
    const double v_w = *top_velocity, h = separation();
    top_.vx = v_w;
    Grains& g = e.grains;
    if (start_profile)
      for (std::size_t i = 0; i < flowing_; ++i) g.vx[i] += v_w * (g.y[i] - bottom_.line) / h;
    e.box.height = h;
    e.box.shear_velocity = v_w;  // the list criterion measures against the mean shear
  }
  e.body_force = body_force;
  set_wall_velocities(e);
}

void WalledChannel::msd_frame_from(const EngineType& e, double origin, double scale, int strips,
                                   std::vector<double>& y_by_id, std::vector<int>& strip_by_id) const {
  const Grains& g = e.grains;
  const StripGrid grid = sample_grid(e, strips);
  for (std::size_t i = 0; i < flowing_; ++i) {
    y_by_id[g.id[i]] = (g.y[i] - origin) * scale;
    strip_by_id[g.id[i]] = grid.index(g.y[i]);
  }
}

void WalledChannel::add_series(const EngineType& e, Series& series) const {
  const double L = scene_.box.length;
  series["top_wall_y"].push_back(top_.line);
  series["bottom_wall_y"].push_back(bottom_.line);
  series["separation"].push_back(separation());
  series["top_wall_normal_stress"].push_back(top_.fy / L);
  series["top_wall_stress_ratio"].push_back(top_.fy != 0 ? std::fabs(top_.fx / top_.fy) : 0.0);
  series["bottom_wall_normal_stress"].push_back(-bottom_.fy / L);
  series["bottom_wall_stress_ratio"].push_back(bottom_.fy != 0 ? std::fabs(bottom_.fx / bottom_.fy) : 0.0);
  series["kinetic_energy"].push_back(e.kinetic_energy());
  series["contacts_per_grain"].push_back(2.0 * double(e.contacts) / double(flowing_));
  double vx = 0;
  for (std::size_t i = 0; i < flowing_; ++i) vx += e.grains.vx[i];
  series["mean_vx"].push_back(vx / double(flowing_));
}

MeasurementEnd WalledChannel::measurement_end(double mean_separation, int strips) const {
  return bounded_measurement_end(scene_.measure.bin_width, mean_separation, strips);
}

void WalledChannel::check_state(const EngineType& e, const Scene&) const {
  const std::size_t n = e.grains.size();
  require_state(flowing_ > 0 && flowing_ == e.mobile_count && bottom_.first == flowing_ &&
                    top_.first == bottom_.first + bottom_.count && top_.first + top_.count == n,
                "its walls do not match the grains");
}

}  // namespace nlgran::dem

// The inclined plane (IP): a layer of grains on a rough, fixed base (rough_wall.h), periodic in
// x, with a free surface, under gravity at drive.angle = theta from the horizontal.
// Units of this geometry: d = rho = 1 and g = 1 (pressure unit rho g d, time sqrt(d/g));
// grains.stiffness is k_n / (rho g d). box.height is the layer's thickness: the flowing grains
// are the packing_fraction L H / (mean disk area) of a loose packing placed on the base (in a box
// of L x max(H, 12 d) at the fraction that gives that count).
// Body force: (0, -cos theta) in the compaction, (sin theta, -cos theta) from the start of the
// drive; with drive.start_angle, the first drive.start_time of the drive is at that angle instead
// (a layer flowing at a steep angle, then set to theta: the protocol of a stopping-height test). The compaction ends when the base has carried the layer's weight M cos theta within 2%
// for 10 time units (at least 20, at most 400). y is measured from the base's line of centres.
// The free surface h (the extent of this geometry, for the MSD's breathing frame and the wall
// margins of the diffusive fits) is 2 <y> - b from the grains' mean height <y> and the top of
// the base b = max wall radius: the surface of a uniform layer on the base's grains.
// Guards: a grain through the base; a grain thrown more than 4 H + 20 d above the base.
// Tests: tests/test_inclined_plane.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/units.h"
#include "dem/configuration.h"
#include "dem/driver.h"
#include "dem/engine.h"
#include "dem/packing.h"
#include "dem/periodic_x_box.h"
#include "dem/rough_wall.h"
#include "dem/uniform_body_force.h"

namespace nlgran::dem {

namespace {

class InclinedPlaneGeometry {
 public:
  using EngineType = Engine<PeriodicXBox, UniformBodyForce>;
  static constexpr const char* kTag = "inclined_plane";
  static constexpr int kMinCompactionWindows = 20;
  static constexpr const char* kCompactionStress = "the base's load against the layer's weight";
  static constexpr const char* kSteadiness[] = {"surface", "base_stress_ratio", "kinetic_energy", "mean_vx"};

  explicit InclinedPlaneGeometry(const Scene& scene)
      : scene_(scene), sin_(std::sin(radians(scene.drive.angle))), cos_(std::cos(radians(scene.drive.angle))) {
    if (scene.geometry != Geometry::inclined_plane)
      throw InputError(scene.source_path + ": the inclined-plane driver needs geometry = \"inclined_plane\"");
  }

  void build(EngineType& e, std::mt19937_64& rng, const std::function<bool()>& stop) {
    const double L = scene_.box.length, p = scene_.grains.polydispersity;
    base_top_ = 1 + p;
    // the grains of packing_fraction L H, placed loosely in a box at least 12 d high (a thin
    // layer's box is too small to pack at the fraction itself); gravity settles them
    PackingRequest req;
    req.length = L;
    req.height = std::max(scene_.box.height, 12.0);
    req.y_min = base_top_ + kGap;
    req.periodic_y = false;
    req.packing_fraction = scene_.box.packing_fraction * scene_.box.height / req.height;
    req.polydispersity = p;
    req.stop = stop;
    Grains flow;
    generate_loose_packing(req, rng, flow);
    flowing_ = flow.size();
    const auto base = rough_wall(L, p, rng);
    Grains& g = e.grains;
    g.resize(flowing_ + base.size());
    weight_ = 0;
    for (std::size_t i = 0; i < flowing_; ++i) {
      g.x[i] = flow.x[i], g.y[i] = flow.y[i];
      g.set_diameter(i, 2 * flow.radius[i]);
      weight_ += g.mass[i] * cos_;
    }
    for (std::size_t k = 0; k < base.size(); ++k) {
      const std::size_t i = flowing_ + k;
      g.x[i] = base[k].x, g.y[i] = 0.0;
      g.set_diameter(i, base[k].diameter);
      g.inv_mass[i] = 0, g.inv_inertia[i] = 0, g.vx[i] = g.vy[i] = g.omega[i] = 0;  // fixed
    }
    e.mobile_count = flowing_;
    e.box = PeriodicXBox{L, scene_.box.height, 0.0};
    e.body_force = UniformBodyForce{0.0, -cos_};
  }
  /// The layer and its base from a configuration: flowing grains, then the base (kind 1) on y = 0.
  void adopt(EngineType& e, const Configuration& c) {
    const std::size_t nf = c.count(Configuration::flowing), nb = c.count(Configuration::bottom_wall);
    if (nf == 0 || nb == 0 || nf + nb != c.size())
      throw InputError(c.source + ": an inclined plane needs flowing grains and base grains (kinds 0 and 1) only");
    set_grains(c, e.grains);
    Grains& g = e.grains;
    flowing_ = nf;
    base_top_ = 0;
    weight_ = 0;
    for (std::size_t i = 0; i < nf; ++i) weight_ += g.mass[i] * cos_;
    for (std::size_t i = nf; i < c.size(); ++i) {
      if (std::fabs(c.y[i]) > 1e-6 || c.vx[i] != 0 || c.vy[i] != 0)
        throw InputError(c.source + ": grain " + std::to_string(i + 1) + ": the base's grains must rest on y = 0");
      base_top_ = std::max(base_top_, g.radius[i]);
      g.vx[i] = g.vy[i] = 0;
    }
    e.mobile_count = flowing_;
    e.box = PeriodicXBox{scene_.box.length, scene_.box.height, 0.0};
    e.body_force = UniformBodyForce{0.0, -cos_};
  }
  void observed(EngineType& e, double) { sum_base_force(e); }
  void initialised(EngineType& e) { sum_base_force(e); }

  double control_stress(const EngineType&) const { return -base_fy_ / weight_; }
  void start_drive(EngineType& e, bool) {
    start_steps_ = scene_.drive.start_angle > 0 ? std::llround(scene_.drive.start_time / e.dt) : 0;
    const double start = radians(scene_.drive.start_angle);
    e.body_force = start_steps_ > 0 ? UniformBodyForce{std::sin(start), -std::cos(start)} : UniformBodyForce{sin_, -cos_};
  }
  double before_step(EngineType& e) {
    // start_steps_ is 0 until the drive starts
    if (start_steps_ > 0 && ++drive_steps_ == start_steps_) e.body_force = UniformBodyForce{sin_, -cos_};
    return 1.0;
  }
  void after_step(EngineType& e) { sum_base_force(e); }

  void check_guards(const EngineType& e, const GuardContext& at) const {
    if (at.step % 64 != 0) return;
    const Grains& g = e.grains;
    const double ceiling = 4 * scene_.box.height + 20;
    for (std::size_t i = 0; i < flowing_; ++i)
      if (!(g.y[i] > -0.5) || !(g.y[i] < ceiling)) {
        std::ostringstream o;
        o << "grain " << g.id[i] << (g.y[i] < ceiling ? " went through the base" : " was thrown off the layer")
          << " (y = " << g.y[i] << "; the layer is about " << scene_.box.height << " d thick)";
        at.fail(o.str());
      }
  }

  std::size_t measured(const EngineType&) const { return flowing_; }
  double extent(const EngineType& e) const {
    double sum = 0;
    for (std::size_t i = 0; i < flowing_; ++i) sum += e.grains.y[i];
    return 2 * sum / double(flowing_) - base_top_;
  }
  /// Strips from the base to 2 d above the highest grain at the measurement start.
  int strips(const EngineType& e) const {
    double top = 0;
    for (std::size_t i = 0; i < flowing_; ++i) top = std::max(top, e.grains.y[i]);
    return std::max(1, int(std::ceil((top + 2) / scene_.measure.bin_width)));
  }
  StripGrid sample_grid(const EngineType&, int strips) const { return {0.0, scene_.measure.bin_width, strips, false}; }
  double sample_origin(const EngineType&) const { return 0.0; }

  void msd_frame(const EngineType& e, double scale, int strips, std::vector<double>& y_by_id,
                 std::vector<int>& strip_by_id) const {
    const Grains& g = e.grains;
    const StripGrid grid = sample_grid(e, strips);
    for (std::size_t i = 0; i < flowing_; ++i) {
      y_by_id[g.id[i]] = g.y[i] * scale;
      strip_by_id[g.id[i]] = grid.index(g.y[i]);
    }
  }

  void add_series(const EngineType& e, Series& series) const {
    const double L = scene_.box.length;
    series["surface"].push_back(extent(e));
    series["base_normal_stress"].push_back(-base_fy_ / L);
    series["base_stress_ratio"].push_back(base_fy_ != 0 ? std::fabs(base_fx_ / base_fy_) : 0.0);
    series["kinetic_energy"].push_back(e.kinetic_energy());
    series["contacts_per_grain"].push_back(2.0 * double(e.contacts) / double(flowing_));
    double vx = 0;
    for (std::size_t i = 0; i < flowing_; ++i) vx += e.grains.vx[i];
    series["mean_vx"].push_back(vx / double(flowing_));
  }

  MeasurementEnd measurement_end(double mean_surface, int strips) const {
    return bounded_measurement_end(scene_.measure.bin_width, mean_surface, strips);
  }

  template <class A>
  void state(A& a) {
    a.tag("inclined_plane_geometry");
    a.io(flowing_), a.io(base_top_), a.io(weight_), a.io(base_fx_), a.io(base_fy_);
    a.io(start_steps_), a.io(drive_steps_);
  }
  void check_state(const EngineType& e, const Scene&) const {
    require_state(flowing_ > 0 && flowing_ == e.mobile_count && flowing_ < e.grains.size(),
                  "its base does not match the grains");
    require_state(weight_ > 0 && std::isfinite(weight_), "its layer weight is out of range");
  }

 private:
  void sum_base_force(const EngineType& e) {
    const Grains& g = e.grains;
    base_fx_ = base_fy_ = 0;
    for (std::size_t i = flowing_; i < g.size(); ++i) base_fx_ += g.fx[i], base_fy_ += g.fy[i];
  }

  static double radians(double degrees) { return degrees * units::pi / 180; }

  static constexpr double kGap = 0.05;  // d, between the loose packing and the base grains' tops
  Scene scene_;
  double sin_, cos_;
  std::size_t flowing_ = 0;
  double base_top_ = 1;  ///< top of the base's largest grains above its line of centres
  double weight_ = 1;    ///< M g cos theta of the flowing grains (g = 1)
  double base_fx_ = 0, base_fy_ = 0;  ///< force of the grains on the base, last force pass
  std::int64_t start_steps_ = 0, drive_steps_ = 0;  ///< steps at drive.start_angle; steps driven
};

}  // namespace

std::unique_ptr<Simulation> make_inclined_plane(const Scene& scene, int threads) {
  return std::make_unique<Driver<InclinedPlaneGeometry>>(scene, threads);
}

}  // namespace nlgran::dem

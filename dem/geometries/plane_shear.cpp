// Bi-periodic plane shear (PS): Lees-Edwards boundaries at shear rate = I (t_i = 1), the cell
// height under normal-stress control so that <sigma_yy> = P_w = 1. Tests: tests/test_plane_shear.cpp.
//
// Pressure control (affine): dH/dt = H (sigma_yy - P_w) / (E tau_p), sigma_yy the instantaneous
// contact + kinetic stress, E = stiffness; positions rescaled with H. It has no steady bias: H is
// bounded, so the time average of sigma_yy - P_w vanishes. tau_p = 1 t_i in shear, 0.02 t_i in the
// compaction; the relative change of H per step is capped at 1e-4.
// The packing fills box.packing_fraction of L x H (periodic in y); the shear starts with the
// affine velocity profile imposed. Profiles: strips of the cell height over the strip count,
// periodic; the MSD frame is y unwrapped over the periodic images in units of the cell height.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.h"
#include "dem/configuration.h"
#include "dem/driver.h"
#include "dem/engine.h"
#include "dem/lees_edwards.h"
#include "dem/packing.h"

namespace nlgran::dem {

namespace {

class PlaneShearGeometry {
 public:
  using EngineType = Engine<LeesEdwardsBox>;
  static constexpr const char* kTag = "plane_shear";
  static constexpr int kMinCompactionWindows = 0;
  static constexpr const char* kCompactionStress = "pressure";
  static constexpr const char* kSteadiness[] = {"height", "sigma_yy", "mu_contact", "kinetic_energy"};

  explicit PlaneShearGeometry(const Scene& scene) : scene_(scene), shear_rate_(scene.drive.inertial_number) {
    if (scene.geometry != Geometry::plane_shear)
      throw InputError(scene.source_path + ": the plane-shear driver needs geometry = \"plane_shear\"");
  }

  void build(EngineType& e, std::mt19937_64& rng, const std::function<bool()>& stop) {
    PackingRequest req;
    req.length = scene_.box.length;
    req.height = scene_.box.height;
    req.periodic_y = true;
    req.packing_fraction = scene_.box.packing_fraction;
    req.polydispersity = scene_.grains.polydispersity;
    req.stop = stop;
    generate_loose_packing(req, rng, e.grains);
    e.box = LeesEdwardsBox{scene_.box.length, scene_.box.height, 0.0, 0.0};
  }
  void adopt(EngineType& e, const Configuration& c) {
    if (c.count(Configuration::flowing) != c.size())
      throw InputError(c.source + ": plane shear has no walls, but the configuration has wall grains");
    if (!(c.height > 0) || !std::isfinite(c.height)) throw InputError(c.source + ": no cell height (the box's y extent)");
    set_grains(c, e.grains);
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c.y[i] < 0 || c.y[i] >= c.height)
        throw InputError(c.source + ": grain " + std::to_string(i + 1) + " is outside the cell [0, H) in y");
    e.box = LeesEdwardsBox{c.length, c.height, 0.0, 0.0};
  }
  void observed(EngineType& e, double box_height) {
    e.box.height = box_height;
    e.box.shear_velocity = shearing_ ? shear_rate_ * box_height : 0.0;
  }
  void initialised(EngineType&) {}

  double control_stress(const EngineType& e) const { return normal_stress(e); }

  void start_drive(EngineType& e, bool start_profile) {
    auto& g = e.grains;
    const double centre = 0.5 * e.box.height;
    if (start_profile)
      for (std::size_t i = 0; i < g.size(); ++i) g.vx[i] += shear_rate_ * (g.y[i] - centre);
    e.box.shear_velocity = shear_rate_ * e.box.height;
    shearing_ = true;
  }

  double before_step(EngineType& e) {
    const double tau = shearing_ ? kShearPressureTime : kCompactionPressureTime;
    const double gain = 1.0 / (scene_.grains.stiffness * tau) + (shearing_ ? kStrainPressureGain * shear_rate_ : 0.0);
    const double strain_rate = (normal_stress(e) - 1.0) * gain;
    const double s = 1.0 + std::clamp(strain_rate * e.dt, -1e-4, 1e-4);
    e.box.height *= s;
    e.box.shear_velocity = shearing_ ? shear_rate_ * e.box.height : 0.0;
    return s;
  }
  void after_step(EngineType&) {}
  void check_guards(const EngineType& e, const GuardContext& at) const {
    if (!std::isfinite(e.box.height)) at.fail("the cell height became NaN or inf");
  }

  std::size_t measured(const EngineType& e) const { return e.grains.size(); }
  double extent(const EngineType& e) const { return e.box.height; }
  int strips(const EngineType&) const {
    return std::max(1, int(std::lround(scene_.box.height / scene_.measure.bin_width)));
  }
  StripGrid sample_grid(const EngineType& e, int strips) const {
    return {0.0, e.box.height / strips, strips, true};
  }
  double sample_origin(const EngineType&) const { return 0.0; }

  void msd_frame(const EngineType& e, double scale, int strips, std::vector<double>& y_by_id,
                 std::vector<int>& strip_by_id) const {
    const auto& g = e.grains;
    const double h = e.box.height;
    const StripGrid grid = sample_grid(e, strips);
    for (std::size_t i = 0; i < g.size(); ++i) {
      y_by_id[g.id[i]] = (g.y[i] + double(g.image_y[i]) * h) * scale;
      strip_by_id[g.id[i]] = grid.index(g.y[i]);
    }
  }

  void add_series(const EngineType& e, Series& series) const {
    const double area = e.box.length * e.box.height;
    const double syy = normal_stress(e);
    series["height"].push_back(e.box.height);
    series["sigma_yy"].push_back(syy);
    series["mu_contact"].push_back(std::fabs(e.contact_stress_xy / area) / syy);
    series["kinetic_energy"].push_back(e.kinetic_energy());
    series["contacts_per_grain"].push_back(2.0 * double(e.contacts) / double(e.grains.size()));
  }

  MeasurementEnd measurement_end(double mean_height, int strips) const {
    return {StripGrid{0.0, mean_height / strips, strips, true}, shear_rate_ * mean_height, true, {}};
  }

  template <class A>
  void state(A& a) {
    a.tag("plane_shear_geometry");
    a.io(shear_rate_), a.io(shearing_);
  }
  void check_state(const EngineType& e, const Scene&) const {
    require_state(e.mobile() == e.grains.size(), "a plane-shear state has immobile grains");
    require_state(e.box.height > 0 && std::isfinite(e.box.height), "its cell height is out of range");
  }

 private:
  /// Instantaneous sigma_yy (contact + kinetic) of the last step.
  static double normal_stress(const EngineType& e) {
    return (e.contact_stress_yy + e.kinetic_yy) / (e.box.length * e.box.height);
  }

  static constexpr double kShearPressureTime = 1.0;       // tau_p in shear, t_i
  // tau_p in the compaction, t_i. The loose packing's stress lags its height (grains rearrange
  // under the load): at 0.2 t_i the window stress came within 2% after 15 t_i (3.6k grains) and
  // 20 t_i (57.8k); at 0.02 t_i after 6 and 7 t_i, to the same height within 0.05%.
  static constexpr double kCompactionPressureTime = 0.02;
  // In shear the height also responds over a fixed strain: dlnH/dt gets (sigma_yy - 1) c I. The
  // pressure's sensitivity to density falls with I (d ln P / d ln phi ~ 320 at I = 0.01, ~25 at
  // I = 0.2), so with 1/(E tau_p) alone the height relaxed in ~3 t_i at I = 0.01 but ~40 t_i at
  // I = 0.2, and sigma_yy wandered by several % over 100 t_i there.
  static constexpr double kStrainPressureGain = 0.1;

  Scene scene_;
  double shear_rate_;
  bool shearing_ = false;
};

}  // namespace

std::unique_ptr<Simulation> make_plane_shear(const Scene& scene, int threads) {
  return std::make_unique<Driver<PlaneShearGeometry>>(scene, threads);
}

}  // namespace nlgran::dem

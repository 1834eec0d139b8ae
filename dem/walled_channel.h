#pragma once
// What the walled geometries share (dem/geometries/plane_shear_gravity.cpp, poiseuille.cpp): a
// flow periodic in x between two rough walls (rough_wall.h) of immobile grains moving as rigid
// bodies, and everything about them the one driver (driver.h) asks of a geometry except the
// drive. A pressure-controlled wall follows M y'' = F_y(grains on it) -+ P_w L (velocity Verlet
// with the grains), M the total mass of its grains. y = 0 is the bottom wall line at the start of
// the drive; profiles are in strips of bin_width above the bottom wall line (PF: the moving line).
// The packing fills packing_fraction of L x H above the bottom wall's grains, so H is the mean
// wall distance to within a grain or so; the top wall just above it.
// Guards (besides the driver's NaN/inf and overlap): a grain through a wall, the walls meeting.
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/scene.h"
#include "dem/configuration.h"
#include "dem/driver.h"
#include "dem/engine.h"
#include "dem/periodic_x_box.h"
#include "dem/uniform_body_force.h"

namespace nlgran::dem {

class WalledChannel {
 public:
  using EngineType = Engine<PeriodicXBox, UniformBodyForce>;
  static constexpr int kMinCompactionWindows = 20;
  static constexpr const char* kCompactionStress = "wall stress";
  static constexpr const char* kSteadiness[] = {"separation", "top_wall_stress_ratio", "kinetic_energy", "mean_vx"};

  struct Wall {
    std::size_t first = 0, count = 0;
    double line = 0;  ///< y of its grains' centres
    double vx = 0, vy = 0;
    double mass = 0;
    bool pressure_controlled = false;
    double external_force = 0;  ///< P_w L pushing on the flow: -L (top), +L (bottom)
    double fx = 0, fy = 0;      ///< contact force of the flowing grains, last force pass
  };

  /// `bottom_pressure_controlled`: the bottom wall also moves in y under P_w (PF);
  /// `compaction_force`: the body force on the grains during the compaction (PSG: gravity).
  WalledChannel(const Scene& scene, bool bottom_pressure_controlled, UniformBodyForce compaction_force);

  void build(EngineType& e, std::mt19937_64& rng, const std::function<bool()>& stop);
  /// Grains and walls from a configuration: flowing grains, bottom wall, top wall (kinds 0, 1, 2),
  /// each wall's grains on one line; the walls' velocities those of their grains.
  void adopt(EngineType& e, const Configuration& c);
  void observed(EngineType& e, double) { sum_wall_forces(e); }
  void initialised(EngineType& e) { sum_wall_forces(e); }
  double control_stress(const EngineType&) const { return top_.fy / scene_.box.length; }

  double before_step(EngineType& e) {
    half_kick_walls(e.dt);
    set_wall_velocities(e);
    return 1.0;
  }
  void after_step(EngineType& e) {
    sum_wall_forces(e);
    half_kick_walls(e.dt);
    set_wall_velocities(e);
  }
  void check_guards(const EngineType& e, const GuardContext& at) const;

  std::size_t measured(const EngineType&) const { return flowing_; }
  double extent(const EngineType&) const { return separation(); }
  int strips(const EngineType&) const {
    return std::max(1, int(std::lround(separation() / scene_.measure.bin_width)));
  }
  StripGrid sample_grid(const EngineType&, int strips) const {
    return {bottom_.line, scene_.measure.bin_width, strips, false};
  }
  double sample_origin(const EngineType&) const { return bottom_.line; }
  /// y_by_id: distances from `origin` (the frame's fixed point) times `scale`.
  void msd_frame_from(const EngineType& e, double origin, double scale, int strips, std::vector<double>& y_by_id,
                      std::vector<int>& strip_by_id) const;
  void add_series(const EngineType& e, Series& series) const;
  MeasurementEnd measurement_end(double mean_separation, int strips) const;

  template <class A>
  void state(A& a) {
    a.tag("walled_channel");
    a.io(bottom_), a.io(top_), a.io(flowing_), a.io(wall_radius_max_);
  }
  void check_state(const EngineType& e, const Scene&) const;

  double separation() const { return top_.line - bottom_.line; }
  const Wall& bottom() const { return bottom_; }
  const Wall& top() const { return top_; }

 protected:
  /// Start the drive: the top wall at `top_velocity` in x (PSG; none: the walls stay still in x),
  /// with the grains' affine profile imposed when `start_profile`, and `body_force` on the grains.
  void start_wall_drive(EngineType& e, std::optional<double> top_velocity, UniformBodyForce body_force,
                        bool start_profile);
  Scene scene_;

 private:
  void half_kick_walls(double dt);
  void set_wall_velocities(EngineType& e) const;
  void sum_wall_forces(const EngineType& e);

  bool bottom_pressure_controlled_;
  UniformBodyForce compaction_force_;
  Wall bottom_, top_;
  std::size_t flowing_ = 0;
  double wall_radius_max_ = 1;
};

}  // namespace nlgran::dem

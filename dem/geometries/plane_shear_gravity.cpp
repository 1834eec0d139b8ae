// Plane shear with gravity (PSG): between two rough walls (dem/walled_channel.h), the bottom wall
// fixed, the top wall moving at v_w = drive.wall_velocity in x and pressure-controlled in y,
// gravity -G (drive.gravity) on the flowing grains from the compaction on. The MSD frame's fixed
// point is the bottom wall. Tests: tests/test_walled_flow.cpp.
#include <memory>

#include "core/error.h"
#include "dem/walled_channel.h"

namespace nlgran::dem {

namespace {

class PlaneShearGravityGeometry : public WalledChannel {
 public:
  static constexpr const char* kTag = "plane_shear_gravity";

  explicit PlaneShearGravityGeometry(const Scene& scene)
      : WalledChannel(scene, false, UniformBodyForce{0.0, -scene.drive.gravity}) {
    if (scene.geometry != Geometry::plane_shear_gravity)
      throw InputError(scene.source_path + ": the PSG driver needs geometry = \"plane_shear_gravity\"");
  }

  void start_drive(EngineType& e, bool start_profile) {
    start_wall_drive(e, scene_.drive.wall_velocity, UniformBodyForce{0.0, -scene_.drive.gravity}, start_profile);
  }

  void msd_frame(const EngineType& e, double scale, int strips, std::vector<double>& y_by_id,
                 std::vector<int>& strip_by_id) const {
    msd_frame_from(e, bottom().line, scale, strips, y_by_id, strip_by_id);
  }
};

}  // namespace

std::unique_ptr<Simulation> make_plane_shear_gravity(const Scene& scene, int threads) {
  return std::make_unique<Driver<PlaneShearGravityGeometry>>(scene, threads);
}

}  // namespace nlgran::dem

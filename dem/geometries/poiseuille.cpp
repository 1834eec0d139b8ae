// Poiseuille flow (PF): between two rough walls (dem/walled_channel.h), both fixed in x and
// pressure-controlled in y; from the start of the drive a body force +G (drive.gravity) in x on
// the flowing grains (none in the compaction). The MSD frame's fixed point is the flowing grains'
// centre of mass (which momentum balance keeps nearly still), so the walls' jitter does not enter.
// Tests: tests/test_walled_flow.cpp.
#include <memory>

#include "core/error.h"
#include "dem/walled_channel.h"

namespace nlgran::dem {

namespace {

class PoiseuilleGeometry : public WalledChannel {
 public:
  static constexpr const char* kTag = "poiseuille";

  explicit PoiseuilleGeometry(const Scene& scene) : WalledChannel(scene, true, UniformBodyForce{}) {
    if (scene.geometry != Geometry::poiseuille)
      throw InputError(scene.source_path + ": the PF driver needs geometry = \"poiseuille\"");
  }

  void start_drive(EngineType& e, bool) { start_wall_drive(e, std::nullopt, UniformBodyForce{scene_.drive.gravity, 0.0}, false); }

  void msd_frame(const EngineType& e, double scale, int strips, std::vector<double>& y_by_id,
                 std::vector<int>& strip_by_id) const {
    const std::size_t n = measured(e);
    double centre = 0;
    for (std::size_t i = 0; i < n; ++i) centre += e.grains.y[i];
    centre /= double(n);
    msd_frame_from(e, centre, scale, strips, y_by_id, strip_by_id);
  }
};

}  // namespace

std::unique_ptr<Simulation> make_poiseuille(const Scene& scene, int threads) {
  return std::make_unique<Driver<PoiseuilleGeometry>>(scene, threads);
}

}  // namespace nlgran::dem

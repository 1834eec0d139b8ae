#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/run_file.h"

TEST_CASE("a run file reads back what was written", "[run-file]") {
  nlgran::Scene scene;
  scene.name = "roundtrip";
  scene.source_text = "geometry = \"plane_shear\"\n";
  nlgran::RunData d;
  d.profiles.y = {0.5, 1.5};
  d.profiles.columns["mu"] = {{0.3, 0.31}, {0.01, 0.02}, {10, 12}};
  d.bulk["mu"] = {0.305, 0.004};
  d.msd.t = {0.1, 1.0};
  d.msd.strips = 2;
  d.msd.value = {1, 2, 3, 4};
  d.msd.count = {5, 6, 7, 8};
  d.msd.bulk_value = {2, 3};
  d.msd.bulk_count = {11, 13};
  d.series["t"] = {1, 2, 3};
  d.stats.steps = 100;
  d.stats.threads = 2;
  const std::string path = "test_roundtrip.h5";
  nlgran::write_run_file(path, scene, d);
  const auto r = nlgran::read_run_file(path);
  CHECK(r.geometry == "plane_shear");
  CHECK(r.scene_text == scene.source_text);
  CHECK(r.data.profiles.columns.at("mu").value == std::vector<double>{0.3, 0.31});
  CHECK(r.data.profiles.columns.at("mu").count == std::vector<std::int64_t>{10, 12});
  CHECK(r.data.bulk.at("mu").err == 0.004);
  CHECK(r.data.msd.strips == 2);
  CHECK(r.data.stats.steps == 100);
  std::remove(path.c_str());
}

TEST_CASE("a file that is not a run file gives one clear error", "[run-file]") {
  {
    std::ofstream f("not_hdf5.h5");
    f << "hello";
  }
  try {
    nlgran::read_run_file("not_hdf5.h5");
    FAIL("no error");
  } catch (const nlgran::InputError& e) {
    CHECK(std::string(e.what()).find("not_hdf5.h5: not an HDF5 file") != std::string::npos);
  }
  std::remove("not_hdf5.h5");
}

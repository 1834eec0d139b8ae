// Scene validation: every kind of bad input is refused with one line naming file, key and line.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "core/scene.h"

using nlgran::InputError;
using nlgran::parse_scene;

namespace {
const char* kGood = R"(geometry = "plane_shear"
seed = 4
[grains]
friction = 0.4
stiffness = 2500
[box]
height = 20.0
length = 30.0
[drive]
inertial_number = 0.02
[run]
duration = 10.0
)";

std::string refusal(const std::string& text) {
  try {
    parse_scene(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a valid scene is read with its values and defaults", "[scene]") {
  const auto s = parse_scene(kGood, "dir/good.toml");
  CHECK(s.geometry == nlgran::Geometry::plane_shear);
  CHECK(s.seed == 4);
  CHECK(s.grains.friction == 0.4);
  CHECK(s.grains.stiffness == 2500.0);  // integer accepted for a real key
  CHECK(s.grains.restitution == 0.5);   // default
  CHECK(s.box.length == 30.0);
  CHECK(s.drive.inertial_number == 0.02);
  CHECK(s.name == "good");              // from the file name
}

TEST_CASE("each kind of bad scene is refused naming file key and line", "[scene]") {
  std::string text = kGood;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  SECTION("misspelt key, with a suggestion") {
    const auto m = refusal(replace("friction = 0.4", "fricton = 0.4"));
    CHECK(m.find("bad.toml:4") != std::string::npos);
    CHECK(m.find("'grains.fricton'") != std::string::npos);
    CHECK(m.find("did you mean 'friction'") != std::string::npos);
  }
  SECTION("unknown table") {
    CHECK(refusal(text + "[grain]\nfriction = 1\n").find("unknown table [grain]") != std::string::npos);
  }
  SECTION("wrong type") {
    const auto m = refusal(replace("friction = 0.4", "friction = \"high\""));
    CHECK(m.find("bad.toml:4") != std::string::npos);
    CHECK(m.find("must be a number") != std::string::npos);
  }
  SECTION("nan and inf") {
    CHECK(refusal(replace("friction = 0.4", "friction = nan")).find("not finite") != std::string::npos);
    CHECK(refusal(replace("height = 20.0", "height = inf")).find("not finite") != std::string::npos);
  }
  SECTION("out of range names the range") {
    const auto m = refusal(replace("friction = 0.4", "friction = -0.1"));
    CHECK(m.find("out of range [0, 10]") != std::string::npos);
  }
  SECTION("dt_fraction above 0.1 is refused") {
    const auto m = refusal(text + "dt_fraction = 0.11\n");
    CHECK(m.find("'run.dt_fraction'") != std::string::npos);
    CHECK(m.find("(0, 0.1]") != std::string::npos);
    CHECK(refusal(text + "dt_fraction = 0.1\n").empty());
  }
  SECTION("missing required key") {
    const auto m = refusal(replace("duration = 10.0\n", ""));
    CHECK(m.find("missing required key 'run.duration'") != std::string::npos);
    CHECK(refusal(replace("inertial_number = 0.02", "")).find("'drive.inertial_number'") != std::string::npos);
  }
  SECTION("duplicate key") {
    const auto m = refusal(replace("friction = 0.4", "friction = 0.4\nfriction = 0.3"));
    CHECK(m.find("bad.toml:5") != std::string::npos);
    CHECK(m.find("invalid TOML") != std::string::npos);
  }
  SECTION("key the geometry does not use") {
    const auto m = refusal(replace("inertial_number = 0.02", "inertial_number = 0.02\ngravity = 0.01"));
    CHECK(m.find("'drive.gravity' is not used by geometry 'plane_shear'") != std::string::npos);
    CHECK(m.find("bad.toml:11") != std::string::npos);
  }
  SECTION("broken TOML") {
    const auto m = refusal(replace("height = 20.0", "height = = 20"));
    CHECK(m.find("bad.toml:7") != std::string::npos);
    CHECK(m.find("invalid TOML") != std::string::npos);
  }
  SECTION("unknown geometry") {
    CHECK(refusal(replace("\"plane_shear\"", "\"couette\"")).find("is not one of") != std::string::npos);
  }
  SECTION("integer key given a real") {
    CHECK(refusal(text + "[measure]\nmsd_origins = 10.5\n").find("must be an integer") != std::string::npos);
  }
}

TEST_CASE("walled geometries have their own required keys", "[scene]") {
  const std::string psg = R"(geometry = "plane_shear_gravity"
[box]
height = 30
length = 40
[drive]
wall_velocity = 0.316
gravity = 0.019
[run]
duration = 100
)";
  const auto s = parse_scene(psg, "psg.toml");
  CHECK(s.drive.gravity == 0.019);
  std::string no_vw = psg;
  no_vw.replace(no_vw.find("wall_velocity = 0.316\n"), 22, "");
  CHECK(refusal(no_vw).find("'drive.wall_velocity'") != std::string::npos);
  std::string pf = psg;
  pf.replace(pf.find("plane_shear_gravity"), 19, "poiseuille");
  CHECK(refusal(pf).find("'drive.wall_velocity' is not used by geometry 'poiseuille'") != std::string::npos);
}

TEST_CASE("a command that needs only the model does not require the run table", "[scene]") {
  const std::string t = "geometry = \"poiseuille\"\n[box]\nheight = 40\n[drive]\ngravity = 0.036\n";
  CHECK_NOTHROW(parse_scene(t, "pf.toml", nlgran::SceneNeeds{false, true}));
  CHECK_THROWS_AS(parse_scene(t, "pf.toml", nlgran::SceneNeeds{true, false}), InputError);
}

#pragma once
// A scene: one flow to simulate and/or predict, read from a TOML file (docs/reference.md, "Scene
// reference"). All quantities are in the units of core/units.h (d = rho = P_w = 1).
#include <cstdint>
#include <string>
#include <vector>

namespace nlgran {

enum class Geometry { plane_shear, plane_shear_gravity, poiseuille, inclined_plane };

/// The scene key of a geometry ("plane_shear", ...), and its short name ("PS", "PSG", "PF").
std::string geometry_key(Geometry g);
std::string geometry_short_name(Geometry g);

struct GrainParams {
  std::string contact = "linear";  ///< contact law: linear | hertz (dem/contact_laws/)
  double polydispersity = 0.2;    ///< diameters uniform in [(1-p)d, (1+p)d]
  double friction = 0.5;          ///< Coulomb coefficient mu_g between grains
  double restitution = 0.5;       ///< normal restitution e of a binary collision (measured)
  double stiffness = 1000.0;      ///< k_n = E, in units of P_w (E / P_w)
  double tangential_ratio = 0.5;  ///< k_t / k_n
};

struct BoxParams {
  double height = 0.0;             ///< H/d: PS initial periodic height; walled: wall line distance
  double length = 0.0;             ///< L/d, periodic in x
  double packing_fraction = 0.80;  ///< area fraction of the generated loose packing
};

struct DriveParams {
  double inertial_number = 0.0;  ///< PS: imposed I (= shear rate, t_i = 1)
  double wall_velocity = 0.0;    ///< PSG: top wall velocity v_w sqrt(rho/P_w)
  double gravity = 0.0;          ///< PSG, PF: G = rho g d / P_w
  double angle = 0.0;            ///< inclined plane: degrees from the horizontal (g = 1)
  double start_angle = -1;       ///< inclined plane: angle of the first start_time (< 0: angle)
  double start_time = 0.0;       ///< inclined plane: time at start_angle from the drive's start
};

struct RunParams {
  double warmup = 500.0;            ///< t_i driven before measuring
  double duration = 0.0;            ///< t_i measured
  double dt_fraction = 0.02;        ///< time step as a fraction of the binary collision time
  double checkpoint_every = 600.0;  ///< wall-clock seconds between checkpoints
  /// A configuration to start from instead of the packing and compaction ("" = none): an nlgran
  /// run file (its last trajectory frame) or a LAMMPS data file; relative to the scene file.
  std::string initial;
};

struct MeasureParams {
  double bin_width = 1.0;         ///< strip width for profiles, in d
  int msd_origins = 100;          ///< M random reference times for the MSD
  int msd_lags = 48;              ///< number of log-spaced MSD lags
  double trajectory_every = 0.0;  ///< t_i between trajectory frames; 0 = off
  bool cage_events = false;       ///< record cage-escape events
  double cage_radius = 0.3;       ///< cage-escape distance, in d
  double caging_alpha = 0.5;      ///< a strip is caged when the MSD exponent dips below this
  int shear_rate_strips = 1;      ///< strips on each side in the least-squares slope of the shear rate
  /// frame of the MSD displacements: "breathing" takes out the affine dilation of the packing
  /// (y relative to the bottom wall, or the centre of mass, scaled by a fixed over the current
  /// wall separation or PS cell height); "lab" keeps it
  std::string msd_frame = "breathing";
};

struct ModelParams {
  double mu_s = 0.26;
  double b = 1.1;
  std::string local_law = "linear";  ///< linear (mu_s + b I) | jop (mu_s + (mu_2 - mu_s) / (1 + I_0 / I))
  double mu_2 = 0.64;                ///< jop: mu as I -> infinity
  double I_0 = 0.279;                ///< jop: I half-way from mu_s to mu_2
  double A = 0.8;
  double nu = 0.64;  ///< gradient: Bouzid's nu (0.64 = A^2: the same relaxation length near yield as ngf's A)
  double t0 = 1.0;
  std::string wall_bc = "neumann";  ///< neumann | local | zero (inclined plane: at the base)
  std::string surface_bc = "neumann";  ///< inclined plane: at the free surface (neumann | local | zero)
  bool free_surface = false;           ///< set for an inclined plane's statics: the top wall is surface_bc
  double scaling_A = 0.002;
  double scaling_B = 0.03;
  double diffusivity_coefficient = 0.1;
  double phi = 0.80;
  int grid = 400;
};

struct Scene {
  Geometry geometry = Geometry::plane_shear;
  std::string name;
  std::uint64_t seed = 1;
  GrainParams grains;
  BoxParams box;
  DriveParams drive;
  RunParams run;
  MeasureParams measure;
  ModelParams model;

  std::string source_path;  ///< file it was read from ("" for a scene built in code)
  std::string source_text;  ///< the TOML text, stored in run files
};

/// What a command needs from a scene: `dem` for `run`, `model` for `predict`/`compare`, and with
/// `model` the box and drive for the statics unless `statics` is false (`predict --stress`: the
/// stress is given). Keys required by a need that is not asked for may be absent; present keys
/// are always checked.
struct SceneNeeds {
  bool dem = true;
  bool model = false;
  bool statics = true;
};

/// Read and validate a scene file. Throws InputError with one line naming the file, the key, its
/// line and the allowed range for: broken TOML, duplicate keys, unknown or misspelt keys, wrong
/// types, NaN/inf, out-of-range values, missing required keys and keys the geometry does not use.
/// `overrides`: "table.key=value" (the command line's --set), applied over the file's keys and
/// checked like them (a bad one names --set); the scene's source_text is then the effective TOML.
Scene read_scene(const std::string& path, SceneNeeds needs = {}, const std::vector<std::string>& overrides = {});

/// The flowing grains a scene's box holds: box.packing_fraction L H over the mean disk area.
double expected_grain_count(const Scene& scene);

/// The same from TOML text; `origin` names the text in messages.
Scene parse_scene(const std::string& toml_text, const std::string& origin, SceneNeeds needs = {},
                  const std::vector<std::string>& overrides = {});

/// A commented scene for `geometry` (its key or short name: PS, PSG, PF, IP): every key the
/// geometry uses with its meaning and range; required keys set to the quick scenes' values, the
/// others commented out at their defaults. Unknown geometry: InputError naming the choices.
std::string scene_template(const std::string& geometry);

}  // namespace nlgran

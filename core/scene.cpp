#include "core/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <sstream>
#include <type_traits>
#include <vector>

#include <toml++/toml.h>

#include "core/error.h"
#include "core/units.h"

namespace nlgran {

namespace {

// The geometries: their scene key, short name and bit in the key table's masks below.
constexpr unsigned PS = 1u, PSG = 2u, PF = 4u, IP = 8u, ALL = PS | PSG | PF | IP;
struct GeometryRow {
  Geometry geometry;
  const char* key;
  const char* short_name;
  unsigned bit;
};
constexpr GeometryRow kGeometries[] = {
    {Geometry::plane_shear, "plane_shear", "PS", PS},
    {Geometry::plane_shear_gravity, "plane_shear_gravity", "PSG", PSG},
    {Geometry::poiseuille, "poiseuille", "PF", PF},
    {Geometry::inclined_plane, "inclined_plane", "IP", IP},
};
const GeometryRow& row_of(Geometry g) {
  for (const auto& r : kGeometries)
    if (r.geometry == g) return r;
  throw std::logic_error("a geometry without a row in kGeometries");
}
unsigned geometry_bit(Geometry g) { return row_of(g).bit; }
std::string geometry_list(unsigned mask, const char* separator = ", ") {
  std::string s;
  for (const auto& r : kGeometries)
    if (mask & r.bit) s += (s.empty() ? "" : separator) + std::string(r.key);
  return s;
}
std::vector<std::string> geometry_keys() {
  std::vector<std::string> keys;
  for (const auto& r : kGeometries) keys.push_back(r.key);
  return keys;
}
}  // namespace

std::string geometry_key(Geometry g) { return row_of(g).key; }
std::string geometry_short_name(Geometry g) { return row_of(g).short_name; }

namespace {

enum class Kind { real, integer, boolean, text };
enum class Required { never, dem, model, dem_and_model };

/// One key of the schema: where it lives, its type, range, which geometries use it, and where
/// its value goes. The single source of truth for validation (defaults live in scene.h).
struct KeySpec {
  std::string table;  ///< "" for top level
  std::string key;
  Kind kind;
  double lo, hi;
  bool lo_open, hi_open;
  unsigned geometries;
  Required required;
  std::string meaning;  ///< unit and meaning, for messages
  std::function<void(Scene&, const toml::node&)> assign;
  std::vector<std::string> choices = {};  ///< for text keys with a fixed set of values
  std::function<std::string(const Scene&)> show = nullptr;  ///< the key's value in a scene, as TOML
  bool may_be_empty = false;  ///< a text key whose "" means none

  std::string full() const { return table.empty() ? key : table + "." + key; }
  std::string range() const {
    std::ostringstream o;
    o.precision(10);
    auto num = [&](double v) {
      if (v >= 1e300) o << "inf";
      else o << v;
    };
    o << (lo_open ? "(" : "[");
    num(lo);
    o << ", ";
    num(hi);
    o << (hi_open ? ")" : "]");
    return o.str();
  }
};

constexpr double inf = std::numeric_limits<double>::infinity();

std::string toml_number(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  std::string t = o.str();
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // a TOML float, not an integer
  return t;
}
std::string toml_string(const std::string& v) { return "\"" + v + "\""; }

// `member` maps a Scene to the field a key sets: the key's assignment and its printed value.
template <class F>
KeySpec real(std::string table, std::string key, double lo, bool lo_open, double hi, bool hi_open,
             unsigned geoms, Required req, std::string meaning, F member) {
  KeySpec k{std::move(table), std::move(key), Kind::real, lo, hi, lo_open, hi_open, geoms, req, std::move(meaning),
            [member](Scene& s, const toml::node& n) {
              member(s) = n.is_integer() ? double(n.as_integer()->get()) : n.as_floating_point()->get();
            }};
  k.show = [member](const Scene& s) { Scene c = s; return toml_number(member(c)); };
  return k;
}
template <class F>
KeySpec integer(std::string table, std::string key, double lo, double hi, unsigned geoms, Required req,
                std::string meaning, F member) {
  KeySpec k{std::move(table), std::move(key), Kind::integer, lo, hi, false, false, geoms, req, std::move(meaning),
            [member](Scene& s, const toml::node& n) { member(s) = std::remove_reference_t<decltype(member(s))>(n.as_integer()->get()); }};
  k.show = [member](const Scene& s) { Scene c = s; return std::to_string(member(c)); };
  return k;
}
template <class F>
KeySpec text(std::string table, std::string key, unsigned geoms, std::string meaning, F member,
             std::vector<std::string> choices) {
  KeySpec k{std::move(table), std::move(key), Kind::text, 0, 0, false, false, geoms, Required::never,
            std::move(meaning), [member](Scene& s, const toml::node& n) { member(s) = n.as_string()->get(); },
            std::move(choices)};
  k.show = [member](const Scene& s) { Scene c = s; return toml_string(member(c)); };
  return k;
}

const std::vector<KeySpec>& schema() {
  using R = Required;
  static const std::vector<KeySpec> keys = [] {
    std::vector<KeySpec> k;
    k.push_back({"", "geometry", Kind::text, 0, 0, false, false, ALL, R::never, "flow geometry",
                 nullptr, geometry_keys()});
    k.push_back({"", "name", Kind::text, 0, 0, false, false, ALL, R::never, "scene name",
                 [](Scene& s, const toml::node& n) { s.name = n.as_string()->get(); }, {},
                 [](const Scene& s) { return toml_string(s.name); }});
    k.push_back(integer("", "seed", 0, 9.2e18, ALL, R::never, "random seed",
                        [](Scene& s) -> std::uint64_t& { return s.seed; }));
    // [grains]
    k.push_back(text("grains", "contact", ALL, "contact law", [](Scene& s) -> std::string& { return s.grains.contact; },
                     {"linear", "hertz"}));
    k.push_back(real("grains", "polydispersity", 0, false, 0.5, true, ALL, R::never,
                     "p: diameters uniform in [(1-p)d, (1+p)d]",
                     [](Scene& s) -> double& { return s.grains.polydispersity; }));
    k.push_back(real("grains", "friction", 0, false, 10, false, ALL, R::never,
                     "Coulomb friction mu_g",
                     [](Scene& s) -> double& { return s.grains.friction; }));
    k.push_back(real("grains", "restitution", 0, true, 1, false, ALL, R::never,
                     "normal restitution e",
                     [](Scene& s) -> double& { return s.grains.restitution; }));
    k.push_back(real("grains", "stiffness", 10, false, 1e8, false, ALL, R::never,
                     "E / P_w (softer grains overlap by more than 0.1 d)",
                     [](Scene& s) -> double& { return s.grains.stiffness; }));
    k.push_back(real("grains", "tangential_ratio", 0, false, 1, false, ALL, R::never,
                     "k_t / k_n",
                     [](Scene& s) -> double& { return s.grains.tangential_ratio; }));
    // [box]
    k.push_back(real("box", "height", 1, false, 1e5, false, ALL, R::dem_and_model,
                     "H/d (inclined_plane: the layer's thickness; the other geometries at least 5)",
                     [](Scene& s) -> double& { return s.box.height; }));
    k.push_back(real("box", "length", 5, false, 1e5, false, ALL, R::dem, "L/d",
                     [](Scene& s) -> double& { return s.box.length; }));
    k.push_back(real("box", "packing_fraction", 0.1, false, 0.84, false, ALL, R::never,
                     "area fraction of the generated loose packing",
                     [](Scene& s) -> double& { return s.box.packing_fraction; }));
    // [drive]
    k.push_back(real("drive", "inertial_number", 0, true, 1, false, PS, R::dem_and_model,
                     "imposed inertial number I",
                     [](Scene& s) -> double& { return s.drive.inertial_number; }));
    k.push_back(real("drive", "wall_velocity", 0, true, 100, false, PSG, R::dem_and_model,
                     "v_w sqrt(rho/P_w)",
                     [](Scene& s) -> double& { return s.drive.wall_velocity; }));
    k.push_back(real("drive", "gravity", 0, false, 10, false, PSG | PF, R::dem_and_model,
                     "G = rho g d / P_w",
                     [](Scene& s) -> double& { return s.drive.gravity; }));
    k.push_back(real("drive", "angle", 0, true, 90, true, IP, R::dem_and_model,
                     "inclination of the plane from the horizontal, degrees",
                     [](Scene& s) -> double& { return s.drive.angle; }));
    k.push_back(real("drive", "start_angle", 0, true, 90, true, IP, R::never,
                     "angle of the first drive.start_time (a flowing start for a stopping test), degrees",
                     [](Scene& s) -> double& { return s.drive.start_angle; }));
    k.push_back(real("drive", "start_time", 0, false, 1e9, false, IP, R::never,
                     "sqrt(d/g) at drive.start_angle from the start of the drive",
                     [](Scene& s) -> double& { return s.drive.start_time; }));
    // [run]
    k.push_back(real("run", "warmup", 0, false, 1e9, false, ALL, R::never, "t_i before measuring",
                     [](Scene& s) -> double& { return s.run.warmup; }));
    k.push_back(real("run", "duration", 0, true, 1e9, false, ALL, R::dem, "t_i measured",
                     [](Scene& s) -> double& { return s.run.duration; }));
    k.push_back(real("run", "dt_fraction", 0, true, 0.1, false, ALL, R::never,
                     "time step / collision time; above 0.1 a collision spans fewer than 10 steps",
                     [](Scene& s) -> double& { return s.run.dt_fraction; }));
    k.push_back(real("run", "checkpoint_every", 0, true, 1e9, false, ALL, R::never,
                     "wall-clock seconds",
                     [](Scene& s) -> double& { return s.run.checkpoint_every; }));
    k.push_back(text("run", "initial", ALL,
                     "configuration to start from (nlgran run file or LAMMPS data file; replaces packing and compaction)",
                     [](Scene& s) -> std::string& { return s.run.initial; }, {}));
    k.back().may_be_empty = true;  // "" = pack and compact
    // [measure]
    k.push_back(real("measure", "bin_width", 0.05, false, 1e4, false, ALL, R::never, "strip width in d",
                     [](Scene& s) -> double& { return s.measure.bin_width; }));
    k.push_back(integer("measure", "msd_origins", 1, 100000, ALL, R::never, "MSD reference times",
                        [](Scene& s) -> int& { return s.measure.msd_origins; }));
    k.push_back(integer("measure", "msd_lags", 4, 1000, ALL, R::never, "log-spaced MSD lags",
                        [](Scene& s) -> int& { return s.measure.msd_lags; }));
    k.push_back(real("measure", "trajectory_every", 0, false, 1e9, false, ALL, R::never,
                     "t_i between frames, 0 = off",
                     [](Scene& s) -> double& { return s.measure.trajectory_every; }));
    k.push_back({"measure", "cage_events", Kind::boolean, 0, 0, false, false, ALL, R::never,
                 "record cage escapes",
                 [](Scene& s, const toml::node& n) { s.measure.cage_events = n.as_boolean()->get(); }, {},
                 [](const Scene& s) { return std::string(s.measure.cage_events ? "true" : "false"); }});
    k.push_back(real("measure", "cage_radius", 0, true, 10, false, ALL, R::never, "in d",
                     [](Scene& s) -> double& { return s.measure.cage_radius; }));
    k.push_back(text("measure", "msd_frame", ALL, "frame of the MSD displacements", [](Scene& s) -> std::string& { return s.measure.msd_frame; },
                     {"breathing", "lab"}));
    k.push_back(integer("measure", "shear_rate_strips", 1, 5, ALL, R::never,
                        "strips on each side of the shear-rate slope",
                        [](Scene& s) -> int& { return s.measure.shear_rate_strips; }));
    k.push_back(real("measure", "caging_alpha", 0, true, 1, true, ALL, R::never,
                     "MSD exponent below which a strip is caged",
                     [](Scene& s) -> double& { return s.measure.caging_alpha; }));
    // [model]
    k.push_back(real("model", "mu_s", 0, false, 2, false, ALL, R::never, "yield stress ratio",
                     [](Scene& s) -> double& { return s.model.mu_s; }));
    k.push_back(real("model", "b", 0, true, 100, false, ALL, R::never, "local-law slope",
                     [](Scene& s) -> double& { return s.model.b; }));
    k.push_back(text("model", "local_law", ALL, "form of the local law mu(I)", [](Scene& s) -> std::string& { return s.model.local_law; },
                     {"linear", "jop"}));
    k.push_back(real("model", "mu_2", 0, true, 10, false, ALL, R::never, "jop law: mu as I -> infinity",
                     [](Scene& s) -> double& { return s.model.mu_2; }));
    k.push_back(real("model", "I_0", 0, true, 100, false, ALL, R::never, "jop law: I half-way from mu_s to mu_2",
                     [](Scene& s) -> double& { return s.model.I_0; }));
    k.push_back(real("model", "A", 0, false, 100, false, ALL, R::never, "non-local amplitude",
                     [](Scene& s) -> double& { return s.model.A; }));
    k.push_back(real("model", "nu", 0, true, 100, false, ALL, R::never, "gradient model: Bouzid's nu",
                     [](Scene& s) -> double& { return s.model.nu; }));
    k.push_back(real("model", "t0", 0, true, 1e6, false, ALL, R::never, "fluidity time scale",
                     [](Scene& s) -> double& { return s.model.t0; }));
    k.push_back(text("model", "wall_bc", ALL, "fluidity wall condition", [](Scene& s) -> std::string& { return s.model.wall_bc; },
                     {"neumann", "local", "zero"}));
    k.push_back(text("model", "surface_bc", IP, "the non-local models' condition at the free surface", [](Scene& s) -> std::string& { return s.model.surface_bc; },
                     {"neumann", "local", "zero"}));
    k.push_back(real("model", "scaling_A", 0, true, 10, false, ALL, R::never, "A_s of F-",
                     [](Scene& s) -> double& { return s.model.scaling_A; }));
    k.push_back(real("model", "scaling_B", 0, false, 10, false, ALL, R::never, "B_s of F-",
                     [](Scene& s) -> double& { return s.model.scaling_B; }));
    k.push_back(real("model", "diffusivity_coefficient", 0, true, 10, false, ALL, R::never,
                     "k_D in D = k_D d^2 shear_rate",
                     [](Scene& s) -> double& { return s.model.diffusivity_coefficient; }));
    k.push_back(real("model", "phi", 0, true, 1, true, ALL, R::never, "packing fraction for statics",
                     [](Scene& s) -> double& { return s.model.phi; }));
    k.push_back(integer("model", "grid", 3, 1e5, ALL, R::never, "grid cells",
                        [](Scene& s) -> int& { return s.model.grid; }));
    return k;
  }();
  return keys;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

class Validator {
 public:
  Validator(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(long line, const std::string& what) const {
    std::ostringstream o;
    o << origin_;
    if (line > 0) o << ":" << line;
    o << ": " << what;
    throw InputError(o.str());
  }

  std::string suggestion(const std::string& table, const std::string& key) const {
    std::string best;
    std::size_t best_d = 3;
    for (const auto& s : schema()) {
      if (s.table != table) continue;
      std::size_t d = edit_distance(key, s.key);
      if (d < best_d) best_d = d, best = s.key;
    }
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
  }

  void check_value(const KeySpec& s, const toml::node& n) const {
    long line = long(n.source().begin.line);
    const std::string name = "'" + s.full() + "'";
    switch (s.kind) {
      case Kind::boolean:
        if (!n.is_boolean()) fail(line, "key " + name + " must be true or false");
        return;
      case Kind::text: {
        if (!n.is_string()) fail(line, "key " + name + " must be a string");
        const std::string v = n.as_string()->get();
        if (!s.choices.empty() &&
            std::find(s.choices.begin(), s.choices.end(), v) == s.choices.end()) {
          std::string list;
          for (const auto& c : s.choices) list += (list.empty() ? "" : " | ") + c;
          fail(line, "key " + name + " = \"" + v + "\" is not one of " + list);
        }
        if (v.empty() && !s.may_be_empty) fail(line, "key " + name + " must not be empty");
        return;
      }
      case Kind::integer: {
        if (!n.is_integer())
          fail(line, "key " + name + " must be an integer (" + s.meaning + ")");
        const double v = double(n.as_integer()->get());
        if (v < s.lo || v > s.hi)
          fail(line, "key " + name + " = " + std::to_string(n.as_integer()->get()) +
                         " is out of range " + s.range() + " (" + s.meaning + ")");
        return;
      }
      case Kind::real: {
        double v;
        if (n.is_integer()) v = double(n.as_integer()->get());
        else if (n.is_floating_point()) v = n.as_floating_point()->get();
        else fail(line, "key " + name + " must be a number (" + s.meaning + ")");
        if (!std::isfinite(v)) fail(line, "key " + name + " is not finite (nan or inf)");
        const bool low = s.lo_open ? v <= s.lo : v < s.lo;
        const bool high = s.hi_open ? v >= s.hi : v > s.hi;
        if (low || high) {
          std::ostringstream o;
          o.precision(10);
          o << "key " << name << " = " << v << " is out of range " << s.range() << " ("
            << s.meaning << ")";
          fail(line, o.str());
        }
        return;
      }
    }
  }

 private:
  std::string origin_;
};

bool required_for(Required r, SceneNeeds needs) {
  switch (r) {
    case Required::never: return false;
    case Required::dem: return needs.dem;
    case Required::model: return needs.model;
    case Required::dem_and_model: return needs.dem || (needs.model && needs.statics);
  }
  return false;
}

}  // namespace

namespace {
// A value given on the command line as TOML (0.02, 3, true, "x"), or else as a bare string; a
// fresh node, so that no line of a file is attached to it.
toml::table command_line_value(const std::string& key, const std::string& value) {
  toml::table out;
  try {
    const toml::table parsed = toml::parse("v = " + value);
    const toml::node& v = *parsed.get("v");
    if (v.is_integer()) out.insert(key, v.as_integer()->get());
    else if (v.is_floating_point()) out.insert(key, v.as_floating_point()->get());
    else if (v.is_boolean()) out.insert(key, v.as_boolean()->get());
    else if (v.is_string()) out.insert(key, v.as_string()->get());
    else throw InputError("--set " + key + "=" + value + ": only numbers, true/false and strings can be set");
  } catch (const toml::parse_error&) {
    out.insert(key, value);
  }
  return out;
}
}  // namespace

Scene parse_scene(const std::string& text, const std::string& origin, SceneNeeds needs,
                  const std::vector<std::string>& overrides) {
  Validator check(origin);
  toml::table doc;
  try {
    doc = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    check.fail(long(e.source().begin.line), "invalid TOML: " + std::string(e.description()));
  }
  // the command line's --set table.key=value, over the file's keys
  std::map<std::string, std::string> set_by;
  for (const auto& o : overrides) {
    const std::size_t eq = o.find('=');
    const std::string path = eq == std::string::npos ? o : o.substr(0, eq);
    const std::size_t dot = path.find('.');
    if (eq == std::string::npos || path.empty() || path.find('.', dot + 1) != std::string::npos ||
        (dot != std::string::npos && (dot == 0 || dot + 1 == path.size())))
      throw InputError("--set " + o + ": expected key=value or table.key=value (e.g. drive.inertial_number=0.02)");
    const std::string table = dot == std::string::npos ? "" : path.substr(0, dot);
    const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
    toml::table value = command_line_value(key, o.substr(eq + 1));
    toml::table* into = &doc;
    if (table.empty() && doc.contains(key) && doc.get(key)->is_table())
      throw InputError("--set " + o + ": [" + key + "] is a table: set one of its keys (" + key + ".KEY=VALUE)");
    if (!table.empty()) {
      if (!doc.contains(table)) doc.insert(table, toml::table{});
      into = doc.get(table)->as_table();
      if (!into) throw InputError("--set " + o + ": '" + table + "' is not a table");
    }
    into->insert_or_assign(key, std::move(*value.get(key)));
    set_by[path] = o;
  }

  Scene scene;
  scene.source_path = origin;
  scene.source_text = text;
  if (!overrides.empty()) {  // the scene as run: the effective keys, so that a run file holds them
    std::ostringstream effective;
    effective << "# " << origin << " with";
    for (const auto& o : overrides) effective << " --set " << o;
    effective << "\n" << doc << "\n";
    scene.source_text = effective.str();
  }

  // geometry first: it decides which keys are allowed
  const toml::node* geometry_node = doc.get("geometry");
  if (!geometry_node)
    check.fail(0, "missing required key 'geometry' (" + geometry_list(ALL, " | ") + ")");
  const auto& specs = schema();
  check.check_value(specs[0], *geometry_node);
  const std::string g = geometry_node->as_string()->get();
  for (const auto& r : kGeometries)
    if (g == r.key) scene.geometry = r.geometry;
  const unsigned gbit = geometry_bit(scene.geometry);

  std::set<std::string> seen;
  const Validator& check_file = check;
  auto visit = [&](const std::string& table, const std::string& key, const toml::node& node,
                   long key_line) {
    const KeySpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.table == table && s.key == key) spec = &s;
    const std::string full = table.empty() ? key : table + "." + key;
    const auto set = set_by.find(full);
    const Validator by_option(set == set_by.end() ? origin : "--set " + set->second);
    const Validator& check = set == set_by.end() ? check_file : by_option;
    if (!spec) check.fail(key_line, "unknown key '" + full + "'" + check.suggestion(table, key));
    if (!(spec->geometries & gbit))
      check.fail(key_line, "key '" + full + "' is not used by geometry '" + g + "' (only by " +
                               geometry_list(spec->geometries) + ")");
    check.check_value(*spec, node);
    if (spec->assign) spec->assign(scene, node);
    seen.insert(full);
  };

  static const std::set<std::string> tables = {"grains", "box", "drive", "run", "measure", "model"};
  for (auto&& [k, v] : doc) {
    const std::string key(k.str());
    const long line = long(k.source().begin.line);
    if (tables.count(key)) {
      if (!v.is_table()) check.fail(line, "'" + key + "' must be a table ([" + key + "])");
      for (auto&& [k2, v2] : *v.as_table()) visit(key, std::string(k2.str()), v2, long(k2.source().begin.line));
    } else if (v.is_table()) {
      std::string best;
      for (const auto& t : tables)
        if (edit_distance(key, t) <= 2) best = " (did you mean [" + t + "]?)";
      check.fail(line, "unknown table [" + key + "]" + best);
    } else {
      visit("", key, v, line);
    }
  }

  for (const auto& s : specs) {
    if (!(s.geometries & gbit) || !required_for(s.required, needs)) continue;
    if (!seen.count(s.full()))
      check.fail(0, "missing required key '" + s.full() + "' (" + s.meaning + ", range " +
                        s.range() + ")");
  }

  if (scene.name.empty()) {
    std::string stem = origin;
    auto slash = stem.find_last_of('/');
    if (slash != std::string::npos) stem = stem.substr(slash + 1);
    auto dot = stem.rfind('.');
    if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    scene.name = stem;
  }
  // cross-key checks
  if (scene.model.local_law == "jop" && !(scene.model.mu_2 > scene.model.mu_s))
    check.fail(0, "key 'model.mu_2' = " + std::to_string(scene.model.mu_2) +
                      " must exceed model.mu_s = " + std::to_string(scene.model.mu_s) + " (local_law = \"jop\")");
  if (needs.dem && scene.measure.bin_width > scene.box.height / 2)
    check.fail(0, "key 'measure.bin_width' = " + std::to_string(scene.measure.bin_width) +
                      " must be at most half of box.height");
  return scene;
}

double expected_grain_count(const Scene& s) {
  return s.box.packing_fraction * s.box.length * s.box.height / units::mean_disk_area(s.grains.polydispersity);
}

Scene read_scene(const std::string& path, SceneNeeds needs, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, needs, overrides);
}

std::string scene_template(const std::string& geometry) {
  const GeometryRow* row = nullptr;
  auto lower = [](std::string t) {
    for (char& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
    return t;
  };
  for (const auto& r : kGeometries)
    if (lower(geometry) == r.key || lower(geometry) == lower(r.short_name)) row = &r;
  if (!row)
    throw InputError("--template: unknown geometry '" + geometry + "' (allowed: " + geometry_list(ALL) +
                     ", or PS, PSG, PF, IP)");
  // values for the keys a run requires: the quick scenes' (about ten seconds to a minute on one core)
  struct Example {
    const char* key;
    const char* value;
  };
  std::vector<Example> examples = {{"box.height", "20.0"}, {"box.length", "20.0"}, {"run.duration", "400.0"}};
  std::string about, name;
  switch (row->geometry) {
    case Geometry::plane_shear:
      about = "bi-periodic plane shear (PS) at an imposed inertial number under constant pressure P_w\n"
              "# (Lees-Edwards boundaries; the cell's height follows the pressure)";
      examples.push_back({"drive.inertial_number", "0.05"});
      examples[2].value = "200.0";
      break;
    case Geometry::plane_shear_gravity:
      about = "plane shear with gravity (PSG): grains between rough walls, the top wall moving at v_w\n"
              "# under the pressure P_w, gravity G across the flow (a yield surface inside the layer)";
      examples.push_back({"drive.wall_velocity", "0.316"});
      examples.push_back({"drive.gravity", "0.019"});
      break;
    case Geometry::poiseuille:
      about = "Poiseuille flow (PF): a body force G along the flow between two rough walls held\n"
              "# at pressure P_w (plug in the middle, shear at the walls)";
      examples.push_back({"drive.gravity", "0.072"});
      break;
    case Geometry::inclined_plane:
      about = "free-surface flow down a rough inclined plane (units d, rho, g = 1; pressure unit rho g d)";
      examples = {{"box.height", "12.0"}, {"box.length", "16.0"}, {"run.duration", "100.0"}, {"drive.angle", "22.0"}};
      break;
  }
  const Scene defaults;
  std::ostringstream o;
  o << "# An nlgran scene: " << about << ".\n"
    << "# Written by `nlgran scene --template " << row->key << "`. A commented-out key shows its default:\n"
    << "# remove the '#' to change it. Lengths in grain diameters d, stresses in the pressure unit,\n"
    << "# times in inertial times t_i = d sqrt(rho / P). Every key: docs/reference.md in the nlgran\n"
    << "# repository. Run: nlgran run THIS.toml -o run.h5; predict: nlgran predict THIS.toml -o pred.h5;\n"
    << "# override any key without editing: --set table.key=value.\n";
  std::string table = "\n";  // not a table name: forces the first header
  for (const KeySpec& k : schema()) {
    if (!(k.geometries & row->bit)) continue;
    if (k.table != table) {
      table = k.table;
      if (!table.empty()) o << "\n[" << table << "]\n";
    }
    std::string value, comment = k.meaning;
    bool set = false;
    if (k.key == "geometry") {
      value = toml_string(row->key), set = true, comment = "plane_shear | plane_shear_gravity | poiseuille | inclined_plane";
    } else if (k.key == "name") {
      value = toml_string(std::string("my-") + lower(row->short_name)), set = true, comment = "label of the run";
    } else {
      for (const Example& e : examples)
        if (k.full() == e.key) value = e.value, set = true;
      if (!set) value = k.show ? k.show(defaults) : "";
      if (k.full() == "drive.start_angle") value = "22.0", comment += "; default: drive.angle";  // -1 stands for it
      if (set) comment = "required: " + comment;
      if (k.kind == Kind::real || k.kind == Kind::integer) comment += "; " + k.range();
      if (!k.choices.empty()) {
        std::string c;
        for (const auto& choice : k.choices) c += (c.empty() ? "" : " | ") + choice;
        comment += ": " + c;
      }
    }
    std::string line = (set ? "" : "# ") + k.key + " = " + value;
    if (line.size() < 30) line.resize(30, ' ');
    o << line << "  # " << comment << "\n";
  }
  return o.str();
}

}  // namespace nlgran

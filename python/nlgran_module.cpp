// The Python module `nlgran` (pybind11): the continuum models on any stress profile, and the run
// and prediction files as dicts of numpy arrays, by the same C++ code as the command line.
//   nlgran.predict(y, mu, pressure, model="ngf", geometry="plane_shear_gravity", **model_keys)
//   nlgran.read_run(path), nlgran.read_prediction(path)
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "continuum/predict.h"
#include "continuum/run_stress.h"
#include "core/error.h"
#include "core/prediction_file.h"
#include "core/quantities.h"
#include "core/run_file.h"
#include "core/scene.h"

namespace py = pybind11;
using namespace nlgran;

namespace {
py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(py::ssize_t(v.size()), v.data()); }
py::array_t<double> array(const std::vector<double>& v, std::size_t rows) {
  const std::size_t cols = rows ? v.size() / rows : 0;
  return py::array_t<double>({py::ssize_t(rows), py::ssize_t(cols)}, v.data());
}
py::array_t<std::int64_t> array(const std::vector<std::int64_t>& v) {
  return py::array_t<std::int64_t>(py::ssize_t(v.size()), v.data());
}

// The columns with their units and descriptions, from the table the files are written with
// (core/quantities.h): d["units"][name], d["descriptions"][name].
py::dict with_units(const std::map<std::string, py::object>& columns, const std::string& group,
                    QuantityLookup lookup) {
  py::dict d, units, descriptions;
  for (const auto& [k, v] : columns) {
    d[py::str(k)] = v;
    const std::optional<Quantity> q = lookup(group, k);
    units[py::str(k)] = q ? q->units : "unknown";
    descriptions[py::str(k)] = q ? q->description : "";
  }
  d["units"] = units;
  d["descriptions"] = descriptions;
  return d;
}

std::string toml_value(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
  if (py::isinstance<py::float_>(v)) {
    std::ostringstream s;
    s.precision(17);
    s << v.cast<double>();
    std::string t = s.str();
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
    return t;
  }
  if (py::isinstance<py::str>(v)) {
    std::string out = "\"";
    for (char c : v.cast<std::string>()) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out + "\"";
  }
  throw py::type_error("model keys take numbers or strings");
}

py::dict predict(py::array_t<double, py::array::c_style | py::array::forcecast> y,
                 py::array_t<double, py::array::c_style | py::array::forcecast> mu,
                 py::array_t<double, py::array::c_style | py::array::forcecast> pressure, const std::string& model,
                 const std::string& geometry, const py::kwargs& keys) {
  if (y.ndim() != 1 || mu.ndim() != 1 || pressure.ndim() != 1 || y.size() != mu.size() || y.size() != pressure.size())
    throw py::value_error("y, mu and pressure must be 1-D arrays of one length");
  std::vector<double> Y(y.data(), y.data() + y.size()), P(pressure.data(), pressure.data() + pressure.size()), SXY;
  for (py::ssize_t k = 0; k < mu.size(); ++k) SXY.push_back(mu.data()[k] * P[std::size_t(k)]);
  if (Y.size() < 3) throw py::value_error("a stress profile needs at least 3 points");
  for (std::size_t k = 0; k < Y.size(); ++k) {
    if (!std::isfinite(Y[k]) || !std::isfinite(SXY[k]) || !(P[k] > 0))
      throw py::value_error("point " + std::to_string(k) + ": y, mu must be finite and pressure > 0");
    if (k && !(Y[k] > Y[k - 1])) throw py::value_error("y must be strictly increasing");
  }
  // the [model] keys read, checked and defaulted by the scene parser, as for a scene file
  std::ostringstream scene;
  scene << "geometry = \"" << geometry << "\"\n[model]\n";
  for (const auto& [k, v] : keys) scene << k.cast<std::string>() << " = " << toml_value(v) << "\n";
  try {
    const Scene s = parse_scene(scene.str(), "nlgran.predict", SceneNeeds{false, true, false});
    const continuum::Model m = continuum::model_from_name(model);
    const continuum::RunStress rs = continuum::stress_of_profile(Y, SXY, P, s.model.grid);
    const ModelPrediction r =
        continuum::timed_prediction([&] { return continuum::predict_on_stress(m, rs.grid, rs.stress, s.model, "given-stress"); });
    py::dict out;
    out["y"] = array(r.y);
    out["mu"] = array(r.mu);
    out["pressure"] = array(r.pressure);
    out["inertial_number"] = array(r.inertial_number);
    out["shear_rate"] = array(r.shear_rate);
    out["vx"] = array(r.vx);
    out["diffusivity"] = array(r.diffusivity);
    if (!r.fluidity.empty()) out["fluidity"] = array(r.fluidity);
    out["status"] = r.status;
    out["converged"] = r.converged;
    out["runtime_seconds"] = r.runtime_seconds;
    out["first_runtime_seconds"] = r.first_runtime_seconds;
    py::dict params, stats;
    for (const auto& [k, v] : r.parameters) params[py::str(k)] = v;
    for (const auto& [k, v] : r.text_parameters) params[py::str(k)] = v;
    for (const auto& [k, v] : r.stats) stats[py::str(k)] = v;
    out["parameters"] = params;
    out["stats"] = stats;
    return out;
  } catch (const InputError& e) {
    throw py::value_error(e.what());
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

py::dict read_run(const std::string& path) {
  try {
    const RunFile f = read_run_file(path);
    const RunData& d = f.data;
    std::map<std::string, py::object> profiles, bulk, series, msd;
    profiles["y"] = array(d.profiles.y);
    for (const auto& [k, c] : d.profiles.columns) {
      profiles[k] = array(c.value);
      if (is_flag_column(k)) continue;  // 0/1, no error bar
      profiles[k + "_err"] = array(c.err);
      profiles[k + "_count"] = array(c.count);
    }
    for (const auto& [k, v] : d.bulk) bulk[k] = py::float_(v.value), bulk[k + "_err"] = py::float_(v.err);
    for (const auto& [k, v] : d.series) series[k] = array(v);
    msd["t"] = array(d.msd.t);
    msd["value"] = array(d.msd.value, std::size_t(d.msd.strips));
    msd["alpha"] = array(d.msd.alpha, std::size_t(d.msd.strips));
    msd["alpha_err"] = array(d.msd.alpha_err, std::size_t(d.msd.strips));
    msd["bulk_value"] = array(d.msd.bulk_value);
    py::dict out;
    out["path"] = f.path;
    out["geometry"] = f.geometry;
    out["scene"] = f.scene_text;
    out["version"] = f.version;
    out["profiles"] = with_units(profiles, "profiles", run_quantity);
    out["msd"] = with_units(msd, "msd", run_quantity);
    out["bulk"] = with_units(bulk, "bulk", run_quantity);
    out["series"] = with_units(series, "series", run_quantity);
    py::dict run;
    run["grains"] = d.stats.grains, run["steps"] = d.stats.steps, run["dt"] = d.stats.dt;
    run["simulated_time"] = d.stats.simulated_time, run["measured_time"] = d.stats.measured_time;
    run["wall_seconds"] = d.stats.wall_seconds, run["threads"] = d.stats.threads;
    run["steady"] = d.steady;
    out["run"] = run;
    return out;
  } catch (const InputError& e) {
    throw py::value_error(e.what());
  }
}

py::dict read_prediction(const std::string& path) {
  try {
    const PredictionFile f = read_prediction_file(path);
    py::dict out, models;
    out["geometry"] = f.geometry;
    out["stress_source"] = f.stress_source;
    for (const auto& m : f.models) {
      std::map<std::string, py::object> c;
      c["y"] = array(m.y), c["mu"] = array(m.mu), c["pressure"] = array(m.pressure);
      c["shear_rate"] = array(m.shear_rate), c["inertial_number"] = array(m.inertial_number);
      c["vx"] = array(m.vx), c["diffusivity"] = array(m.diffusivity);
      if (!m.fluidity.empty()) c["fluidity"] = array(m.fluidity);
      py::dict d = with_units(c, "models", prediction_quantity);
      d["status"] = m.status;
      d["mode"] = m.mode;
      d["runtime_seconds"] = m.runtime_seconds;
      d["first_runtime_seconds"] = m.first_runtime_seconds;
      models[py::str(m.model)] = d;
    }
    out["models"] = models;
    return out;
  } catch (const InputError& e) {
    throw py::value_error(e.what());
  }
}
}  // namespace

PYBIND11_MODULE(nlgran, m) {
  m.doc() = "nlgran: continuum models of dense granular flows on any stress profile, and nlgran's files";
  m.attr("__version__") = NLGRAN_VERSION;
  m.def("predict", &predict, py::arg("y"), py::arg("mu"), py::arg("pressure"), py::arg("model") = "ngf",
        py::arg("geometry") = "plane_shear_gravity",
        "Predict I(y), shear rate, vx, D (and the fluidity g for ngf models) from a stress profile: mu(y) (signed "
        "or not: mu * pressure is sigma_xy) and pressure(y) = sigma_yy at increasing y, whose ends are the walls. "
        "Keyword arguments are [model] scene keys (mu_s, b, A, nu, local_law, mu_2, I_0, scaling_A, scaling_B, t0, "
        "wall_bc, diffusivity_coefficient, grid), checked as in a scene file. Returns a dict of numpy arrays on the "
        "model grid.");
  m.def("read_run", &read_run, py::arg("path"),
        "A run file as dicts of numpy arrays: profiles, msd, bulk, series (each with 'units'), run, scene.");
  m.def("read_prediction", &read_prediction, py::arg("path"),
        "A prediction file: models[name] = dict of numpy arrays with 'units', status, mode, runtime_seconds.");
}

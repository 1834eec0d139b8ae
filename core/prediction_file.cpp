#include "core/prediction_file.h"

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/h5_file.h"
#include "core/quantities.h"
#include "core/run_file.h"

namespace nlgran {

namespace {
/// Solver statistics that count something (written as integers); the others are residuals and
/// positions.
bool is_counter_stat(const std::string& k) {
  return k == "steps" || k == "newton_iterations" || k == "jacobian_evaluations" ||
         k == "residual_evaluations" || k == "tau_iterations" || k == "yield_points";
}
std::string absolute_path(const std::string& path) {
  if (path.empty()) return path;
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}
}  // namespace

void write_prediction_file(const std::string& path, const Scene& scene,
                           const std::string& stress_source, const std::string& run_path,
                           const std::vector<ModelPrediction>& models,
                           const std::vector<ConvergenceRow>& convergence) {
  write_atomically(path, "prediction file", [&](const std::string& tmp) {
    h5::Handle f = h5::create_file(tmp, path);
    write_file_header(f, kPredictionFormat, scene, 1);  // the continuum solvers are serial
    f.attribute("stress_source", stress_source);
    f.attribute("run", absolute_path(run_path));
    {
      h5::Handle all = f.group("models");
      for (const ModelPrediction& m : models) {
        h5::Handle g = all.group(m.model);
        g.write("y", m.y);
        g.write("mu", m.mu);
        g.write("pressure", m.pressure);
        g.write("shear_rate", m.shear_rate);
        g.write("inertial_number", m.inertial_number);
        g.write("vx", m.vx);
        g.write("diffusivity", m.diffusivity);
        if (!m.fluidity.empty()) g.write("fluidity", m.fluidity);
        if (!m.diffusivity_dv.empty()) g.write("diffusivity_dv", m.diffusivity_dv);
        g.attribute("mode", m.mode);
        g.attribute("status", m.status);
        g.attribute("converged", std::int64_t(m.converged ? 1 : 0));
        g.attribute("runtime_seconds", m.runtime_seconds);
        g.attribute("first_runtime_seconds", m.first_runtime_seconds);
        g.attribute("runtime_repeats", std::int64_t(m.runtime_repeats));
        g.attribute("grid", std::int64_t(m.y.empty() ? 0 : m.y.size() - 1));
        for (const auto& [k, v] : m.stats) {
          if (is_counter_stat(k))
            g.attribute("stat_" + k, std::int64_t(std::llround(v)));
          else
            g.attribute("stat_" + k, v);
        }
        for (const auto& [k, v] : m.parameters) g.attribute(k, v);
        for (const auto& [k, v] : m.text_parameters) g.attribute(k, v);
        std::vector<std::string> along_y;
        for (const std::string& name : g.children())
          if (name != "y" && g.is_dataset(name)) along_y.push_back(name);
        describe_group(g, "models", prediction_quantity);
        if (!m.y.empty()) attach_to_scale(g, "y", "y", along_y, 0);
        if (!m.transient.t.empty()) {
          h5::Handle t = g.group("transient");
          t.write("t", m.transient.t);
          t.write("fluidity", m.transient.fluidity, m.transient.t.size());
          describe_group(t, "transient", prediction_quantity);
          t.make_scale("t", "t");
          t.attach_scale("fluidity", "t", 0);
          if (!m.y.empty()) t.attach_scale("fluidity", "/models/" + m.model + "/y", 1);
        }
      }
    }
    if (!convergence.empty()) {
      h5::Handle c = f.group("convergence");
      std::vector<std::int64_t> grid;
      std::vector<double> runtime, error, order;
      for (std::size_t k = 0; k < convergence.size(); ++k) {
        const ConvergenceRow& r = convergence[k];
        grid.push_back(std::int64_t(r.grid));
        runtime.push_back(r.runtime_seconds);
        error.push_back(r.error);
        order.push_back(r.order);
        c.attribute("model_" + std::to_string(k), r.model);
        c.attribute("reference_" + std::to_string(k), r.reference);
      }
      c.write("grid", grid);
      c.write("runtime_seconds", runtime);
      c.write("error", error);
      c.write("order", order);
      describe_group(c, "convergence", prediction_quantity);
    }
    f.close();
  });
}

PredictionFile read_prediction_file(const std::string& path) {
  PredictionFile out;
  h5::Handle f = h5::open_file(path);
  if (!f.has_attribute("format") || f.read_string_attribute("format") != kPredictionFormat)
    throw InputError(
        path + ": not an nlgran prediction file (attribute format != " + kPredictionFormat + ")");
  out.geometry = f.read_string_attribute("geometry");
  out.stress_source = f.read_string_attribute("stress_source");
  if (!f.has("models")) throw InputError(path + ": missing group /models");
  h5::Handle all = f.open_group("models");
  for (const auto& name : all.children()) {
    h5::Handle g = all.open_group(name);
    ModelPrediction m;
    m.model = name;
    // every profile has one value per node of y; fluidity and diffusivity_dv are optional
    auto read_nodes = [&](const char* key, std::vector<double>& vec, bool required) {
      if (!g.has(key)) {
        if (required) throw InputError(path + ": missing dataset /models/" + name + "/" + key);
        return;
      }
      vec = g.read_doubles(key);
      if (vec.size() != m.y.size())
        throw InputError(path + ": dataset /models/" + name + "/" + key + " has " +
                         std::to_string(vec.size()) + " values for " + std::to_string(m.y.size()) +
                         " nodes");
    };
    if (!g.has("y")) throw InputError(path + ": missing dataset /models/" + name + "/y");
    m.y = g.read_doubles("y");
    for (auto [key, vec] : {std::pair{"mu", &m.mu},
                            {"pressure", &m.pressure},
                            {"shear_rate", &m.shear_rate},
                            {"inertial_number", &m.inertial_number},
                            {"vx", &m.vx},
                            {"diffusivity", &m.diffusivity}})
      read_nodes(key, *vec, true);
    read_nodes("fluidity", m.fluidity, false);
    read_nodes("diffusivity_dv", m.diffusivity_dv, false);
    m.status = g.read_string_attribute("status");
    m.mode = g.read_string_attribute("mode");
    m.runtime_seconds = g.read_double_attribute("runtime_seconds");
    // absent from older files, whose runtime_seconds was the first call's
    m.first_runtime_seconds = g.has_attribute("first_runtime_seconds") ? g.read_double_attribute("first_runtime_seconds")
                                                                       : m.runtime_seconds;
    m.runtime_repeats = g.has_attribute("runtime_repeats") ? int(g.read_double_attribute("runtime_repeats")) : 0;
    out.models.push_back(std::move(m));
  }
  return out;
}

}  // namespace nlgran

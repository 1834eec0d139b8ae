#include "core/run_file.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/h5_file.h"
#include "core/provenance.h"
#include "core/quantities.h"

namespace nlgran {

void write_file_header(h5::Handle& f, const std::string& format, const Scene& scene, int threads) {
  f.attribute("format", format);
  f.attribute("units", std::string(kUnitSystem));
  f.attribute("threads", std::int64_t(threads));
  f.attribute("geometry", geometry_key(scene.geometry));
  f.attribute("scene", scene.source_text);
  f.attribute("name", scene.name);
  f.attribute("version", std::string(NLGRAN_VERSION));
  f.attribute("commit", std::string(build_commit()));
  f.attribute("command", command_line());
  f.attribute("date", utc_now());
}

void describe_group(h5::Handle& g, const std::string& group, QuantityLookup lookup) {
  for (const std::string& name : g.children()) {
    if (!g.is_dataset(name)) continue;
    const std::optional<Quantity> q = lookup(group, name);
    g.describe(name, q ? q->units : "unknown", q ? q->description : "(undocumented quantity)");
  }
}

void attach_to_scale(h5::Handle& g, const std::string& scale, const std::string& label,
                     const std::vector<std::string>& datasets, unsigned dim) {
  g.make_scale(scale, label);
  for (const std::string& name : datasets) g.attach_scale(name, scale, dim);
}

void write_run_file(const std::string& path, const Scene& scene, const RunData& data) {
  write_atomically(path, "run file", [&](const std::string& tmp) {
    h5::Handle f = h5::create_file(tmp, path);
    write_file_header(f, kRunFormat, scene, data.stats.threads);
    {
      h5::Handle r = f.group("run");
      const RunStats& s = data.stats;
      r.attribute("steps", s.steps);
      r.attribute("grains", s.grains);
      r.attribute("wall_grains", s.wall_grains);
      r.attribute("dt", s.dt);
      r.attribute("simulated_time", s.simulated_time);
      r.attribute("measured_time", s.measured_time);
      r.attribute("wall_seconds", s.wall_seconds);
      r.attribute("threads", std::int64_t(s.threads));
      r.attribute("particle_steps_per_second", s.particle_steps_per_second);
      r.attribute("engine", s.engine);
      std::string warnings;
      for (const auto& w : data.warnings) warnings += (warnings.empty() ? "" : "\n") + w;
      r.attribute("warnings", warnings);
    }
    const std::size_t strips = data.profiles.y.size();
    {
      h5::Handle p = f.group("profiles");
      p.write("y", data.profiles.y);
      std::vector<std::string> along_y;
      for (const auto& [name, col] : data.profiles.columns) {
        if (is_flag_column(name)) {
          std::vector<std::int8_t> flag;
          for (double v : col.value) flag.push_back(v != 0 ? 1 : 0);
          p.write(name, flag);
          along_y.push_back(name);
          continue;
        }
        p.write(name, col.value);
        p.write(name + "_err", col.err);
        p.write(name + "_count", col.count);
        along_y.insert(along_y.end(), {name, name + "_err", name + "_count"});
      }
      describe_group(p, "profiles", run_quantity);
      if (strips > 0) attach_to_scale(p, "y", "y (strip centre)", along_y, 0);
    }
    {
      h5::Handle m = f.group("msd");
      m.write("t", data.msd.t);
      const std::size_t rows = std::size_t(std::max(1, data.msd.strips));
      m.write("value", data.msd.value, rows);
      m.write("count", data.msd.count, rows);
      m.write("bulk_value", data.msd.bulk_value);
      m.write("bulk_count", data.msd.bulk_count);
      std::vector<std::string> by_strip = {"value", "count"};
      if (!data.msd.alpha.empty()) {
        m.write("alpha", data.msd.alpha, rows);
        m.write("alpha_err", data.msd.alpha_err, rows);
        by_strip.insert(by_strip.end(), {"alpha", "alpha_err"});
      }
      describe_group(m, "msd", run_quantity);
      if (!data.msd.t.empty()) {
        attach_to_scale(m, "t", "lag t", by_strip, 1);
        // bulk_value and bulk_count are 1D: their lag is dimension 0
        for (const char* bulk : {"bulk_value", "bulk_count"}) m.attach_scale(bulk, "t", 0);
        if (strips > 0 && std::size_t(data.msd.strips) == strips)
          for (const std::string& name : by_strip) m.attach_scale(name, "/profiles/y", 0);
      }
    }
    if (!data.bulk.empty()) {
      h5::Handle b = f.group("bulk");
      for (const auto& [name, v] : data.bulk) {
        b.write_scalar(name, v.value);
        b.write_scalar(name + "_err", v.err);
      }
      for (const auto& [name, v] : data.diffusivity_window) b.attribute("diffusivity_" + name, v);
      describe_group(b, "bulk", run_quantity);
    }
    {
      h5::Handle st = f.group("steadiness");
      st.attribute("steady", std::int64_t(data.steady ? 1 : 0));
      for (const auto& [name, tr] : data.steadiness) {
        st.attribute(name + "_mean", tr.mean);
        st.attribute(name + "_change", tr.change);
        st.attribute(name + "_change_err", tr.change_err);
      }
    }
    {
      h5::Handle s = f.group("series");
      std::vector<std::string> along_t;
      for (const auto& [name, v] : data.series) {
        s.write(name, v);
        if (name != "t") along_t.push_back(name);
      }
      describe_group(s, "series", run_quantity);
      if (data.series.count("t") && !data.series.at("t").empty()) attach_to_scale(s, "t", "t", along_t, 0);
    }
    if (!data.trajectory_t.empty()) {
      h5::Handle t = f.group("trajectory");
      t.write("t", data.trajectory_t);
      const std::size_t frames = data.trajectory_t.size();
      t.write("x", data.trajectory_x, frames);
      t.write("y", data.trajectory_y, frames);
      t.write("vx", data.trajectory_vx, frames);
      t.write("vy", data.trajectory_vy, frames);
      t.write("omega", data.trajectory_omega, frames);
      t.write("diameter", data.trajectory_diameter);
      t.write("kind", data.trajectory_kind);
      const bool periodic = !data.trajectory_height.empty() && data.trajectory_height.front() > 0;
      if (periodic) t.write("height", data.trajectory_height);
      t.attribute("length", data.trajectory_length);
      describe_group(t, "trajectory", run_quantity);
      std::vector<std::string> along_t = {"x", "y", "vx", "vy", "omega"};
      if (periodic) along_t.push_back("height");
      attach_to_scale(t, "t", "t", along_t, 0);
    }
    if (!data.event_t.empty()) {
      h5::Handle e = f.group("events");
      e.write("t", data.event_t);
      e.write("grain", data.event_grain);
      e.write("y", data.event_y);
      describe_group(e, "events", run_quantity);
    }
    f.close();
  });
}

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Reads a run file's datasets with their lengths checked against each other: every refusal
/// names the file and the dataset.
class RunReader {
 public:
  explicit RunReader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& dataset, const std::string& what) const {
    throw InputError(path_ + ": dataset " + dataset + " " + what);
  }
  std::vector<double> exactly(const h5::Handle& g, const std::string& group,
                              const std::string& name, std::size_t n, const char* of) const {
    const std::string full = "/" + group + "/" + name;
    if (!g.has(name)) throw InputError(path_ + ": missing dataset " + full);
    std::vector<double> v = g.read_doubles(name);
    if (v.size() != n)
      fail(full, "has " + std::to_string(v.size()) + " values for " + std::to_string(n) + " " + of);
    return v;
  }
  std::vector<std::int64_t> counts(const h5::Handle& g, const std::string& group,
                                   const std::string& name, std::size_t n, const char* of) const {
    std::vector<std::int64_t> out;
    for (double c : exactly(g, group, name, n, of)) {
      if (!(c >= 0 && c < 9.2e18))
        fail("/" + group + "/" + name, "holds a count that is not a non-negative integer");
      out.push_back(std::int64_t(c));
    }
    return out;
  }
  /// Finite and strictly increasing (strip centres, lags, times).
  void increasing(const std::vector<double>& v, const std::string& full) const {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k]) || (k > 0 && !(v[k] > v[k - 1])))
        fail(full, "is not finite and increasing");
  }

 private:
  std::string path_;
};
}  // namespace

RunFile read_run_file(const std::string& path) {
  RunFile out;
  out.path = path;
  const RunReader check(path);
  h5::Handle f = h5::open_file(path);
  const std::string format = f.has_attribute("format") ? f.read_string_attribute("format") : "";
  if (format != kRunFormat && format != kRunFormatV1)
    throw InputError(path + ": not an nlgran run file (attribute format is neither \"" + kRunFormat +
                     "\" nor \"" + kRunFormatV1 + "\")");
  const bool v1 = format == kRunFormatV1;
  out.geometry = f.read_string_attribute("geometry");
  out.scene_text = f.read_string_attribute("scene");
  if (f.has_attribute("version")) out.version = f.read_string_attribute("version");
  RunData& d = out.data;
  {
    h5::Handle r = f.open_group("run");
    auto attribute = [&](const char* name, double lo) {
      const double v = r.read_double_attribute(name);
      if (!(v >= lo && v < 9.2e18))
        throw InputError(path + ": attribute /run/" + std::string(name) + " is out of range");
      return v;
    };
    d.stats.steps = std::int64_t(attribute("steps", 0));
    d.stats.grains = std::int64_t(attribute("grains", 0));
    d.stats.dt = attribute("dt", 0);
    d.stats.simulated_time = attribute("simulated_time", 0);
    d.stats.wall_seconds = attribute("wall_seconds", 0);
    d.stats.threads = int(std::min(attribute("threads", 0), 1e6));
    d.stats.particle_steps_per_second = attribute("particle_steps_per_second", 0);
    if (r.has_attribute("measured_time")) d.stats.measured_time = attribute("measured_time", 0);
    if (r.has_attribute("engine")) d.stats.engine = r.read_string_attribute("engine");
  }
  if (f.has("profiles")) {
    h5::Handle p = f.open_group("profiles");
    if (!p.has("y")) throw InputError(path + ": missing dataset /profiles/y");
    d.profiles.y = p.read_doubles("y");
    check.increasing(d.profiles.y, "/profiles/y");
    const std::size_t n = d.profiles.y.size();
    for (const auto& name : p.children()) {
      if (name == "y" || ends_with(name, "_err") || ends_with(name, "_count")) continue;
      ProfileColumn col;
      if (!v1 && is_flag_column(name)) {  // 0/1, no error; its count is the diffusivity's
        col.value = check.exactly(p, "profiles", name, n, "strips");
        for (double v : col.value)
          if (v != 0 && v != 1) check.fail("/profiles/" + name, "holds a flag that is not 0 or 1");
        col.err.assign(n, 0.0);
        col.count = p.has("diffusivity_count") ? check.counts(p, "profiles", "diffusivity_count", n, "strips")
                                                : std::vector<std::int64_t>(n, 0);
        d.profiles.columns[name] = std::move(col);
        continue;
      }
      col.value = check.exactly(p, "profiles", name, n, "strips");
      col.err = check.exactly(p, "profiles", name + "_err", n, "strips");
      col.count = check.counts(p, "profiles", name + "_count", n, "strips");
      d.profiles.columns[name] = std::move(col);
    }
  }
  if (f.has("bulk")) {
    h5::Handle b = f.open_group("bulk");
    for (const auto& name : b.children()) {
      if (ends_with(name, "_err")) continue;
      ScalarWithError v;
      v.value = check.exactly(b, "bulk", name, 1, "(a scalar)")[0];
      if (b.has(name + "_err")) v.err = check.exactly(b, "bulk", name + "_err", 1, "(a scalar)")[0];
      d.bulk[name] = v;
    }
  }
  if (f.has("msd")) {
    h5::Handle m = f.open_group("msd");
    if (!m.has("t")) throw InputError(path + ": missing dataset /msd/t");
    d.msd.t = m.read_doubles("t");
    check.increasing(d.msd.t, "/msd/t");
    const std::size_t lags = d.msd.t.size();
    std::vector<std::size_t> dims;
    if (!m.has("value")) throw InputError(path + ": missing dataset /msd/value");
    d.msd.value = m.read_doubles("value", &dims);
    if (dims.size() != 2 || dims[1] != lags)
      check.fail("/msd/value", "must be [strips x " + std::to_string(lags) + " lags] (as /msd/t)");
    d.msd.strips = int(dims[0]);
    if (!d.profiles.y.empty() && lags > 0 && dims[0] != d.profiles.y.size())
      check.fail("/msd/value", "has " + std::to_string(dims[0]) + " strips for " +
                                   std::to_string(d.profiles.y.size()) + " in /profiles/y");
    d.msd.count = check.counts(m, "msd", "count", d.msd.value.size(), "MSD values");
    if (m.has("bulk_value")) d.msd.bulk_value = check.exactly(m, "msd", "bulk_value", lags, "lags");
    if (m.has("bulk_count")) d.msd.bulk_count = check.counts(m, "msd", "bulk_count", lags, "lags");
    if (m.has("alpha")) {
      d.msd.alpha = check.exactly(m, "msd", "alpha", d.msd.value.size(), "MSD values");
      d.msd.alpha_err = check.exactly(m, "msd", "alpha_err", d.msd.value.size(), "MSD values");
    }
  }
  if (f.has("steadiness")) {
    h5::Handle st = f.open_group("steadiness");
    d.steady = st.read_double_attribute("steady") != 0;
    for (const auto& attribute : st.attribute_names()) {
      if (!ends_with(attribute, "_change")) continue;
      const std::string n = attribute.substr(0, attribute.size() - 7);
      const std::string as = v1 && n == "mu" ? "mu_contact" : n;  // renamed in version 2
      SeriesTrend tr;
      tr.mean = st.read_double_attribute(n + "_mean");
      tr.change = st.read_double_attribute(n + "_change");
      tr.change_err = st.read_double_attribute(n + "_change_err");
      tr.steady = tr.within_errors();
      d.steadiness[as] = tr;
    }
  }
  if (f.has("series")) {
    h5::Handle s = f.open_group("series");
    const auto names = s.children();
    if (!names.empty()) {
      if (!s.has("t")) throw InputError(path + ": missing dataset /series/t");
      d.series["t"] = s.read_doubles("t");
      const std::size_t n = d.series["t"].size();
      for (const auto& name : names)
        if (name != "t")
          d.series[v1 && name == "mu" ? "mu_contact" : name] =
              check.exactly(s, "series", name, n, "times in /series/t");
    }
  }
  return out;
}

}  // namespace nlgran

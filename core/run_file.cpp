#include "core/run_file.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/h5_file.h"
#include "core/provenance.h"

namespace nlgran {

void write_file_header(h5::Handle& f, const std::string& format, const Scene& scene) {
  f.attribute("format", format);
  f.attribute("geometry", geometry_key(scene.geometry));
  f.attribute("scene", scene.source_text);
  f.attribute("name", scene.name);
  f.attribute("version", std::string(NLGRAN_VERSION));
  f.attribute("commit", std::string(build_commit()));
  f.attribute("command", command_line());
  f.attribute("date", utc_now());
}

void write_run_file(const std::string& path, const Scene& scene, const RunData& data) {
  write_atomically(path, "run file", [&](const std::string& tmp) {
    h5::Handle f = h5::create_file(tmp, path);
    write_file_header(f, kRunFormat, scene);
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
      std::string warnings;
      for (const auto& w : data.warnings) warnings += (warnings.empty() ? "" : "\n") + w;
      r.attribute("warnings", warnings);
    }
    {
      h5::Handle p = f.group("profiles");
      p.write("y", data.profiles.y);
      for (const auto& [name, col] : data.profiles.columns) {
        p.write(name, col.value);
        p.write(name + "_err", col.err);
        p.write(name + "_count", col.count);
      }
    }
    {
      h5::Handle m = f.group("msd");
      m.write("t", data.msd.t);
      const std::size_t rows = std::size_t(std::max(1, data.msd.strips));
      m.write("value", data.msd.value, rows);
      m.write("count", data.msd.count, rows);
      m.write("bulk_value", data.msd.bulk_value);
      m.write("bulk_count", data.msd.bulk_count);
      if (!data.msd.alpha.empty()) {
        m.write("alpha", data.msd.alpha, rows);
        m.write("alpha_err", data.msd.alpha_err, rows);
      }
    }
    if (!data.bulk.empty()) {
      h5::Handle b = f.group("bulk");
      for (const auto& [name, v] : data.bulk) {
        b.write_scalar(name, v.value);
        b.write_scalar(name + "_err", v.err);
      }
      for (const auto& [name, v] : data.diffusivity_window) b.attribute("diffusivity_" + name, v);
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
      for (const auto& [name, v] : data.series) s.write(name, v);
    }
    if (!data.trajectory_t.empty()) {
      h5::Handle t = f.group("trajectory");
      t.write("t", data.trajectory_t);
      t.write("x", data.trajectory_x, data.trajectory_t.size());
      t.write("y", data.trajectory_y, data.trajectory_t.size());
    }
    if (!data.event_t.empty()) {
      h5::Handle e = f.group("events");
      e.write("t", data.event_t);
      e.write("grain", data.event_grain);
      e.write("y", data.event_y);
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
  if (!f.has_attribute("format") || f.read_string_attribute("format") != kRunFormat)
    throw InputError(path + ": not an nlgran run file (attribute format != \"" + kRunFormat +
                     "\")");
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
      SeriesTrend tr;
      tr.mean = st.read_double_attribute(n + "_mean");
      tr.change = st.read_double_attribute(n + "_change");
      tr.change_err = st.read_double_attribute(n + "_change_err");
      tr.steady = tr.within_errors();
      d.steadiness[n] = tr;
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
        if (name != "t") d.series[name] = check.exactly(s, "series", name, n, "times in /series/t");
    }
  }
  return out;
}

}  // namespace nlgran

#include "core/run_file.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/h5_file.h"

namespace nlgran {

void write_file_header(h5::Handle& f, const std::string& format, const Scene& scene) {
  f.attribute("format", format);
  f.attribute("geometry", geometry_key(scene.geometry));
  f.attribute("scene", scene.source_text);
  f.attribute("name", scene.name);
  f.attribute("version", std::string(NLGRAN_VERSION));
}

void write_run_file(const std::string& path, const Scene& scene, const RunData& data) {
  write_atomically(path, "run file", [&](const std::string& tmp) {
    h5::Handle f = h5::create_file(tmp);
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
  });
}

RunFile read_run_file(const std::string& path) {
  RunFile out;
  out.path = path;
  h5::Handle f = h5::open_file(path);
  if (!f.has_attribute("format") || f.read_string_attribute("format") != kRunFormat)
    throw InputError(path + ": not an nlgran run file (attribute format != \"" + kRunFormat + "\")");
  out.geometry = f.read_string_attribute("geometry");
  out.scene_text = f.read_string_attribute("scene");
  RunData& d = out.data;
  {
    h5::Handle r = f.open_group("run");
    d.stats.steps = std::int64_t(r.read_double_attribute("steps"));
    d.stats.grains = std::int64_t(r.read_double_attribute("grains"));
    d.stats.dt = r.read_double_attribute("dt");
    d.stats.simulated_time = r.read_double_attribute("simulated_time");
    d.stats.wall_seconds = r.read_double_attribute("wall_seconds");
    d.stats.threads = int(r.read_double_attribute("threads"));
    d.stats.particle_steps_per_second = r.read_double_attribute("particle_steps_per_second");
    if (r.has_attribute("measured_time")) d.stats.measured_time = r.read_double_attribute("measured_time");
  }
  if (f.has("profiles")) {
    h5::Handle p = f.open_group("profiles");
    d.profiles.y = p.read_doubles("y");
    for (const auto& name : p.children()) {
      if (name == "y" || (name.size() > 4 && name.substr(name.size() - 4) == "_err")) continue;
      if (name.size() > 6 && name.substr(name.size() - 6) == "_count") continue;
      ProfileColumn col;
      col.value = p.read_doubles(name);
      if (col.value.size() != d.profiles.y.size())
        throw InputError(path + ": dataset /profiles/" + name + " has " + std::to_string(col.value.size()) +
                         " values for " + std::to_string(d.profiles.y.size()) + " strips");
      if (p.has(name + "_err")) col.err = p.read_doubles(name + "_err");
      if (p.has(name + "_count"))
        for (double c : p.read_doubles(name + "_count")) col.count.push_back(std::int64_t(c));
      d.profiles.columns[name] = std::move(col);
    }
  }
  if (f.has("bulk")) {
    h5::Handle b = f.open_group("bulk");
    for (const auto& name : b.children()) {
      if (name.size() > 4 && name.substr(name.size() - 4) == "_err") continue;
      ScalarWithError v;
      v.value = b.read_scalar(name);
      if (b.has(name + "_err")) v.err = b.read_scalar(name + "_err");
      d.bulk[name] = v;
    }
  }
  if (f.has("msd")) {
    h5::Handle m = f.open_group("msd");
    d.msd.t = m.read_doubles("t");
    std::vector<std::size_t> dims;
    d.msd.value = m.read_doubles("value", &dims);
    d.msd.strips = dims.size() == 2 ? int(dims[0]) : 1;
    for (double c : m.read_doubles("count")) d.msd.count.push_back(std::int64_t(c));
    if (m.has("bulk_value")) d.msd.bulk_value = m.read_doubles("bulk_value");
  }
  if (f.has("series")) {
    h5::Handle s = f.open_group("series");
    for (const auto& name : s.children()) d.series[name] = s.read_doubles(name);
  }
  return out;
}

}  // namespace nlgran

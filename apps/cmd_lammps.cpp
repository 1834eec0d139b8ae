// nlgran export-lammps SCENE.toml -o DIR   and   nlgran import-lammps DIR [--scene SCENE.toml] -o RUN.h5
#include <cstdio>
#include <memory>

#include "apps/commands.h"
#include "apps/configuration_file.h"
#include "apps/lammps_bridge.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/scene.h"

namespace nlgran::apps {

namespace {
struct ExportOptions {
  std::string scene, output;
  int threads = 0;
  bool quiet = false;
  std::vector<std::string> set;
};
struct ImportOptions {
  std::string dir, scene, output;
  bool quiet = false;
};
struct ConfigOptions {
  std::string run, format = "lammps-data", output;
  long frame = -1;
  bool quiet = false;
};
}  // namespace

void add_lammps_commands(CLI::App& app, Action& action) {
  auto eo = std::make_shared<ExportOptions>();
  CLI::App* ex = app.add_subcommand("export-lammps", "Write a LAMMPS case of a scene, from nlgran's compacted packing");
  ex->add_option("scene", eo->scene, "Scene file (TOML): any geometry, the linear or the Hertz law")->required()->check(CLI::ExistingFile);
  ex->add_option("-o,--output", eo->output, "Folder of the case: data.lammps, in.lammps, steps.txt, scene.toml, job.slurm")->required();
  ex->add_option("--threads", eo->threads, "Threads for nlgran's packing and compaction (default: all cores)")
      ->check(CLI::Range(1, max_threads()));
  ex->add_flag("-q,--quiet", eo->quiet, "Print nothing on success");
  add_set_option(ex, eo->set);
  ex->footer("Then: cd DIR && mpirun -np N lmp -in in.lammps, and nlgran import-lammps DIR -o RUN.h5");
  ex->callback([eo, &action] {
    action = [eo] {
      const Scene scene = read_scene(eo->scene, SceneNeeds{}, eo->set);
      check_output_path(eo->output, "LAMMPS case", OutputKind::directory, {eo->scene});
      const LammpsExport e = export_lammps(scene, eo->output, eo->threads > 0 ? eo->threads : max_threads());
      if (!eo->quiet)
        std::printf("%s: %zu grains, dt %.6g, %lld warm-up + %lld measured steps, %lld dumps, LAMMPS tsuji e' = %.6f -> %s\n"
                    "run: cd %s && mpirun -np 2 lmp -in in.lammps\n",
                    scene.name.c_str(), e.grains, e.dt, (long long)e.warmup_steps, (long long)e.measured_steps,
                    (long long)e.dump_steps, e.lammps_restitution, eo->output.c_str(), eo->output.c_str());
      return 0;
    };
  });

  auto io = std::make_shared<ImportOptions>();
  CLI::App* im = app.add_subcommand("import-lammps", "Measure a LAMMPS run of an exported case with nlgran's measurements");
  im->add_option("dir", io->dir, "The case folder, after LAMMPS ran in it")->required()->check(CLI::ExistingDirectory);
  im->add_option("--scene", io->scene, "The scene it was exported from (default: DIR/scene.toml)");
  im->add_option("-o,--output", io->output, "Run file (HDF5), /run attribute engine = \"lammps\"")->required();
  im->add_flag("-q,--quiet", io->quiet, "Print nothing on success");
  im->callback([io, &action] {
    action = [io] {
      const std::string scene_path = io->scene.empty() ? io->dir + "/scene.toml" : io->scene;
      const Scene scene = read_scene(scene_path, SceneNeeds{});
      check_output_path(io->output, "run file", OutputKind::file, {scene_path});
      import_lammps(io->dir, scene, io->output);
      if (!io->quiet) std::printf("%s: LAMMPS run measured -> %s\n", scene.name.c_str(), io->output.c_str());
      return 0;
    };
  });

  auto co = std::make_shared<ConfigOptions>();
  CLI::App* cf = app.add_subcommand("export-config", "Write a configuration of a run's trajectory for LAMMPS or OVITO");
  cf->add_option("run", co->run, "Run file with trajectory frames (measure.trajectory_every > 0), or a LAMMPS data file")
      ->required()
      ->check(CLI::ExistingFile);
  cf->add_option("--format", co->format, "lammps-data (atom_style sphere; types 1 flowing, 2 bottom wall, 3 top wall) "
                                         "or xyz (extended XYZ)")
      ->check(CLI::IsMember({"lammps-data", "xyz"}));
  cf->add_option("--frame", co->frame, "Trajectory frame: 0 the first, -1 the last (default)");
  cf->add_option("-o,--output", co->output, "The file to write")->required();
  cf->add_flag("-q,--quiet", co->quiet, "Print nothing on success");
  cf->footer("A written data file is what run.initial = \"FILE\" starts a scene from.");
  cf->callback([co, &action] {
    action = [co] {
      check_output_path(co->output, "configuration", OutputKind::file, {co->run});
      const dem::Configuration c = read_configuration(co->run, co->frame);
      const bool periodic = c.count(dem::Configuration::flowing) == c.size() && c.height > 0;
      const std::string text = co->format == "xyz" ? extended_xyz(c, periodic)
                                                   : lammps_data(c, periodic, "nlgran " NLGRAN_VERSION " configuration: " + c.source);
      write_text_file(co->output, "configuration", text);
      if (!co->quiet) std::printf("%s: %zu grains -> %s\n", c.source.c_str(), c.size(), co->output.c_str());
      return 0;
    };
  });
}

}  // namespace nlgran::apps

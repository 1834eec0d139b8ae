// nlgran scene --template GEOMETRY: a commented scene to start from, on standard output.
#include <cstdio>

#include "apps/commands.h"
#include "core/error.h"
#include "core/scene.h"

namespace nlgran::apps {

void add_scene_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("scene", "Print a commented scene for a geometry, to edit and run");
  auto geometry = std::make_shared<std::string>();
  cmd->add_option("--template", *geometry,
                  "plane_shear, plane_shear_gravity, poiseuille, inclined_plane (or PS, PSG, PF, IP)")
      ->required();
  cmd->footer("Example: nlgran scene --template PSG > my-psg.toml && nlgran run my-psg.toml -o run.h5");
  cmd->callback([&action, geometry] {
    action = [geometry] {
      const std::string text = scene_template(*geometry);
      if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
        throw InputError("standard output: cannot write the template");
      return 0;
    };
  });
}

}  // namespace nlgran::apps

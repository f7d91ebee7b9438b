// `cogil perceive --rgb PNG --depth PNG --camera JSON`: the objects a camera frame shows, found by
// colour (Appendix A, eqs 11-18; perception/objects.h), in the robot base frame.
#include <cstdio>

#include "apps/cli/common.h"
#include "core/files.h"
#include "perception/objects.h"

namespace cogil::cli {

void add_perceive_command(CLI::App& app) {
  struct Options {
    std::string rgb, depth, camera;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("perceive", "Find the coloured objects of an RGB-D frame (eqs 11-18)");
  cmd->add_option("--rgb", options->rgb, "Colour PNG")->required();
  cmd->add_option("--depth", options->depth, "16-bit depth PNG, mm along the view")->required();
  cmd->add_option("--camera", options->camera, "Camera JSON (as `cogil render` writes)")
      ->required();
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    const Camera camera = read_camera(options->camera);
    const RgbdFrame frame = read_frame(options->rgb, options->depth);
    const std::vector<SeenObject> seen = perceive(frame, camera, {}, options->rgb);
    if (options->json) {
      Json objects = Json::array();
      for (const SeenObject& o : seen) objects.push_back(to_json(o));
      return print_json({{"objects", objects}});
    }
    if (seen.empty()) std::cout << "no coloured object in view\n";
    for (const SeenObject& o : seen) {
      std::printf("%-7s at {%.1f, %.1f, %.1f} cm, size {%.1f, %.1f, %.1f} cm (%d pixels)\n",
                  o.color.c_str(), o.position.x(), o.position.y(), o.position.z(), o.size.x(),
                  o.size.y(), o.size.z(), o.pixels);
    }
  });
}

}  // namespace cogil::cli

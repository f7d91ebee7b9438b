// `cogil render --scene FILE --out DIR`: the camera's RGB-D view of a scene (perception/render.h)
// as DIR/rgb.png, DIR/depth.png (16-bit mm) and DIR/camera.json, the input of `cogil perceive`.
#include <filesystem>
#include <fstream>

#include "apps/cli/common.h"
#include "core/files.h"
#include "perception/objects.h"

namespace cogil::cli {

void add_render_command(CLI::App& app) {
  struct Options {
    std::string scene, out, camera;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("render", "A camera's RGB-D view of a scene (PNG files)");
  cmd->add_option("--scene", options->scene, "Scene JSON")->required();
  cmd->add_option("--out", options->out, "Folder for rgb.png, depth.png, camera.json")->required();
  cmd->add_option("--camera", options->camera, "Camera JSON (default: above and behind the hands)");
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    const Scene scene = read_scene(options->scene);
    const Camera camera = options->camera.empty() ? default_camera() : read_camera(options->camera);
    const RgbdFrame frame = render(scene, camera);
    std::filesystem::create_directories(options->out);
    const std::string rgb = options->out + "/rgb.png", depth = options->out + "/depth.png",
                      json = options->out + "/camera.json";
    write_frame(frame, rgb, depth);
    std::ofstream(json) << to_json(camera).dump(2) << "\n";
    if (options->json) return print_json({{"rgb", rgb}, {"depth", depth}, {"camera", json}});
    std::cout << "wrote " << rgb << ", " << depth << " (mm), " << json << "\n";
  });
}

}  // namespace cogil::cli

// Renders one frame of a scene into memory with libmorphox and writes it as a float EXR:
//
//   render_frame SCENE FRAME OUT.exr [KEY=VALUE …]
//
// Prints the frame's size and its mean alpha. The EXR holds the same bytes `morphox render
// SCENE --frames FRAME --set output.depth=float` writes for that frame, which the
// `api_example` test checks.
#include <morphox/morphox.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s SCENE FRAME OUT.exr [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  try {
    morphox::LoadOptions options;
    for (int i = 4; i < argc; ++i) options.overrides.emplace_back(argv[i]);
    const morphox::Scene scene = morphox::load_scene(argv[1], options);
    const morphox::Shot shot = morphox::prepare(scene);
    const int frame = std::atoi(argv[2]);
    const morphox::Image image = shot.render(frame);

    double alpha = 0.0;
    const std::span<const float> pixels = image.pixels();
    for (std::size_t i = 3; i < pixels.size(); i += 4) alpha += pixels[i];
    std::printf("frame %d: %d x %d, mean alpha %.6f\n", frame, image.width(), image.height(),
                pixels.empty() ? 0.0 : alpha / double(pixels.size() / 4));

    morphox::FrameWriteSettings write;
    write.depth = morphox::OutputDepth::float32;
    write.fps = scene.timeline.fps;
    write.compression = scene.output.compression;
    morphox::write_frame(image, argv[3], write);
    return 0;
  } catch (const morphox::SceneError& e) {
    for (const morphox::Diagnostic& d : e.diagnostics()) {
      std::fprintf(stderr, "%s\n", morphox::format_diagnostic(d).c_str());
    }
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_frame: %s\n", e.what());
    return 1;
  }
}

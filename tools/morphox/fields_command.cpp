// `morphox fields`: one image per cage coordinate (or a sheet of all of them), viridis over
// [0, 1] with the cage drawn over it — the seed's coordinate figures. For green, the n φ images
// are followed by n ψ images (index n + j = edge j) in a diverging map over ±psi-range px.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "morphox/fields.h"
#include "morphox/frames.h"
#include "morphox/image_file.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"

namespace morphox::cli {
namespace {

struct FieldsOptions {
  std::string scene;
  std::string output;
  bool sheet = false;
  double scale = 1.0;
  int columns = 0;
  double psi_range = 0.0;              // 0: the largest |ψ| sampled
  std::vector<std::string> overrides;  // --set KEY=VALUE
};

int run_fields(const FieldsOptions& o) {
  std::optional<Scene> scene = load_single_image_scene_or_report(o.scene, o.overrides, "fields");
  if (!scene) return kExitUsage;
  if (!is_writable_image_path(o.output)) {
    print_error("-o " + o.output + ": unsupported image extension");
    return kExitUsage;
  }
  if (!o.sheet && !has_frame_placeholder(o.output)) {
    print_error("-o " + o.output + ": needs a '#' (or %04d) placeholder for the vertex index");
    return kExitUsage;
  }
  try {
    const CoordinateFieldGrid grid = sample_coordinate_fields(*scene, o.scale);
    const double psi_range = psi_colour_range(grid, o.psi_range);
    if (grid.method == CoordinateMethod::green) {
      // The ψ colour scale is not in the images: say what it is.
      std::fprintf(stderr, "morphox: psi colour map: -%.6g px blue, 0 white, +%.6g px red\n",
                   psi_range, psi_range);
    }
    FrameWriteSettings settings;
    const std::filesystem::path folder = std::filesystem::path(o.output).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
    if (o.sheet) {
      const std::string path = has_frame_placeholder(o.output) ? frame_path(o.output, 0) : o.output;
      write_frame(coordinate_field_sheet(grid, scene->cage, o.columns, psi_range), path, settings);
      std::printf("%s\n", path.c_str());
      return kExitOk;
    }
    for (std::size_t i = 0; i < grid.field_count; ++i) {
      const std::string path = frame_path(o.output, int(i));
      write_frame(coordinate_field_image(grid, scene->cage, i, psi_range), path, settings);
      std::printf("%s\n", path.c_str());
    }
  } catch (const std::exception& e) {
    print_failure("writing the coordinate fields of '" + scene->file + "' to '" + o.output + "'",
                  e);
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

Command add_fields_command(CLI::App& app) {
  auto options = std::make_shared<FieldsOptions>();
  CLI::App* sub = app.add_subcommand(
      "fields",
      "Write an image of each cage coordinate over the image (green: each phi, then each psi)");
  sub->add_option("SCENE", options->scene, "Scene file ('-' = standard input)")->required();
  sub->add_option("-o,--output", options->output,
                  "Output path; each '#' is a digit of the field index: vertex i (0-based, user "
                  "order); green: phi_i at i, psi_j of edge j at n + j")
      ->required();
  sub->add_flag("--sheet", options->sheet, "One grid image of all coordinates instead");
  sub->add_option("--scale", options->scale, "Image size relative to the source (default 1)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--columns", options->columns, "Sheet columns (default ⌈√n⌉)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--psi-range", options->psi_range,
                  "green: psi values mapped to the ends of the colour map, in px (default: the "
                  "largest |psi| sampled)")
      ->check(CLI::PositiveNumber);
  add_set_option(*sub, options->overrides);
  return [options] { return run_fields(*options); };
}

}  // namespace morphox::cli

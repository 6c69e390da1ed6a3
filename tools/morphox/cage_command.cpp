// `morphox cage IMAGE`: traces a cage from the image's alpha (trace_cage, morphox/trace.h).

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "morphox/errors.h"
#include "morphox/image_file.h"
#include "morphox/preview.h"
#include "morphox/trace.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"
#include "tools/morphox/signals.h"

namespace morphox::cli {
namespace {

struct CageOptions {
  std::string image;
  TraceOptions trace;
  std::string output;    // -o FILE; empty = standard output
  bool yaml = false;     // a `cage: [...]` line instead of "x y" lines
  std::string preview;   // --preview PNG
  bool verbose = false;  // -v: each step as it starts
};

std::string cage_text(const TracedCage& cage, const CageOptions& o) {
  std::ostringstream out;
  if (o.yaml) return "cage: " + cage_points_text(cage.vertices) + "\n";
  out << "# cage traced from " << o.image << ": " << cage.vertices.size() << " vertices, margin "
      << exact_number(o.trace.margin) << " px, tolerance " << exact_number(cage.tolerance)
      << " px, shortest edge " << exact_number(cage.shortest_edge) << " px\n";
  for (const Vec2& v : cage.vertices) out << exact_number(v.x) << " " << exact_number(v.y) << "\n";
  return out.str();
}

int run_cage(const CageOptions& o) {
  Image source;
  TracedCage cage;
  TraceOptions trace = o.trace;
  trace.cancel = &install_cancel_handlers();
  if (!trace_image_or_report(o.image, trace, source, cage, step_reporter(o.verbose))) {
    return kExitUsage;
  }
  const std::string text = cage_text(cage, o);
  if (o.output.empty()) {
    std::cout << text;
  } else if (!write_text_or_report(o.output, text)) {
    return kExitFailure;
  }
  if (!o.preview.empty()) {
    try {
      write_frame(cage_preview(read_image(o.image), cage.vertices), o.preview);
    } catch (const ImageIoError& e) {
      print_error(e.what());
      return kExitFailure;
    }
  }
  std::cerr << "morphox: traced " << cage.vertices.size() << " vertices around "
            << cage.visible_pixels << " visible pixels (" << cage.shapes << " shape(s), "
            << cage.bridges << " bridge(s)); tolerance " << exact_number(cage.tolerance)
            << " px, shortest edge " << exact_number(cage.shortest_edge)
            << " px (none can be under " << exact_number(cage.min_edge) << " px)\n";
  return kExitOk;
}

}  // namespace

Command add_cage_command(CLI::App& app) {
  auto o = std::make_shared<CageOptions>();
  CLI::App* sub = app.add_subcommand(
      "cage",
      "Trace a cage from an image's alpha (a simple polygon; no edge shorter than 1 px, or half "
      "the tolerance up to 4 px)");
  sub->add_option("image", o->image, "Image to trace (any format OpenImageIO reads)")->required();
  sub->add_option("--alpha", o->trace.alpha,
                  "Trace pixels with alpha above this (default: any pixel visible in 8 bits)");
  sub->add_option("--margin", o->trace.margin, "Clearance around the visible pixels, px")
      ->capture_default_str();
  auto* vertices = sub->add_option("--vertices", o->trace.vertices, "Exactly this many vertices");
  sub->add_option("--tolerance", o->trace.tolerance,
                  "Fewest vertices keeping the cage within this of the grown outline, px")
      ->capture_default_str()
      ->excludes(vertices);
  sub->add_flag("--largest", o->trace.largest, "Trace only the largest shape (else all, bridged)");
  sub->add_option("-o,--output", o->output,
                  "Write the cage here (\"x y\" lines, as coords --cage; - = standard output)");
  sub->add_flag("--yaml", o->yaml, "Print a 'cage: [...]' line for a scene instead");
  sub->add_option("--preview", o->preview, "Also draw the cage, vertices numbered, over the image");
  sub->add_flag("-v,--verbose", o->verbose, "Print each step (reading, tracing) as it starts");
  return [o] { return run_cage(*o); };
}

}  // namespace morphox::cli

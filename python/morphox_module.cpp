// The `morphox` Python module (docs/python.md): scenes from files, text or dicts, prepared
// shots rendered into numpy arrays or written to files, tracing, coordinates, verification.
// Built on the public API alone (include/morphox/); the GIL is released while the library works.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "morphox/morphox.h"
#include "python/conversions.h"
#include "python/interruptible.h"

namespace morphox::python {
namespace {

namespace fs = std::filesystem;

// A scene and what it was loaded from, so that set() can load it again with one more override
// and to_dict() can give the document: a file's or a string's text, or a dict's value.
struct PyScene {
  std::optional<std::string> text;  // load, loads
  SceneValue value;                 // from_dict
  std::string origin;               // the file's path, loads' origin, "<dict>"
  fs::path base_dir;                // from_dict: what relative paths resolve against
  std::vector<std::string> overrides;
  Scene scene;

  Scene load(const std::vector<std::string>& with) const {
    LoadOptions options;
    options.overrides = with;
    if (text) return load_scene_string(*text, origin, options);
    return load_scene_value(value, origin, base_dir, options);
  }

  // The folder the document's relative paths resolve against.
  fs::path document_folder() const {
    if (!text) return base_dir;
    const fs::path parent = fs::path(origin).parent_path();
    return parent.empty() ? fs::path(".") : parent;
  }

  SceneValue document() const {
    const SceneValue parsed = text ? parse_scene_value(*text, origin) : value;
    return resolved_scene_value(parsed, fs::absolute(document_folder()), overrides);
  }
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    load_scene(path);  // throws the command line's SceneError ("cannot read the scene file")
  }
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The GIL is released while loading: a traced cage reads and traces its image.
PyScene load_path(const fs::path& path) {
  py::gil_scoped_release release;
  PyScene s;
  s.text = read_text(path);
  s.origin = path.string();
  s.scene = s.load({});
  return s;
}

PyScene load_text(const std::string& text, const std::string& origin) {
  py::gil_scoped_release release;
  PyScene s;
  s.text = text;
  s.origin = origin;
  s.scene = s.load({});
  return s;
}

PyScene from_dict(py::handle dict, std::optional<fs::path> base) {
  if (!py::isinstance<py::dict>(dict)) {
    throw py::type_error("Scene.from_dict: expected a dict, got " +
                         py::repr(py::type::of(dict)).cast<std::string>());
  }
  PyScene s;
  s.value = scene_value_of(dict);
  s.origin = "<dict>";
  s.base_dir = fs::absolute(base ? *base : fs::current_path()).lexically_normal();
  py::gil_scoped_release release;
  s.scene = s.load({});
  return s;
}

void set_field(PyScene& s, const std::string& key, py::handle value) {
  // Text is YAML text, as after `--set KEY=`; any other value is written as YAML.
  std::string text = py::isinstance<py::str>(value)
                         ? value.cast<std::string>()
                         : format_scene_value(scene_value_of(value, key));
  if (!py::isinstance<py::str>(value) && text.ends_with('\n')) text.pop_back();
  std::vector<std::string> overrides = s.overrides;
  overrides.push_back(key + "=" + text);
  Scene scene;
  {
    py::gil_scoped_release release;
    scene = s.load(overrides);  // throws SceneError, leaving the scene as it was
  }
  s.overrides = std::move(overrides);
  s.scene = std::move(scene);
}

std::string_view phase_name(PreparePhase phase) {
  switch (phase) {
    case PreparePhase::reading_image:
      return "reading_image";
    case PreparePhase::building_mesh:
      return "building_mesh";
    case PreparePhase::computing_coordinates:
      return "computing_coordinates";
    case PreparePhase::done:
      return "done";
  }
  return "";
}

Shot prepare_scene(const PyScene& s, int threads, std::optional<std::uint64_t> memory_limit,
                   std::optional<py::function> progress, std::optional<fs::path> cache) {
  if (threads < 0) throw py::value_error("threads must be 0 (all cores) or more");
  if (memory_limit && *memory_limit == 0) {
    throw py::value_error("memory_limit must be a number of bytes > 0 (None = the default)");
  }
  std::atomic<bool> cancel = false;
  EventQueue<PreparePhase> phases;
  PrepareOptions options;
  options.threads = threads;
  options.memory_limit = memory_limit.value_or(0);
  if (cache) options.cache_dir = *cache;
  options.cancel = &cancel;
  if (progress) options.on_phase = [&](PreparePhase phase) { phases.push(phase); };
  const Scene& scene = s.scene;
  return run_interruptible([&] { return prepare(scene, options); }, cancel,
                           [&] {
                             if (!progress) return;
                             for (const PreparePhase phase : phases.take())
                               (*progress)(phase_name(phase));
                           });
}

std::vector<int> frames_of(const Shot& shot, py::handle frames) {
  if (frames.is_none()) return shot.frames();
  if (py::isinstance<py::str>(frames)) return parse_frames(frames.cast<std::string>());
  if (py::isinstance<py::int_>(frames)) return {frames.cast<int>()};
  return frames.cast<std::vector<int>>();
}

// The frame (or one layer of it) without the GIL, stopped within a band of rows by Ctrl-C.
Image render_image(const Shot& shot, int frame, const std::string& layer) {
  std::atomic<bool> cancel = false;
  return run_interruptible(
      [&] {
        return layer.empty() ? shot.render(frame, &cancel)
                             : shot.render_layer(frame, layer, &cancel);
      },
      cancel, {});
}

// The frame's data passes as arrays named as the scene names passes: st (H, W, 2),
// coverage (H, W), motion (H, W, 2); a shot's layers' as `<layer>.st` and so on.
py::dict pass_arrays(const Shot& shot, int frame, const std::vector<std::string>& wanted,
                     const std::string& layer) {
  for (const std::string& name : wanted) {
    if (name != "rgba" && name != "st" && name != "coverage" && name != "motion") {
      throw py::value_error("passes: '" + name + "' is not rgba, st, coverage or motion");
    }
  }
  auto wants = [&](std::string_view name) {
    return std::find(wanted.begin(), wanted.end(), name) != wanted.end();
  };
  py::dict out;
  if (wants("rgba")) out["rgba"] = image_array(render_image(shot, frame, layer));
  if (!wants("st") && !wants("coverage") && !wants("motion")) return out;
  if (!layer.empty()) {
    const std::vector<std::string> names = shot.layers();
    if (std::find(names.begin(), names.end(), layer) == names.end()) {
      throw py::value_error("the shot has no layer named '" + layer + "'");
    }
  }
  std::atomic<bool> cancel = false;
  FramePlanes planes =
      run_interruptible([&] { return shot.render_passes(frame, &cancel); }, cancel, {});
  for (PassPlane& plane : planes.planes) {
    // "st", "body.st": the layer's name before the last dot.
    const std::size_t dot = plane.layer.rfind('.');
    const std::string owner = dot == std::string::npos ? "" : plane.layer.substr(0, dot);
    std::string pass = dot == std::string::npos ? plane.layer : plane.layer.substr(dot + 1);
    if (pass == "forward") pass = "motion";
    if (!wants(pass) || (!layer.empty() && owner != layer)) continue;
    const std::string key = layer.empty() && !owner.empty() ? owner + "." + pass : pass;
    std::vector<py::ssize_t> shape{planes.height, planes.width};
    if (plane.channels.size() > 1) shape.push_back(py::ssize_t(plane.channels.size()));
    out[py::str(key)] = array_owning<float>(std::move(plane.values), shape);
  }
  return out;
}

py::object render(const Shot& shot, int frame, std::optional<std::vector<std::string>> passes,
                  std::optional<std::string> layer_arg) {
  const std::string layer = layer_arg.value_or("");
  if (passes) return pass_arrays(shot, frame, *passes, layer);
  return image_array(render_image(shot, frame, layer));
}

py::dict frame_done_dict(const FrameDone& f) {
  py::dict d;
  d["frame"] = f.frame;
  d["done"] = f.done;
  d["total"] = f.total;
  d["seconds"] = f.seconds;
  d["render_seconds"] = f.render_seconds;
  d["encode_seconds"] = f.encode_seconds;
  d["skipped"] = f.skipped;
  return d;
}

// Why `count` frames cannot be written to `pattern` (output_problem), raised as the command
// line reports it: the scene's output.path as a SceneError at that field, a path given here as
// a ValueError (not an image path, no frame number) or an OSError (its folder).
void check_pattern(const Shot& shot, const std::string& pattern, bool given,
                   const std::vector<int>& frames) {
  if (pattern.empty()) {
    throw py::value_error("no output path: give output.path in the scene or path=");
  }
  if (given && !is_writable_image_path(pattern)) {
    throw py::value_error("path '" + pattern + "' is not a .png, .exr, .tif or .jpg path");
  }
  const std::string problem =
      output_problem(pattern, frames.size(), frames.empty() ? 0 : frames.front());
  if (problem.empty()) return;
  const Scene& scene = shot.scene();
  if (!given) {
    raise_scene_error({Diagnostic{scene.file, location_of(scene, "output.path"),
                                  "output.path: '" + pattern + "' " + problem, "output.path"}});
  }
  if (frames.size() > 1 && !has_frame_placeholder(pattern)) {
    throw py::value_error("path '" + pattern + "' " + problem);
  }
  raise_os_error("'" + pattern + "' " + problem);  // its folder: named first, in quotes
}

py::dict write_frames(const Shot& shot, py::handle frames_arg, std::optional<std::string> path,
                      bool overwrite, bool skip_existing, std::optional<std::string> layer,
                      std::optional<py::function> progress) {
  if (overwrite && skip_existing) {
    throw py::value_error("overwrite and skip_existing exclude each other");
  }
  const std::vector<int> frames = frames_of(shot, frames_arg);
  const std::string pattern = path ? *path : shot.scene().output.path;
  check_pattern(shot, pattern, path.has_value(), frames);
  std::atomic<bool> cancel = false;
  EventQueue<FrameDone> done;
  SequenceOptions options;
  options.existing = overwrite       ? ExistingFiles::overwrite
                     : skip_existing ? ExistingFiles::skip
                                     : ExistingFiles::refuse;
  options.cancel = &cancel;
  options.layer = layer.value_or("");
  if (progress) options.on_frame_done = [&](const FrameDone& f) { done.push(f); };
  SequenceReport report;
  try {
    report =
        run_interruptible([&] { return render_sequence(shot, frames, pattern, options); }, cancel,
                          [&] {
                            if (!progress) return;
                            for (const FrameDone& f : done.take()) (*progress)(frame_done_dict(f));
                          });
  } catch (const py::error_already_set&) {
    throw;
  } catch (const SceneError&) {
    throw;
  } catch (const ExistingOutputsError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // The first frame that failed, named with its file: "frame 3 ('out/f.0003.png'): …".
    raise_os_error(e.what());
  }
  py::dict d;
  d["rendered"] = report.rendered;
  d["skipped"] = report.skipped;
  d["seconds"] = report.seconds;
  d["render_seconds"] = report.render_seconds;
  d["encode_seconds"] = report.encode_seconds;
  return d;
}

py::dict canvas_dict(const Shot& shot) {
  const Canvas c = shot.canvas();
  py::dict d;
  d["width"] = c.width;
  d["height"] = c.height;
  d["offset"] = py::make_tuple(c.offset.x, c.offset.y);
  d["origin"] = py::make_tuple(c.origin.x, c.origin.y);
  return d;
}

py::dict report_dict(const Shot& shot) {
  const PrepareReport& r = shot.report();
  py::dict d;
  d["seconds"] = r.seconds;
  d["trace_seconds"] = r.times.trace;
  d["image_seconds"] = r.times.read;
  d["mesh_seconds"] = r.times.mesh;
  d["coordinates_seconds"] = r.times.coordinates;
  d["cache_used"] = r.cache_used;
  d["cache_lookup"] = cache_lookup_name(r.cache_lookup);
  d["mesh_vertices"] = r.mesh_vertices;
  d["mesh_triangles"] = r.mesh_triangles;
  d["table_bytes"] = r.table_bytes;
  d["estimated_bytes"] = r.estimated_bytes;
  d["memory_limit"] = r.memory_limit;
  return d;
}

py::dict verify_shot(const Shot& shot, int frame, double tolerance) {
  FrameVerification v;
  {
    py::gil_scoped_release release;
    v = verify(shot, frame);
  }
  py::dict d;
  d["frame"] = frame;
  d["pixels"] = v.pixels;
  d["max_px"] = v.max_px;
  d["median_px"] = v.median_px;
  d["tolerance_px"] = tolerance;
  d["pass"] = v.max_px < tolerance;
  return d;
}

py::array_t<double> points_array(const std::vector<Vec2>& points) {
  std::vector<double> xy;
  xy.reserve(points.size() * 2);
  for (const Vec2& p : points) xy.insert(xy.end(), {p.x, p.y});
  return array_owning<double>(std::move(xy), {py::ssize_t(points.size()), 2});
}

py::array_t<double> trace(py::handle image, double margin, std::optional<int> vertices,
                          double tolerance, std::optional<double> alpha, bool largest) {
  TraceOptions options;
  options.margin = margin;
  options.vertices = vertices;
  options.tolerance = tolerance;
  if (alpha) options.alpha = *alpha;
  options.largest = largest;
  TracedCage cage;
  if (py::isinstance<py::str>(image) || py::hasattr(image, "__fspath__")) {
    const fs::path path = image.cast<fs::path>();
    py::gil_scoped_release release;
    cage = trace_cage(read_alpha(path), options);
  } else {
    const Image source = image_of(image);
    py::gil_scoped_release release;
    cage = trace_cage(source, options);
  }
  return points_array(cage.vertices);
}

py::array_t<double> coordinates(const std::string& method, py::handle cage_arg,
                                py::handle points_arg, std::vector<int> open_edges, double spacing,
                                double tolerance) {
  CoordinateSpec spec;
  const std::optional<CoordinateMethod> m = coordinate_method_named(method);
  if (!m)
    throw py::value_error("method: expected mean-value, harmonic or green, got '" + method + "'");
  spec.method = *m;
  spec.cage = points_of(cage_arg, "cage");
  spec.green_open_edges = std::move(open_edges);
  spec.mesh.spacing = spacing;
  spec.mesh.tolerance = tolerance;
  const std::vector<Vec2> points = points_of(points_arg, "points");
  std::vector<double> values;
  std::size_t n = 0;
  {
    py::gil_scoped_release release;
    const CoordinateField field(spec);
    n = field.size();
    values.resize(points.size() * n);
    for (std::size_t i = 0; i < points.size(); ++i) {
      field.evaluate(points[i], std::span<double>(values.data() + i * n, n));
    }
  }
  return array_owning<double>(std::move(values), {py::ssize_t(points.size()), py::ssize_t(n)});
}

OutputDepth depth_named(const std::string& name) {
  for (const OutputDepth d :
       {OutputDepth::uint8, OutputDepth::uint16, OutputDepth::half, OutputDepth::float32}) {
    if (spelling(d) == name) return d;
  }
  throw py::value_error("depth: expected 8, 16, half or float, got '" + name + "'");
}

// The C++ render's own time, for tools/bench/python_render.py: `repeats` calls of
// shot.render(frame) timed around the call alone, in seconds.
std::vector<double> time_render(const Shot& shot, int frame, int repeats) {
  py::gil_scoped_release release;
  std::vector<double> seconds;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const Image image = shot.render(frame);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return seconds;
}

}  // namespace
}  // namespace morphox::python

PYBIND11_MODULE(morphox, m) {
  using namespace morphox;
  using namespace morphox::python;
  m.doc() =
      "Animate a 2D image with a keyframed polygon cage: scenes from files, text or dicts, "
      "frames rendered into numpy arrays (docs/python.md).";
  m.attr("__version__") = version();
  register_errors(m);

  m.def("load", &load_path, py::arg("path"),
        "Loads the YAML scene at `path` (relative paths against its folder). Raises "
        "SceneError.");
  m.def("loads", &load_text, py::arg("text"), py::arg("origin") = "<string>",
        "Loads a scene from YAML text; `origin` names it in diagnostics and its folder is "
        "where relative paths resolve (the working directory when it has none).");

  py::class_<PyScene>(m, "Scene", "A loaded, checked scene (docs/scene-format.md).")
      .def_static("from_dict", &from_dict, py::arg("d"), py::arg("base") = py::none(),
                  "A scene from the YAML structure as dicts, lists, str, int, float, bool and "
                  "None; relative paths resolve against `base` (default: the working "
                  "directory). Diagnostics have file '<dict>', no line and the field's path.")
      .def("set", &set_field, py::arg("key"), py::arg("value"),
           "Overrides a field as `--set KEY=VALUE` does: `key` a dotted path "
           "(timeline.keys[1].frame), `value` YAML text (a str) or any scene value. Raises "
           "SceneError and leaves the scene unchanged when the result is invalid.")
      .def(
          "to_dict", [](const PyScene& s) { return python_of(s.document()); },
          "The scene's document (overrides applied, relative paths made absolute) as dicts "
          "and lists: Scene.from_dict(scene.to_dict()) loads the same scene.")
      .def(
          "to_yaml", [](const PyScene& s) { return format_scene_value(s.document()); },
          "to_dict() as YAML text: morphox.loads(scene.to_yaml()) loads the same scene.")
      .def("prepare", &prepare_scene, py::arg("threads") = 0, py::arg("memory_limit") = py::none(),
           py::arg("progress") = py::none(), py::arg("cache") = py::none(),
           "Prepares the scene for rendering (mesh and coordinates, once); the GIL is "
           "released, Ctrl-C stops it at its next check.")
      .def_property_readonly("file", [](const PyScene& s) { return s.origin; })
      .def_property_readonly("overrides", [](const PyScene& s) { return s.overrides; })
      .def_property_readonly("frames", [](const PyScene& s) { return s.scene.timeline.frames; })
      .def_property_readonly("layers",
                             [](const PyScene& s) {
                               std::vector<std::string> names;
                               for (const Layer& l : s.scene.layers) names.push_back(l.name);
                               return names;
                             })
      .def_property_readonly("output_path", [](const PyScene& s) { return s.scene.output.path; })
      .def("__repr__", [](const PyScene& s) {
        return "<morphox.Scene '" + s.origin + "', " +
               std::to_string(s.scene.timeline.frames.size()) + " frame(s)>";
      });

  py::class_<Shot>(m, "Shot", "A prepared scene: render frames into arrays or write them.")
      .def_property_readonly("frames", &Shot::frames)
      .def_property_readonly("layers", &Shot::layers)
      .def_property_readonly("canvas", &canvas_dict)
      .def_property_readonly("report", &report_dict)
      .def("render", &render, py::arg("frame"), py::arg("passes") = py::none(),
           py::arg("layer") = py::none(),
           "The frame as a float32 array (height, width, 4), linear premultiplied RGBA, "
           "without a copy; with `passes`, a dict of arrays.")
      .def("write", &write_frames, py::arg("frames") = py::none(), py::arg("path") = py::none(),
           py::arg("overwrite") = false, py::arg("skip_existing") = false,
           py::arg("layer") = py::none(), py::arg("progress") = py::none(),
           "Renders and writes frames as `morphox render` does; returns the report.")
      .def("__repr__", [](const Shot& s) {
        const Canvas c = s.canvas();
        return "<morphox.Shot " + std::to_string(c.width) + "x" + std::to_string(c.height) + ", " +
               std::to_string(s.frames().size()) + " frame(s)>";
      });

  m.def("verify", &verify_shot, py::arg("shot"), py::arg("frame"), py::arg("tolerance") = 0.1,
        "The frame's map against the exact deformation, as `morphox verify --json`.");
  m.def("trace_cage", &trace, py::arg("image"), py::arg("margin") = 4.0,
        py::arg("vertices") = py::none(), py::arg("tolerance") = 1.0, py::arg("alpha") = py::none(),
        py::arg("largest") = false,
        "A cage around the visible pixels of an image file or array: float64 (N, 2).");
  m.def("coordinates", &coordinates, py::arg("method"), py::arg("cage"), py::arg("points"),
        py::arg("open_edges") = std::vector<int>{}, py::arg("spacing") = 16.0,
        py::arg("tolerance") = 1.2e-3,
        "The coordinates of points against a cage: float64 (P, N), or (P, 2N) for green.");
  m.def(
      "read_image",
      [](const fs::path& path, const std::string& colour_space, const std::string& layer) {
        Image image;
        {
          py::gil_scoped_release release;
          image = read_image(path, colour_space, layer);
        }
        return image_array(std::move(image));
      },
      py::arg("path"), py::arg("colour_space") = "", py::arg("layer") = "",
      "An image file as float32 (height, width, 4), linear premultiplied RGBA.");
  m.def(
      "write_frame",
      [](py::handle image, const fs::path& path, const std::string& depth, int fps) {
        const Image frame = image_of(image);
        FrameWriteSettings settings;
        settings.depth = depth_named(depth);
        settings.fps = {fps, 1};
        py::gil_scoped_release release;
        write_frame(frame, path, settings);
      },
      py::arg("image"), py::arg("path"), py::arg("depth") = "8", py::arg("fps") = 24,
      "Writes an RGBA array (linear premultiplied) as a PNG, TIFF, JPEG or EXR frame.");
  m.def("keep_large_allocations_for_reuse", &keep_large_allocations_for_reuse,
        "Keeps freed frame buffers in the heap for reuse (as the morphox command does).");
  m.def("_time_render", &time_render, py::arg("shot"), py::arg("frame"), py::arg("repeats"));
}

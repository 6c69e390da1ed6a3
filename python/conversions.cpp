#include "python/conversions.h"

#include <pybind11/stl.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "morphox/errors.h"
#include "morphox/sequence.h"
#include "morphox/shot.h"

namespace morphox::python {
namespace {

std::string item_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string key_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

py::object g_scene_error;  // morphox.SceneError
py::object g_diagnostic;   // morphox.Diagnostic

py::object optional_int(int v) {
  return v > 0 ? py::object(py::int_(v)) : py::object(py::none());
}

std::string lower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The errno whose text the library's message quotes as the reason ("No space left on device",
// "it is a directory"), or none: the library reports failures as messages.
py::object errno_in(const std::string& message) {
  const std::string text = lower(message);
  int found = 0;
  std::size_t longest = 0;
  for (int e = 1; e < 256; ++e) {
    const std::string reason = lower(std::strerror(e));
    if (reason.starts_with("unknown error")) continue;
    if (reason.size() > longest && text.find(reason) != std::string::npos) {
      found = e;
      longest = reason.size();
    }
  }
  return found ? py::object(py::int_(found)) : py::object(py::none());
}

// Sets OSError(errno, message, filename) (the subclass of that errno, PermissionError …), for
// failures writing or reading a file.
void set_os_error(const std::string& message, const std::string& filename) {
  const py::object os_error = py::reinterpret_borrow<py::object>(PyExc_OSError);
  const py::object error = filename.empty() ? os_error(errno_in(message), message)
                                            : os_error(errno_in(message), message, filename);
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
}

// Sets morphox.SceneError for `diagnostics`.
void set_scene_error(const std::vector<Diagnostic>& diagnostics) {
  py::list tuples;
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    tuples.append(g_diagnostic(d.file, optional_int(d.location.line),
                               optional_int(d.location.line > 0 ? d.location.column : 0),
                               d.field.empty() ? py::object(py::none()) : py::str(d.field),
                               d.message));
    if (!text.empty()) text += '\n';
    text += format_diagnostic(d);
  }
  py::object error = g_scene_error(text);
  error.attr("diagnostics") = tuples;
  PyErr_SetObject(g_scene_error.ptr(), error.ptr());
}

// The path a file error names: the first 'quoted' text of the message ("cannot write
// 'out/f.0001.png': …"), or "".
std::string quoted_path(const std::string& message) {
  const std::size_t open = message.find('\'');
  if (open == std::string::npos) return "";
  const std::size_t close = message.find('\'', open + 1);
  return close == std::string::npos ? "" : message.substr(open + 1, close - open - 1);
}

}  // namespace

SceneValue scene_value_of(py::handle object, const std::string& path) {
  if (object.is_none()) return {};
  if (py::isinstance<py::bool_>(object)) return object.cast<bool>();
  if (py::isinstance<py::int_>(object)) {
    try {
      return object.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw py::type_error((path.empty() ? "the scene" : path) + ": " +
                           py::str(object).cast<std::string>() + " is out of the 64-bit range");
    }
  }
  if (py::isinstance<py::float_>(object)) return object.cast<double>();
  if (py::isinstance<py::str>(object)) return object.cast<std::string>();
  if (py::isinstance<py::dict>(object)) {
    SceneValue::Map entries;
    for (auto [key, value] : object.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw py::type_error((path.empty() ? "the scene" : path) + ": a key must be text, got " +
                             py::repr(key).cast<std::string>());
      }
      const std::string name = key.cast<std::string>();
      entries.emplace_back(name, scene_value_of(value, key_path(path, name)));
    }
    return entries;
  }
  if (py::isinstance<py::list>(object) || py::isinstance<py::tuple>(object)) {
    SceneValue::List items;
    std::size_t i = 0;
    for (py::handle item : object) {
      items.push_back(scene_value_of(item, item_path(path, i)));
      ++i;
    }
    return items;
  }
  // numpy arrays and scalars (np.float32(1.5), np.int64(3)) as the Python values they hold.
  if (py::hasattr(object, "tolist") && py::hasattr(object, "dtype")) {
    return scene_value_of(object.attr("tolist")(), path);
  }
  throw py::type_error((path.empty() ? "the scene" : path) + ": " +
                       py::repr(py::type::of(object)).cast<std::string>() +
                       " is not a scene value (dict, list, tuple, str, int, float, bool or None)");
}

py::object python_of(const SceneValue& value) {
  if (value.is_null()) return py::none();
  if (const bool* b = std::get_if<bool>(&value.value)) return py::bool_(*b);
  if (const std::int64_t* i = std::get_if<std::int64_t>(&value.value)) return py::int_(*i);
  if (const double* d = std::get_if<double>(&value.value)) return py::float_(*d);
  if (const std::string* s = std::get_if<std::string>(&value.value)) return py::str(*s);
  if (const SceneValue::List* list = std::get_if<SceneValue::List>(&value.value)) {
    py::list items;
    for (const SceneValue& item : *list) items.append(python_of(item));
    return items;
  }
  py::dict entries;
  for (const auto& [key, item] : std::get<SceneValue::Map>(value.value)) {
    entries[py::str(key)] = python_of(item);
  }
  return entries;
}

py::array_t<float> image_array(Image&& image) {
  const py::ssize_t height = image.height(), width = image.width();
  auto* owned = new Image(std::move(image));
  py::capsule base(owned, [](void* p) { delete static_cast<Image*>(p); });
  return py::array_t<float>({height, width, py::ssize_t(4)}, owned->pixels().data(), base);
}

Image image_of(py::handle object) {
  py::array array = py::array::ensure(object);
  if (!array) throw py::type_error("expected an image array (height, width, 4) or (height, width)");
  const py::dtype dtype = array.dtype();
  const bool is_u8 = dtype.is(py::dtype::of<std::uint8_t>());
  const bool is_f32 = dtype.is(py::dtype::of<float>());
  const bool is_f64 = dtype.is(py::dtype::of<double>());
  if (!is_u8 && !is_f32 && !is_f64) {
    throw py::type_error("an image array must be float32, float64 or uint8, not " +
                         py::str(py::handle(dtype)).cast<std::string>());
  }
  const bool rgba = array.ndim() == 3 && array.shape(2) == 4;
  if (!rgba && array.ndim() != 2) {
    throw py::value_error(
        "an image array must have the shape (height, width, 4) or (height, "
        "width), not " +
        py::str(py::tuple(array.attr("shape"))).cast<std::string>());
  }
  if (!(array.flags() & py::array::c_style)) {
    array = py::module_::import("numpy").attr("ascontiguousarray")(array);  // a copy
  }
  const int height = int(array.shape(0)), width = int(array.shape(1));
  Image image(width, height);
  float* out = image.pixels().data();
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  const std::size_t channels = rgba ? 4 : 1;
  auto convert = [&](auto* in, float scale) {
    for (std::size_t p = 0; p < pixels; ++p) {
      for (std::size_t c = 0; c < channels; ++c) {
        out[p * 4 + (rgba ? c : 3)] = float(in[p * channels + c]) * scale;
      }
    }
  };
  if (is_u8) convert(static_cast<const std::uint8_t*>(array.data()), 1.0f / 255.0f);
  if (is_f32) convert(static_cast<const float*>(array.data()), 1.0f);
  if (is_f64) convert(static_cast<const double*>(array.data()), 1.0f);
  return image;
}

std::vector<Vec2> points_of(py::handle object, const char* what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!array || array.ndim() != 2 || array.shape(1) != 2) {
    throw py::value_error(std::string(what) + ": expected points of the shape (N, 2)");
  }
  std::vector<Vec2> points(std::size_t(array.shape(0)));
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {array.at(i, 0), array.at(i, 1)};
  return points;
}

[[noreturn]] void raise_os_error(const std::string& message) {
  set_os_error(message, quoted_path(message));
  throw py::error_already_set();
}

[[noreturn]] void raise_scene_error(const std::vector<Diagnostic>& diagnostics) {
  set_scene_error(diagnostics);
  throw py::error_already_set();
}

void register_errors(py::module_& m) {
  py::module_ collections = py::module_::import("collections");
  g_diagnostic = collections.attr("namedtuple")(
      "Diagnostic", py::make_tuple("file", "line", "column", "path", "message"));
  g_diagnostic.attr("__module__") = "morphox";
  g_diagnostic.attr("__doc__") =
      "One problem of a scene: file (the scene's path, '<dict>', or '--set KEY=VALUE'), line "
      "and column (1-based, None without a position), path (the field's path, "
      "'timeline.keys[1].frame', or None) and message (which starts with the path).";
  m.attr("Diagnostic") = g_diagnostic;
  g_scene_error = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("morphox.SceneError",
                                "A scene that cannot be used as it is. str() is the command "
                                "line's text, one line per problem; .diagnostics lists them as "
                                "Diagnostic tuples (file, line, column, path, message).",
                                PyExc_ValueError, nullptr));
  m.attr("SceneError") = g_scene_error;
  // Dropped before the interpreter finalises (the objects live in the module too).
  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    g_scene_error = py::object();
    g_diagnostic = py::object();
  }));

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      set_scene_error(e.diagnostics());
    } catch (const ExistingOutputsError& e) {
      const std::string first = e.existing.empty() ? "" : e.existing.front();
      py::object error = py::reinterpret_borrow<py::object>(PyExc_FileExistsError)(
          "'" + first + "' exists (" + std::to_string(e.existing.size()) + " of " +
          std::to_string(e.frame_count) +
          " frames); pass overwrite=True to replace or skip_existing=True to resume");
      error.attr("filename") = first;
      PyErr_SetObject(PyExc_FileExistsError, error.ptr());
    } catch (const ImageIoError& e) {
      set_os_error(e.what(), quoted_path(e.what()));
    } catch (const TraceError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Cancelled&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const std::out_of_range&) {
      throw;  // pybind11's IndexError
    } catch (const std::logic_error& e) {
      // invalid_argument and the requests a shot cannot serve (passes of an inverse mapping)
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace morphox::python

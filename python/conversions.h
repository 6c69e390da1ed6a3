#pragma once
// Between Python objects and the library's values: scene documents (dicts, lists, numbers,
// text), images and point lists (arrays in, arrays out without a copy), and the library's
// errors as Python exceptions.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/image.h"
#include "morphox/scene_value.h"
#include "morphox/vec2.h"

namespace morphox::python {

namespace py = pybind11;

/// `object` (dicts with text keys, lists and tuples, text, whole numbers, numbers, booleans,
/// None; numpy arrays and scalars through their tolist()) as a scene document. Throws TypeError
/// naming the path (`timeline.keys[1].frame`) of a value of another type.
SceneValue scene_value_of(py::handle object, const std::string& path = "");

/// The document as Python objects: dicts (in order), lists, str, int, float, bool, None.
py::object python_of(const SceneValue& value);

/// `values` as an array of `shape`, owning them (no copy: they are moved into the capsule
/// that the array's base holds).
template <typename T, typename Container>
py::array_t<T> array_owning(Container&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new Container(std::move(values));
  py::capsule base(owned, [](void* p) { delete static_cast<Container*>(p); });
  return py::array_t<T>(shape, owned->data(), base);
}

/// The frame as a float32 array (height, width, 4), its pixels moved, not copied.
py::array_t<float> image_array(Image&& image);

/// An image from a C-contiguous float32 / float64 / uint8 array of shape (height, width, 4)
/// (RGBA; uint8 values / 255) or (height, width) (alpha alone: grey 0); float arrays are taken
/// as linear premultiplied, as read_image gives. A non-contiguous array is copied first.
Image image_of(py::handle array);

/// Points from anything numpy reads as an (N, 2) array of numbers.
std::vector<Vec2> points_of(py::handle points, const char* what);

/// Registers morphox.SceneError (a ValueError), morphox.Diagnostic and the translation of the
/// library's exceptions into Python's.
void register_errors(py::module_& m);

/// Raises OSError(message) with .filename: the first 'quoted' text of the message (the library
/// names the file so: "frame 1 ('out/f.0001.png'): cannot write …").
[[noreturn]] void raise_os_error(const std::string& message);

/// Raises morphox.SceneError for `diagnostics` (str() the CLI's lines, .diagnostics tuples).
[[noreturn]] void raise_scene_error(const std::vector<Diagnostic>& diagnostics);

}  // namespace morphox::python

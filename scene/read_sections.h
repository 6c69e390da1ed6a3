#pragma once
/// Internal to scene/: the readers of the scene file's sections, each filling its part of
/// `r.scene()` from the section's entry (docs/scene-format.md describes every key).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "morphox/scene.h"
#include "scene/yaml_reader.h"

namespace morphox::yaml_io {

/// `cage:`, a list of points or `{trace: {…}}` (Scene::cage_trace).
void read_cage(Reader& r, const Entry& e);
void read_canvas(Reader& r, const Entry& e);
void read_groups(Reader& r, const Entry& e);
void read_coordinates(Reader& r, const Entry& e);
void read_sampling(Reader& r, const Entry& e);
void read_timeline(Reader& r, const Entry& e);
void read_output(Reader& r, const Entry& e);
/// `layers:` and `order:` (Scene::layers, Scene::order; read_layers.cpp).
void read_layers(Reader& r, const Entry& e);
void read_order(Reader& r, const Entry& e);

// The same fields wherever they are written (the scene's top level or a layer), at `path`.

/// A cage at `path` ("cage", "layers[1].cage") into its vertices, location and trace options.
void read_cage_at(Reader& r, const Entry& e, const std::string& path, std::vector<Vec2>& cage,
                  SourceLocation& location, std::optional<CageTrace>& trace);
void read_groups_at(Reader& r, const Entry& e, const std::string& path,
                    std::map<std::string, std::vector<int>>& groups);
void read_coordinates_at(Reader& r, const Entry& e, const std::string& path, CoordinateSettings& c);
void read_sampling_at(Reader& r, const Entry& e, const std::string& path, SamplingSettings& s);
/// `image:` (not empty, resolved against the scene's folder).
void read_image_at(Reader& r, const Entry& e, const std::string& path, std::string& image,
                   SourceLocation& location);
void read_colorspace_at(Reader& r, const Entry& e, const std::string& path, std::string& out);
/// A list of pose keys (timeline.keys, layers[i].keys).
void read_keys_at(Reader& r, const Entry& e, const std::string& path, std::vector<Key>& keys);
/// A segment's `ease:` (a CSS keyword or [x1, y1, x2, y2]).
bool read_ease(Reader& r, const Entry& e, const std::string& path, Easing& out);

/// A key's `interpolation`, `ease`, `tension`, `continuity` and `bias` (pose and skeleton keys).
void read_segment_shape(Reader& r, const Fields& f, const std::string& path,
                        std::optional<Interpolation>& interpolation, Easing& ease,
                        TcbParameters& tcb);
/// `skeleton:` (Scene::skeleton; read_skeleton.cpp).
void read_skeleton(Reader& r, const Entry& e);
/// `weights:` at `path` (the top level's or a layer's).
void read_weights_at(Reader& r, const Entry& e, const std::string& path, SkinWeights& out);

/// A key's `pose:` (rest, previous, a vertex list or a map of operations).
void read_pose(Reader& r, const Entry& e, const std::string& path, PoseSpec& pose);

}  // namespace morphox::yaml_io

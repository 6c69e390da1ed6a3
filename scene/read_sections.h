#pragma once
/// Internal to scene/: the readers of the scene file's sections, each filling its part of
/// `r.scene()` from the section's entry (docs/scene-format.md describes every key).

#include <string>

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

/// A key's `pose:` (rest, previous, a vertex list or a map of operations).
void read_pose(Reader& r, const Entry& e, const std::string& path, PoseSpec& pose);

}  // namespace morphox::yaml_io

#include "morphox/load.h"
#include "morphox/scene_value.h"

#include <filesystem>

#include "renderer/trace/traced_scene.h"
#include "scene/scene_io.h"

namespace morphox {
namespace {

// `text` as a YAML double-quoted scalar: any path survives the override's YAML parse.
std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The overrides with the output pattern last (it replaces output.path, whatever --set said),
// absolute so that it is not resolved against the scene's folder.
std::vector<std::string> overrides_of(const LoadOptions& options, std::string& output_override) {
  std::vector<std::string> overrides = options.overrides;
  if (!options.output_pattern.empty()) {
    const std::string absolute = std::filesystem::absolute(options.output_pattern).string();
    output_override = "output.path=" + yaml_quoted(absolute);
    overrides.push_back(output_override);
  }
  return overrides;
}

// Problems with the output pattern are named as the pattern the caller gave, not as the
// override it became.
Scene finish(SceneLoadResult result, const LoadOptions& options,
             const std::string& output_override) {
  if (!output_override.empty()) {
    for (Diagnostic& d : result.errors) {
      if (d.file == "--set " + output_override) {
        d.file = "--output '" + options.output_pattern + "'";
        d.field = "output.path";
      }
    }
  }
  if (!result.ok()) throw SceneError(std::move(result.errors));
  const TraceCache cache{trace_cache_dir(options.cache_dir)};
  if (std::vector<Diagnostic> errors =
          resolve_traced_cage(result.scene, cache, {options.cancel, options.on_step});
      !errors.empty()) {
    throw SceneError(std::move(errors));
  }
  return std::move(result.scene);
}

}  // namespace

Scene load_scene(const std::filesystem::path& path, const LoadOptions& options) {
  std::string output_override;
  const std::vector<std::string> overrides = overrides_of(options, output_override);
  return finish(load_scene_file(path.string(), overrides), options, output_override);
}

Scene load_scene_string(std::string_view text, std::string_view origin,
                        const LoadOptions& options) {
  std::string output_override;
  const std::vector<std::string> overrides = overrides_of(options, output_override);
  const std::string base_dir = std::filesystem::path(origin).parent_path().string();
  return finish(load_scene_string(std::string(text), overrides, std::string(origin),
                                  base_dir.empty() ? "." : base_dir),
                options, output_override);
}

Scene load_scene_value(const SceneValue& value, std::string_view origin,
                       const std::filesystem::path& base_dir, const LoadOptions& options) {
  std::string output_override;
  const std::vector<std::string> overrides = overrides_of(options, output_override);
  const std::string base = base_dir.empty() ? "." : base_dir.string();
  return finish(load_scene_document(value, overrides, std::string(origin), base), options,
                output_override);
}

}  // namespace morphox

#pragma once
// What a Shot holds (shot.h), for the API's units.

#include <memory>
#include <optional>
#include <string>

#include "core/parallel.h"
#include "morphox/shot.h"
#include "renderer/render/layered_shot.h"
#include "renderer/render/prepare.h"

namespace morphox {

struct Shot::Impl {
  Scene scene;
  /// A single-image scene's preparation (unused for a shot of layers).
  PreparedScene prepared;
  /// A shot of layers' preparation.
  std::optional<PreparedShot> layered;
  PrepareReport report;
  std::unique_ptr<TaskArena> arena;  ///< PrepareOptions::threads

  /// `work()` in the shot's arena: at most PrepareOptions::threads threads.
  template <typename Work>
  auto run(Work&& work) const {
    std::optional<decltype(work())> result;
    arena->run([&] { result.emplace(work()); });
    return std::move(*result);
  }
};

/// The index of a shot's layer `name`. Throws std::invalid_argument for a name the shot does
/// not have, or a single-image scene.
std::size_t layer_index(const Shot::Impl& impl, const std::string& name);

}  // namespace morphox

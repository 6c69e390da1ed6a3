#pragma once
/// Previews of a scene's or shot's animation for review (docs/preview.md): frames rendered by
/// the same code as `render` (preview_subject.h), scaled, optionally with the deformed cage,
/// the render mesh or onion-skinned cage outlines drawn over them, over a checkerboard.

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "morphox/image.h"
#include "morphox/preview.h"
#include "renderer/preview/preview_subject.h"

namespace morphox {

// PreviewOverlay, evenly_spaced and cage_preview are declared in morphox/preview.h.

struct PreviewLook {
  double scale = 1.0;  ///< output pixels per canvas pixel (> 0)
  PreviewOverlay overlay = PreviewOverlay::none;
  /// Ghost the cage outlines of this many earlier and later frames (of `frame_range`).
  int onion = 0;
  /// First and last frame onion skins may show (the frames previewed).
  int first_frame = 1;
  int last_frame = 1;
};

/// The size of a preview frame of `subject` at `scale`: round(window size · scale), ≥ 1.
std::array<int, 2> preview_size(const PreviewSubject& subject, double scale);

/// Frame `frame` of `subject`: its render, scaled, with the overlays of `look`, over a
/// checkerboard (opaque). PreviewOverlay::mesh draws the meshes of the forward mapping (none
/// for `mapping: inverse`).
Image preview_frame(const PreviewSubject& subject, int frame, const PreviewLook& look);

/// Renders preview_frame for every frame of `frames`, several at a time in parallel, and hands
/// them to `sink(index, image)` in order; stops early (returns false) once `cancel` is set.
bool render_preview_frames(const PreviewSubject& subject, const std::vector<int>& frames,
                           const PreviewLook& look,
                           const std::function<void(std::size_t, Image&&)>& sink,
                           const std::atomic<bool>* cancel = nullptr);

/// The tiles in rows of `columns`, 4 px apart on dark grey, each labelled with its frame
/// number in its top-left corner. All tiles must have one size.
Image contact_sheet(const std::vector<Image>& tiles, const std::vector<int>& frames, int columns);

/// The preview file of `frames` of `subject` (write_preview of morphox/preview.h, which runs
/// this in the shot's threads).
PreviewReport write_preview(const PreviewSubject& subject, const std::vector<int>& frames,
                            const std::string& path, const PreviewSettings& settings);

}  // namespace morphox

#pragma once
/// Drawing over images for people to look at (cage previews, contact sheets, overlays): a
/// checkerboard under transparent pixels, resizing, antialiased lines and dots, and labels
/// in a small built-in digit font. All on linear premultiplied RGBA (image.h), deterministic.

#include <array>
#include <string>

#include "morphox/vec2.h"
#include "morphox/image.h"

namespace morphox {

/// Linear premultiplied RGBA.
using Colour = std::array<float, 4>;

/// `image` over a grey checkerboard of `square`-pixel squares, where it is transparent; the
/// result is opaque.
void put_over_checkerboard(Image& image, int square = 8);

/// `image` resized by `scale` (> 0) to round(width · scale) × round(height · scale), each
/// output pixel the area-weighted average of the source pixels under it (plain pixel copies
/// when enlarging by a whole factor).
Image resized(const Image& image, double scale);

/// Draws `top` over `image` with its top-left corner at (x, y) (clipped).
void paste(Image& image, const Image& top, int x, int y);

/// A segment a → b of `width` px, antialiased, drawn over the image.
void draw_line(Image& image, Vec2 a, Vec2 b, double width, Colour colour);

/// A filled disc, antialiased, drawn over the image.
void draw_dot(Image& image, Vec2 centre, double radius, Colour colour);

/// The size of `text` drawn by draw_label at `size` (font pixels per dot).
std::array<int, 2> label_size(const std::string& text, int size);

/// `text` (digits, '-', '.', ' ' and a few letters: the ones draw_label knows) with its
/// top-left corner at (x, y), on a box of `background`, `size` image pixels per font dot.
void draw_label(Image& image, int x, int y, const std::string& text, int size, Colour colour,
                Colour background);

}  // namespace morphox

#pragma once
/// The one table of how enumerations are spelled in scene files (docs/scene-format.md). The
/// loader reads these words, validation names them in messages and `morphox check` prints them.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace morphox {

/// A word as written in a scene file and the value it stands for.
template <typename E>
struct EnumName {
  std::string_view name;
  E value;
};

inline constexpr EnumName<CoordinateMethod> coordinate_method_names[] = {
    {"mean-value", CoordinateMethod::mean_value},
    {"harmonic", CoordinateMethod::harmonic},
    {"green", CoordinateMethod::green}};
inline constexpr EnumName<Mapping> mapping_names[] = {{"forward", Mapping::forward},
                                                      {"inverse", Mapping::inverse}};
inline constexpr EnumName<Exterior> exterior_names[] = {{"deform", Exterior::deform},
                                                        {"clear", Exterior::clear}};
inline constexpr EnumName<Filter> filter_names[] = {{"nearest", Filter::nearest},
                                                    {"bilinear", Filter::bilinear},
                                                    {"bicubic", Filter::bicubic},
                                                    {"ewa", Filter::ewa},
                                                    {"adaptive", Filter::adaptive}};
inline constexpr EnumName<Interpolation> interpolation_names[] = {
    {"step", Interpolation::step},
    {"linear", Interpolation::linear},
    {"catmull-rom", Interpolation::catmull_rom},
    {"tcb", Interpolation::tcb},
    {"arap", Interpolation::arap}};
inline constexpr EnumName<Pass> pass_names[] = {
    {"rgba", Pass::rgba}, {"st", Pass::st}, {"coverage", Pass::coverage}, {"motion", Pass::motion}};
inline constexpr EnumName<OutputDepth> depth_names[] = {{"8", OutputDepth::uint8},
                                                        {"16", OutputDepth::uint16},
                                                        {"half", OutputDepth::half},
                                                        {"float", OutputDepth::float32}};
/// `output.compression` for .exr; dwaa and dwab may add a level (`dwaa:45`).
inline constexpr EnumName<ExrCompression> exr_compression_names[] = {
    {"none", ExrCompression::none}, {"rle", ExrCompression::rle},
    {"zips", ExrCompression::zips}, {"zip", ExrCompression::zip},
    {"piz", ExrCompression::piz},   {"pxr24", ExrCompression::pxr24},
    {"b44", ExrCompression::b44},   {"b44a", ExrCompression::b44a},
    {"dwaa", ExrCompression::dwaa}, {"dwab", ExrCompression::dwab}};
/// The row filter of a PNG `output.compression` (`1:up`).
inline constexpr EnumName<PngFilter> png_filter_names[] = {
    {"none", PngFilter::none},   {"sub", PngFilter::sub},
    {"up", PngFilter::up},       {"average", PngFilter::average},
    {"paeth", PngFilter::paeth}, {"adaptive", PngFilter::adaptive}};
/// The zlib strategy of a PNG `output.compression` (`1:paeth:rle`).
inline constexpr EnumName<ZlibStrategy> zlib_strategy_names[] = {
    {"default", ZlibStrategy::standard},
    {"filtered", ZlibStrategy::filtered},
    {"huffman", ZlibStrategy::huffman},
    {"rle", ZlibStrategy::rle},
    {"fixed", ZlibStrategy::fixed}};
/// The operations of a pose map (`translate: [dx, dy]`, …).
inline constexpr EnumName<PoseOperation::Kind> pose_operation_names[] = {
    {"translate", PoseOperation::Kind::translate}, {"rotate", PoseOperation::Kind::rotate},
    {"scale", PoseOperation::Kind::scale},         {"move", PoseOperation::Kind::move},
    {"circle", PoseOperation::Kind::circle},       {"regular", PoseOperation::Kind::regular}};

/// The CSS easing keywords of `ease:` (the alternative is a list [x1, y1, x2, y2]).
struct EasingKeyword {
  std::string_view name;
  Easing easing;
};
inline constexpr EasingKeyword easing_keywords[] = {
    {"linear", Easing{{0.0, 0.0, 1.0, 1.0}}},
    {"ease", Easing{{0.25, 0.1, 0.25, 1.0}}},
    {"ease-in", Easing{{0.42, 0.0, 1.0, 1.0}}},
    {"ease-out", Easing{{0.0, 0.0, 0.58, 1.0}}},
    {"ease-in-out", Easing{{0.42, 0.0, 0.58, 1.0}}}};

/// The spellings of `E`, in the order messages list them.
template <typename E>
constexpr std::span<const EnumName<E>> enum_names();
template <>
constexpr std::span<const EnumName<CoordinateMethod>> enum_names() {
  return coordinate_method_names;
}
template <>
constexpr std::span<const EnumName<Mapping>> enum_names() {
  return mapping_names;
}
template <>
constexpr std::span<const EnumName<Exterior>> enum_names() {
  return exterior_names;
}
template <>
constexpr std::span<const EnumName<Filter>> enum_names() {
  return filter_names;
}
template <>
constexpr std::span<const EnumName<Interpolation>> enum_names() {
  return interpolation_names;
}
template <>
constexpr std::span<const EnumName<Pass>> enum_names() {
  return pass_names;
}
template <>
constexpr std::span<const EnumName<OutputDepth>> enum_names() {
  return depth_names;
}
template <>
constexpr std::span<const EnumName<ExrCompression>> enum_names() {
  return exr_compression_names;
}
template <>
constexpr std::span<const EnumName<PngFilter>> enum_names() {
  return png_filter_names;
}
template <>
constexpr std::span<const EnumName<ZlibStrategy>> enum_names() {
  return zlib_strategy_names;
}
template <>
constexpr std::span<const EnumName<PoseOperation::Kind>> enum_names() {
  return pose_operation_names;
}

/// The word for `value` ("mean-value" for CoordinateMethod::mean_value); "?" for a value the
/// table lacks.
template <typename E>
constexpr std::string_view enum_name(E value) {
  for (const EnumName<E>& n : enum_names<E>()) {
    if (n.value == value) return n.name;
  }
  return "?";
}

/// The value `name` spells; nothing for any other word (the match is exact).
template <typename E>
constexpr std::optional<E> enum_from_name(std::string_view name) {
  for (const EnumName<E>& n : enum_names<E>()) {
    if (n.name == name) return n.value;
  }
  return std::nullopt;
}

/// Whether an EXR method takes a level after a colon (`dwaa:45`).
constexpr bool exr_compression_has_level(ExrCompression c) {
  return c == ExrCompression::dwaa || c == ExrCompression::dwab;
}

/// `c` as a scene file spells it: "zips", "dwaa:45" (.exr); "1:paeth:rle" (.png: level, row
/// filter, zlib strategy).
inline std::string compression_name(const Compression& c) {
  std::string name;
  if (c.format == Compression::Format::png) {
    name = std::to_string(c.level);
    name.append(1, ':').append(enum_name(c.filter));
    name.append(1, ':').append(enum_name(c.strategy));
    return name;
  }
  name = enum_name(c.exr);
  if (exr_compression_has_level(c.exr)) name.append(1, ':').append(std::to_string(c.level));
  return name;
}

/// "a, b or c": `count` words, the i-th given by `word(i)`, for a message.
template <typename F>
std::string or_list(std::size_t count, F&& word) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) out += (i + 1 == count) ? " or " : ", ";
    out += word(i);
  }
  return out;
}

/// "a, b or c": the names of `items` (EnumName, EasingKeyword), for a message.
template <typename Item>
std::string spelled_list(std::span<const Item> items) {
  return or_list(items.size(), [&](std::size_t i) { return items[i].name; });
}

/// Every spelling of `E` for a message: "nearest, bilinear, bicubic or ewa".
template <typename E>
std::string enum_name_list() {
  return spelled_list(enum_names<E>());
}

}  // namespace morphox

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
                                                    {"ewa", Filter::ewa}};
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

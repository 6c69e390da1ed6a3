#pragma once
/// The one table of how enumerations are spelled in scene files (docs/scene-format.md). The
/// loader reads these words, validation names them in messages and `morphox check` prints them.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/enum_name.h"
#include "core/output_format.h"
#include "morphox/scene.h"

namespace morphox {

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
    {"rgba", Pass::rgba},     {"st", Pass::st},         {"coverage", Pass::coverage},
    {"motion", Pass::motion}, {"layers", Pass::layers}, {"cryptomatte", Pass::cryptomatte}};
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
constexpr std::span<const EnumName<PoseOperation::Kind>> enum_names() {
  return pose_operation_names;
}

}  // namespace morphox

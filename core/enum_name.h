#pragma once
/// How enumerations are spelled in files and messages: a table of (word, value) pairs per
/// enumeration (`enum_names<E>()`, specialised next to each table: core/output_format.h for
/// the output formats' settings, scene/enum_names.h for the scene's), and the look-ups and
/// message lists over them.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace morphox {

/// A word as written in a scene file and the value it stands for.
template <typename E>
struct EnumName {
  std::string_view name;
  E value;
};

/// The spellings of `E`, in the order messages list them.
template <typename E>
constexpr std::span<const EnumName<E>> enum_names();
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

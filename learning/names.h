// pitch::learning: the one name <-> value table of an enum (its spelling in world files, on the
// command line, in summaries and reports), and lookups both ways.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace pitch::learning {

/// One value of an enum and its one spelling.
template <class E>
struct Named {
  E value;
  std::string_view name;
};

/// The spelling of `value` in `names` ("?" when it has none).
template <class E>
constexpr std::string_view name_in(std::span<const Named<E>> names, E value) {
  for (const Named<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

/// The value spelt `name` in `names`, or nullopt.
template <class E>
constexpr std::optional<E> value_in(std::span<const Named<E>> names, std::string_view name) {
  for (const Named<E>& n : names)
    if (n.name == name) return n.value;
  return std::nullopt;
}

/// The spellings of `names` joined by ", " ("sarsa, q-learning, ...").
template <class E>
std::string name_list(std::span<const Named<E>> names) {
  std::string out;
  for (const Named<E>& n : names) {
    if (!out.empty()) out += ", ";
    out += n.name;
  }
  return out;
}

}  // namespace pitch::learning

// pitch::check check selection (`pitch check -k PATTERN`), as pytest's -k: a word matches a
// check whose name holds it (ignoring case), and words combine with `and`, `or`, `not` and
// parentheses ("402 and not unshaped").
#pragma once

#include <memory>
#include <string>

namespace pitch::check {

/// A parsed -k expression.
class NameFilter {
 public:
  /// Parses `expression`; runs::InputError "-k '<expression>': <why>" when it is malformed.
  explicit NameFilter(const std::string& expression);
  ~NameFilter();
  NameFilter(NameFilter&&) noexcept;
  NameFilter& operator=(NameFilter&&) noexcept;

  /// Whether the check `name` is selected.
  bool matches(const std::string& name) const;

  struct Node;

 private:
  std::unique_ptr<Node> root_;
};

}  // namespace pitch::check

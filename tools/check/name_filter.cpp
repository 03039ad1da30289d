#include "tools/check/name_filter.h"

#include <algorithm>
#include <cctype>
#include <vector>

#include "tools/runs/errors.h"

namespace pitch::check {

struct NameFilter::Node {
  enum class Op { kWord, kNot, kAnd, kOr } op = Op::kWord;
  std::string word;  ///< kWord: lower case
  std::unique_ptr<Node> left, right;
};

namespace {

using Node = NameFilter::Node;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Words and parentheses; a word is any run of characters other than space and parentheses.
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(word);
    word.clear();
  };
  for (char c : text) {
    if (c == '(' || c == ')') {
      flush();
      out.emplace_back(1, c);
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      flush();
    } else {
      word += c;
    }
  }
  flush();
  return out;
}

/// or_expr := and_expr ("or" and_expr)*; and_expr := not_expr ("and" not_expr)*;
/// not_expr := "not" not_expr | "(" or_expr ")" | word.
class Parser {
 public:
  Parser(const std::string& expression) : expression_(expression), t_(tokens(expression)) {}

  std::unique_ptr<Node> parse() {
    if (t_.empty()) fail("an empty expression");
    auto n = or_expr();
    if (at_ < t_.size()) fail("unexpected '" + t_[at_] + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw runs::InputError("-k '" + expression_ + "': " + why +
                           " (expected words joined by and, or, not and parentheses)");
  }
  bool next_is(const char* word) const { return at_ < t_.size() && t_[at_] == word; }

  std::unique_ptr<Node> binary(Node::Op op, std::unique_ptr<Node> l, std::unique_ptr<Node> r) {
    auto n = std::make_unique<Node>();
    n->op = op;
    n->left = std::move(l);
    n->right = std::move(r);
    return n;
  }
  std::unique_ptr<Node> or_expr() {
    auto n = and_expr();
    while (next_is("or")) {
      ++at_;
      n = binary(Node::Op::kOr, std::move(n), and_expr());
    }
    return n;
  }
  std::unique_ptr<Node> and_expr() {
    auto n = not_expr();
    while (next_is("and")) {
      ++at_;
      n = binary(Node::Op::kAnd, std::move(n), not_expr());
    }
    return n;
  }
  std::unique_ptr<Node> not_expr() {
    if (at_ >= t_.size()) fail("the expression ends early");
    const std::string& t = t_[at_++];
    if (t == "not") return binary(Node::Op::kNot, not_expr(), nullptr);
    if (t == "(") {
      auto n = or_expr();
      if (!next_is(")")) fail("a '(' without its ')'");
      ++at_;
      return n;
    }
    if (t == ")" || t == "and" || t == "or") fail("unexpected '" + t + "'");
    auto n = std::make_unique<Node>();
    n->word = lower(t);
    return n;
  }

  std::string expression_;
  std::vector<std::string> t_;
  std::size_t at_ = 0;
};

bool eval(const Node& n, const std::string& name) {
  switch (n.op) {
    case Node::Op::kWord:
      return name.find(n.word) != std::string::npos;
    case Node::Op::kNot:
      return !eval(*n.left, name);
    case Node::Op::kAnd:
      return eval(*n.left, name) && eval(*n.right, name);
    case Node::Op::kOr:
      return eval(*n.left, name) || eval(*n.right, name);
  }
  return false;
}

}  // namespace

NameFilter::NameFilter(const std::string& expression) : root_(Parser(expression).parse()) {}
NameFilter::~NameFilter() = default;
NameFilter::NameFilter(NameFilter&&) noexcept = default;
NameFilter& NameFilter::operator=(NameFilter&&) noexcept = default;

bool NameFilter::matches(const std::string& name) const {
  return eval(*root_, lower(name));
}

}  // namespace pitch::check

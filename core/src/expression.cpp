#include "tsuchi/expression.hpp"

#include <cctype>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "tsuchi/error.hpp"

namespace tsuchi {

struct Expression::Node {
  enum Kind {
    number,
    var_x,
    var_y,
    var_z,
    var_t,
    add,
    sub,
    mul,
    div,
    pow,
    neg,
    func
  } kind = number;
  double value = 0.0;
  double (*fn)(double) = nullptr;
  std::shared_ptr<const Node> a, b;

  double eval(double x, double y, double z, double t) const {
    switch (kind) {
      case number:
        return value;
      case var_x:
        return x;
      case var_y:
        return y;
      case var_z:
        return z;
      case var_t:
        return t;
      case add:
        return a->eval(x, y, z, t) + b->eval(x, y, z, t);
      case sub:
        return a->eval(x, y, z, t) - b->eval(x, y, z, t);
      case mul:
        return a->eval(x, y, z, t) * b->eval(x, y, z, t);
      case div:
        return a->eval(x, y, z, t) / b->eval(x, y, z, t);
      case pow:
        return std::pow(a->eval(x, y, z, t), b->eval(x, y, z, t));
      case neg:
        return -a->eval(x, y, z, t);
      case func:
        return fn(a->eval(x, y, z, t));
    }
    return 0.0;
  }
};

namespace {
using NodePtr = std::shared_ptr<const Expression::Node>;

NodePtr make(Expression::Node::Kind kind, NodePtr a = nullptr, NodePtr b = nullptr) {
  auto n = std::make_shared<Expression::Node>();
  n->kind = kind;
  n->a = std::move(a);
  n->b = std::move(b);
  return n;
}

class Parser {
 public:
  Parser(const std::string& text, Expression::Variables variables)
      : s_(text), time_(variables == Expression::Variables::time) {
    if (text.size() > 2000) fail("longer than 2000 characters");
  }
  NodePtr parse() {
    NodePtr n = sum();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    // characters counted from 1, as file columns are
    throw std::invalid_argument("character " + std::to_string(i_ + 1) + " of expression '" +
                                excerpt(s_) + "': " + what);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool accept(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  NodePtr sum() {
    NodePtr n = product();
    for (;;) {
      if (accept('+'))
        n = make(Expression::Node::add, n, product());
      else if (accept('-'))
        n = make(Expression::Node::sub, n, product());
      else
        return n;
    }
  }
  NodePtr product() {
    NodePtr n = unary();
    for (;;) {
      if (accept('*'))
        n = make(Expression::Node::mul, n, unary());
      else if (accept('/'))
        n = make(Expression::Node::div, n, unary());
      else
        return n;
    }
  }
  // Counts how deeply the parser is nested now (parentheses, signs, powers, arguments): a
  // flat sum of any length stays at depth 2, and no input recurses without bound.
  struct Nesting {
    explicit Nesting(Parser& p) : parser(p) {
      if (++parser.depth_ > kDeepest)
        parser.fail("nested more than " + std::to_string(kDeepest) + " deep");
    }
    ~Nesting() { --parser.depth_; }
    Parser& parser;
  };
  static constexpr int kDeepest = 100;

  NodePtr unary() {
    const Nesting nesting(*this);
    if (accept('-')) return make(Expression::Node::neg, unary());
    if (accept('+')) return unary();
    return power();
  }
  NodePtr power() {
    NodePtr n = primary();
    if (accept('^')) return make(Expression::Node::pow, n, unary());  // right-associative
    return n;
  }
  NodePtr primary() {
    skip();
    if (i_ >= s_.size()) fail("expression ends too early");
    if (accept('(')) {
      NodePtr n = sum();
      if (!accept(')')) fail("missing ')'");
      return n;
    }
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(s_.substr(i_), &used);
      } catch (const std::exception&) {
        fail("the number is out of range");
      }
      i_ += used;
      auto n = std::make_shared<Expression::Node>();
      n->value = v;
      return n;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
        ++i_;
      const std::string name = s_.substr(start, i_ - start);
      if (!time_ && name == "x") return make(Expression::Node::var_x);
      if (!time_ && name == "y") return make(Expression::Node::var_y);
      if (!time_ && name == "z") return make(Expression::Node::var_z);
      if (time_ && name == "t") return make(Expression::Node::var_t);
      if (name == "pi") {
        auto n = std::make_shared<Expression::Node>();
        n->value = M_PI;
        return n;
      }
      static const struct {
        const char* name;
        double (*fn)(double);
      } functions[] = {{"sin", [](double v) { return std::sin(v); }},
                       {"cos", [](double v) { return std::cos(v); }},
                       {"tan", [](double v) { return std::tan(v); }},
                       {"exp", [](double v) { return std::exp(v); }},
                       {"log", [](double v) { return std::log(v); }},
                       {"sqrt", [](double v) { return std::sqrt(v); }},
                       {"abs", [](double v) { return std::fabs(v); }}};
      for (const auto& f : functions) {
        if (name != f.name) continue;
        if (!accept('(')) fail("'" + name + "' needs an argument in parentheses");
        auto n = std::make_shared<Expression::Node>();
        n->kind = Expression::Node::func;
        n->fn = f.fn;
        n->a = sum();
        if (!accept(')')) fail("missing ')'");
        return n;
      }
      i_ = start;
      fail("unknown name '" + name + "' (known: " + (time_ ? "t" : "x, y, z") +
           ", pi, sin, cos, tan, exp, log, sqrt, abs)" +
           (time_ && (name == "x" || name == "y" || name == "z")
                ? "; a function of time depends on t only"
            : !time_ && name == "t" ? "; this is a field in space, of x, y, z only"
                                    : ""));
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  bool time_;  // of t, not of x, y, z
  std::size_t i_ = 0;
  int depth_ = 0;  // how deeply unary() is nested now (bounds the recursion)
};
}  // namespace

Expression Expression::parse(const std::string& text, Variables variables) {
  Expression e;
  e.root_ = Parser(text, variables).parse();
  e.text_ = text;
  return e;
}

Expression Expression::constant(double value) {
  auto n = std::make_shared<Node>();
  n->value = value;
  Expression e;
  e.root_ = n;
  return e;
}

double Expression::operator()(double x, double y, double z) const {
  return root_->eval(x, y, z, 0.0);
}

double Expression::at_time(double t) const {
  return root_->eval(0.0, 0.0, 0.0, t);
}

namespace {
// Whether any node of the tree is one of `kinds` (no recursion: the depth is bounded anyway).
bool has_node(const Expression::Node* root, std::initializer_list<int> kinds) {
  std::vector<const Expression::Node*> open{root};
  while (!open.empty()) {
    const Expression::Node* n = open.back();
    open.pop_back();
    if (!n) continue;
    for (const int k : kinds)
      if (n->kind == k) return true;
    open.push_back(n->a.get());
    open.push_back(n->b.get());
  }
  return false;
}
}  // namespace

bool Expression::uses_z() const {
  return has_node(root_.get(), {Node::var_z});
}

bool Expression::is_constant() const {
  return !has_node(root_.get(), {Node::var_x, Node::var_y, Node::var_z, Node::var_t});
}

}  // namespace tsuchi

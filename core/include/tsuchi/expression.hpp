#pragma once
// Small arithmetic expressions of the position, for initial fields in scenarios:
// "0.1 * sin(pi * x / 50)". Numbers, x y z, pi, + - * / ^, parentheses and the functions
// sin cos tan exp log sqrt abs. Evaluated when bodies are created, never inside a step.
#include <memory>
#include <string>

namespace tsuchi {

class Expression {
 public:
  // Throws std::invalid_argument naming the offending character (counted from 1) in the message.
  static Expression parse(const std::string& text);
  static Expression constant(double value);
  double operator()(double x, double y, double z) const;
  bool uses_z() const;       // whether z appears in it (a 2-D model has no z)
  bool is_constant() const;  // whether none of x, y, z does

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
};

}  // namespace tsuchi

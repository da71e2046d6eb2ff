#pragma once
// Small arithmetic expressions, of the position for initial fields in scenarios
// ("0.1 * sin(pi * x / 50)", evaluated when bodies are created) or of the time t for time
// functions ("0.002 * sin(2 * pi * 5 * t)", tsuchi/time_function.hpp, evaluated by conditions
// once per step, never per particle). Numbers, x y z or t, pi, + - * / ^, parentheses and the
// functions sin cos tan exp log sqrt abs.
#include <memory>
#include <string>

namespace tsuchi {

class Expression {
 public:
  enum class Variables { position, time };  // x, y, z; or t
  // Throws std::invalid_argument naming the offending character (counted from 1) in the message.
  static Expression parse(const std::string& text, Variables variables = Variables::position);
  static Expression constant(double value);
  double operator()(double x, double y, double z) const;  // of the position
  double at_time(double t) const;                         // of the time
  bool uses_z() const;       // whether z appears in it (a 2-D model has no z)
  bool is_constant() const;  // whether none of x, y, z, t does
  const std::string& text() const { return text_; }  // as parsed ("" for constant())

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
  std::string text_;
};

}  // namespace tsuchi

#pragma once
// A scalar function of time, f(t), the one type every time-dependent input of a scenario uses:
// a load's amplitude (gravity, traction, a rigid body's force), a prescribed velocity (the
// `velocity` condition, a rigid wall, a driven rigid body) or a displacement. Four kinds,
// written in a scenario as (docs/scenario-reference.md, "Time functions"):
//   constant          0.001
//   table             {time: [0, 0.1, 10], value: [0, 0.001, 0.001]}   piecewise linear,
//                     held at its end values outside its times
//   half-cosine ramp  {half_cosine_ramp: 0.02, value: 9.81}   0 at t = 0 rising to value at
//                     t = 0.02 s as value (1 - cos(pi t / 0.02)) / 2, then held (value: 1
//                     when left out)
//   expression        "0.002 * sin(2 * pi * 5 * t)"   in t [s] (tsuchi/expression.hpp)
// Its integral from t = 0 is where a boundary driven by the function as a velocity is: exact
// for the first three kinds; for an expression, 8-point Gauss-Legendre on fixed panels of
// 1 ms (exact for polynomials of degree 15 on each panel), the same whatever the time step,
// so that a restarted run integrates exactly as an uninterrupted one.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tsuchi/expression.hpp"
#include "tsuchi/time_table.hpp"

namespace tsuchi {

class TimeFunction {
 public:
  enum class Kind { constant, table, half_cosine_ramp, expression };

  TimeFunction() = default;  // the constant 0
  static TimeFunction constant(double value);
  // `time` as TimeTable::check_times accepts it (std::invalid_argument otherwise), one value
  // per time.
  static TimeFunction table(std::vector<double> time, std::vector<double> value);
  // Rises from 0 at t = 0 to `value` at t = duration [s] (duration 0: `value` at once).
  static TimeFunction half_cosine_ramp(double duration, double value);
  // An expression in t (no x, y, z): std::invalid_argument naming what is wrong. One without t
  // ("2 * pi") is the constant it evaluates to.
  static TimeFunction expression(const std::string& text);

  Kind kind() const { return kind_; }
  bool is_constant() const { return kind_ == Kind::constant; }

  double value(double t) const;
  // The integral from 0 to t (t >= 0).
  double integral(double t) const;
  // The mean over [t0, t1] (t1 > t0): (integral(t1) - integral(t0)) / (t1 - t0), and the
  // constant itself, to the bit, for a constant.
  double mean(double t0, double t1) const;
  // The slope just after t (one-sided; for an expression a forward difference).
  double slope_after(double t) const;

  // What it was made from, to write it back (the resolved scenario).
  double constant_value() const { return value_; }    // constant; ramp's final value
  double ramp_duration() const { return duration_; }  // half_cosine_ramp [s]
  const std::vector<double>& table_time() const { return table_.times(); }
  const std::vector<double>& table_value() const { return table_.values(); }
  const std::string& expression_text() const { return text_; }

 private:
  Kind kind_ = Kind::constant;
  double value_ = 0.0;
  double duration_ = 0.0;
  TimeTable table_;
  Expression expression_;
  std::string text_;
  // expression: S_k, the integral over the first k panels, always added up in order from
  // S_0 = 0, so that it has the same bits whatever was asked before; kept at every 1024th
  // panel (8 bytes per 1.024 s) and at the last two panels asked (a step's two ends)
  double panel_sum(std::size_t panels) const;
  mutable std::vector<double> every_1024_;
  mutable std::array<std::pair<std::size_t, double>, 2> recent_{};
  mutable int older_ = 0;
};

}  // namespace tsuchi

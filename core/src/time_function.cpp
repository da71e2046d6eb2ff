#include "tsuchi/time_function.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace tsuchi {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPanel = 1e-3;  // [s]: the panels an expression is integrated on

// 8-point Gauss-Legendre on [-1, 1]: nodes +-x_k, weights w_k
constexpr double kNode[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                             0.9602898564975363};
constexpr double kWeight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                               0.1012285362903763};

double gauss_legendre(const Expression& f, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
    sum += kWeight[k] * (f.at_time(mid - half * kNode[k]) + f.at_time(mid + half * kNode[k]));
  return sum * half;
}

}  // namespace

TimeFunction TimeFunction::constant(double value) {
  TimeFunction f;
  f.value_ = value;
  return f;
}

TimeFunction TimeFunction::table(std::vector<double> time, std::vector<double> value) {
  const std::string wrong = TimeTable::check_times(time);
  if (!wrong.empty()) throw std::invalid_argument("the table's time " + wrong);
  if (value.size() != time.size())
    throw std::invalid_argument("the table needs one value per time (" +
                                std::to_string(time.size()) + "), not " +
                                std::to_string(value.size()));
  TimeFunction f;
  f.kind_ = Kind::table;
  f.table_ = TimeTable(std::move(time), std::move(value));
  return f;
}

TimeFunction TimeFunction::half_cosine_ramp(double duration, double value) {
  if (!(duration >= 0.0) || !std::isfinite(duration))
    throw std::invalid_argument("the ramp's duration must be zero (at once) or positive [s]");
  TimeFunction f;
  f.kind_ = Kind::half_cosine_ramp;
  f.duration_ = duration;
  f.value_ = value;
  return f;
}

TimeFunction TimeFunction::expression(const std::string& text) {
  TimeFunction f;
  f.kind_ = Kind::expression;
  f.expression_ = Expression::parse(text, Expression::Variables::time);
  f.text_ = text;
  return f;
}

double TimeFunction::value(double t) const {
  switch (kind_) {
    case Kind::constant:
      return value_;
    case Kind::table:
      return table_.value(t);
    case Kind::half_cosine_ramp:
      if (duration_ <= 0.0 || t >= duration_) return value_;
      if (t <= 0.0) return 0.0;
      return value_ * (0.5 * (1.0 - std::cos(kPi * t / duration_)));
    case Kind::expression:
      return expression_.at_time(t);
  }
  return 0.0;
}

double TimeFunction::integral(double t) const {
  switch (kind_) {
    case Kind::constant:
      return value_ * t;
    case Kind::table:
      return table_.integral(t);
    case Kind::half_cosine_ramp:
      if (t <= 0.0) return 0.0;
      if (duration_ <= 0.0) return value_ * t;
      if (t >= duration_) return value_ * (0.5 * duration_ + (t - duration_));
      return value_ * 0.5 * (t - duration_ / kPi * std::sin(kPi * t / duration_));
    case Kind::expression: {
      if (t <= 0.0) return 0.0;
      // whole panels from the cache (extended in order, so the same sums whatever asked),
      // then the part of the last one
      const auto whole = static_cast<std::size_t>(std::floor(t / kPanel));
      if (panel_integral_.empty()) panel_integral_.push_back(0.0);
      while (panel_integral_.size() <= whole) {
        const double k = static_cast<double>(panel_integral_.size() - 1);
        panel_integral_.push_back(panel_integral_.back() +
                                  gauss_legendre(expression_, k * kPanel, (k + 1.0) * kPanel));
      }
      const double start = static_cast<double>(whole) * kPanel;
      return panel_integral_[whole] + (t > start ? gauss_legendre(expression_, start, t) : 0.0);
    }
  }
  return 0.0;
}

double TimeFunction::mean(double t0, double t1) const {
  if (kind_ == Kind::constant) return value_;
  return (integral(t1) - integral(t0)) / (t1 - t0);
}

double TimeFunction::slope_after(double t) const {
  switch (kind_) {
    case Kind::constant:
      return 0.0;
    case Kind::table:
      return table_.slope_after(t);
    case Kind::half_cosine_ramp:
      if (duration_ <= 0.0 || t >= duration_ || t < 0.0) return 0.0;
      return value_ * 0.5 * kPi / duration_ * std::sin(kPi * t / duration_);
    case Kind::expression: {
      const double h = 1e-7 * std::max(1.0, std::fabs(t));
      return (expression_.at_time(t + h) - expression_.at_time(t)) / h;
    }
  }
  return 0.0;
}

}  // namespace tsuchi

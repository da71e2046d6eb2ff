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
constexpr double kNode[4] = {0.18343464249564980494, 0.52553240991632898582, 0.79666647741362673959,
                             0.96028985649753623168};
constexpr double kWeight[4] = {0.36268378337836198297, 0.31370664587788728734,
                               0.22238103445337447054, 0.10122853629037625915};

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
  if (f.expression_.is_constant()) return constant(f.expression_.at_time(0.0));  // "2 * pi"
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
      // the whole panels, then the part of the last one
      const auto whole = static_cast<std::size_t>(std::floor(t / kPanel));
      const double start = static_cast<double>(whole) * kPanel;
      return panel_sum(whole) + (t > start ? gauss_legendre(expression_, start, t) : 0.0);
    }
  }
  return 0.0;
}

double TimeFunction::panel_sum(std::size_t panels) const {
  constexpr std::size_t kEvery = 1024;
  if (every_1024_.empty()) every_1024_.push_back(0.0);
  // start from the nearest sum kept at or before `panels`
  std::size_t at = std::min(panels / kEvery, every_1024_.size() - 1) * kEvery;
  double sum = every_1024_[at / kEvery];
  for (const auto& [index, value] : recent_)
    if (index <= panels && index > at) {
      at = index;
      sum = value;
    }
  for (std::size_t k = at; k < panels; ++k) {
    sum += gauss_legendre(expression_, static_cast<double>(k) * kPanel,
                          static_cast<double>(k + 1) * kPanel);
    if ((k + 1) % kEvery == 0 && (k + 1) / kEvery == every_1024_.size()) every_1024_.push_back(sum);
  }
  recent_[older_] = {panels, sum};
  older_ = 1 - older_;
  return sum;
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

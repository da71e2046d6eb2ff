#pragma once
// A piecewise-linear function of time, given at strictly increasing times and held at its end
// values outside them: the table kind of a time function (tsuchi/time_function.hpp).
// Its integral from t = 0 is exact for the table, so that a boundary driven by velocities
// is where their integral puts it at every step, whatever the step.
#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace tsuchi {

class TimeTable {
 public:
  TimeTable() = default;
  // `time` as check_times accepts it [s]; `value` one per time.
  TimeTable(std::vector<double> time, std::vector<double> value)
      : time_(std::move(time)), value_(std::move(value)) {}

  // What is wrong with a table's times ("" if nothing): not empty, from t = 0 on, increasing.
  static std::string check_times(const std::vector<double>& time) {
    if (time.empty()) return "must not be empty";
    if (time[0] < 0.0) return "starts at t = 0 or later [s]";
    for (std::size_t k = 1; k < time.size(); ++k)
      if (!(time[k] > time[k - 1])) return "must increase strictly [s]";
    return "";
  }

  bool empty() const { return time_.empty(); }
  const std::vector<double>& times() const { return time_; }
  const std::vector<double>& values() const { return value_; }
  double value(double t) const {
    const std::vector<double>& T = time_;
    const std::vector<double>& V = value_;
    if (t <= T.front()) return V.front();
    if (t >= T.back()) return V.back();
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
    return V[k] + (V[k + 1] - V[k]) * ((t - T[k]) / (T[k + 1] - T[k]));
  }
  // The slope just after t (0 outside the table's times).
  double slope_after(double t) const {
    const std::vector<double>& T = time_;
    if (t < T.front() || t >= T.back()) return 0.0;
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
    return (value_[k + 1] - value_[k]) / (T[k + 1] - T[k]);
  }
  // The integral of the table from 0 to t (t >= 0).
  double integral(double t) const {
    const std::vector<double>& T = time_;
    const std::vector<double>& V = value_;
    const std::size_t n = T.size();
    double u = 0.0;
    // over [t0, t1], linear from V(k0) + (V(k1) - V(k0)) f0 to the same at f1
    auto add = [&](double t0, double t1, std::size_t k0, std::size_t k1, double f0, double f1) {
      const double v0 = V[k0] + (V[k1] - V[k0]) * f0, v1 = V[k0] + (V[k1] - V[k0]) * f1;
      u += 0.5 * (v0 + v1) * (t1 - t0);
    };
    if (t <= T[0]) {
      add(0.0, t, 0, 0, 0.0, 0.0);
      return u;
    }
    add(0.0, T[0], 0, 0, 0.0, 0.0);
    for (std::size_t k = 0; k + 1 < n && T[k] < t; ++k) {
      const double t1 = std::min(t, T[k + 1]);
      add(T[k], t1, k, k + 1, 0.0, (t1 - T[k]) / (T[k + 1] - T[k]));
    }
    if (t > T[n - 1]) add(T[n - 1], t, n - 1, n - 1, 0.0, 0.0);
    return u;
  }

 private:
  std::vector<double> time_, value_;
};

}  // namespace tsuchi

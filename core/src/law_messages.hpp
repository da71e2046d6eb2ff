#pragma once
// What went wrong in a constitutive law's update, in words, for the messages of runs and of
// element tests alike.
#include <cmath>
#include <exception>
#include <string>

#include "tsuchi/types.hpp"

namespace tsuchi::detail {

// "returned a NaN stress (yy)" or "returned an infinite stress (xx)": the first component of
// the six that is not finite; "" when all are.
inline std::string non_finite_stress(const double* stress) {
  static const char* const names[kVoigt] = {"xx", "yy", "zz", "yz", "xz", "xy"};
  for (int k = 0; k < kVoigt; ++k)
    if (!std::isfinite(stress[k]))
      return std::string(std::isnan(stress[k]) ? "returned a NaN stress ("
                                               : "returned an infinite stress (") +
             names[k] + ")";
  return "";
}

// The text of an exception a law threw.
inline std::string exception_text(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

}  // namespace tsuchi::detail

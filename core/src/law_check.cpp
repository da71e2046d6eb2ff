// The law test kit (tsuchi/law_check.hpp): the checks any constitutive law can be put through.
#include "tsuchi/law_check.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <thread>

#include "law_messages.hpp"
#include "tsuchi/element_test.hpp"
#include "tsuchi/error.hpp"

namespace tsuchi {

namespace {

using Stress = std::array<double, kVoigt>;

// A point of a check: its stress and state.
struct Point {
  Stress stress{};
  std::vector<double> state;
};

// splitmix64: the same numbers on every platform, for a given seed.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform() {  // [0, 1)
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double normal() {  // Box-Muller
    const double u = std::max(uniform(), 1e-300), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }

 private:
  std::uint64_t state_;
};

double largest(const Stress& s) {
  double m = 0.0;
  for (double v : s) m = std::max(m, std::fabs(v));
  return m;
}

std::string text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// The in-plane components a plane-strain point may strain in (xx, yy, xy), or all six.
bool strains(int dimension, int k) {
  return dimension == 3 || k == XX || k == YY || k == XY;
}

// A random strain increment of norm (Frobenius, tensor components) `size` U(0.1, 1).
Stress random_increment(Random& r, int dimension, double size) {
  Stress d{};
  double norm = 0.0;
  for (int k = 0; k < kVoigt; ++k) {
    d[k] = strains(dimension, k) ? r.normal() : 0.0;
    norm += (k < 3 ? 1.0 : 2.0) * d[k] * d[k];
  }
  const double scale = size * (0.1 + 0.9 * r.uniform()) / std::sqrt(norm);
  for (double& v : d) v *= scale;
  return d;
}

Eigen::Matrix3d tensor(const Stress& s) {
  Eigen::Matrix3d m;
  m << s[XX], s[XY], s[XZ], s[XY], s[YY], s[YZ], s[XZ], s[YZ], s[ZZ];
  return m;
}
Stress voigt(const Eigen::Matrix3d& m) {
  return {m(0, 0), m(1, 1), m(2, 2), m(1, 2), m(0, 2), m(0, 1)};
}

class Checker {
 public:
  Checker(const ConstitutiveLaw& law, const LawCheckOptions& o) : law_(law), o_(o) {}

  // The starts, each through the law's set_initial_state.
  std::vector<Point> starts(std::string& why) const {
    std::vector<Stress> stresses = o_.start_stresses;
    if (stresses.empty())
      stresses = {{-100e3, -100e3, -100e3, 0, 0, 0}, {-80e3, -120e3, -80e3, 0, 0, -10e3}};
    std::vector<Point> points;
    for (const Stress& s : stresses) {
      Point p;
      p.stress = s;
      try {
        p.state = initial_state_of_point(law_, s, o_.dimension, o_.density);
      } catch (const std::exception& e) {
        why = e.what();
        return {};
      }
      const double f = law_.yield_function(p.stress.data(), p.state.data());
      if (f > 1e-6 * std::max(largest(p.stress), 1.0)) {
        why = "start stress " + std::to_string(points.size() + 1) +
              " lies outside the law's yield surface (f = " + text(f) +
              " Pa): give law_check.start_stresses inside it";
        return {};
      }
      points.push_back(std::move(p));
    }
    return points;
  }

  // One update; false (and why) where the law failed, threw or returned NaN.
  bool update(Point& p, const Stress& d, double* modulus, std::string& why) const {
    try {
      const double m = update_point(law_, p.stress, p.state, d, o_.density, {o_.dimension, {}, 0});
      if (modulus) *modulus = m;
      return true;
    } catch (const std::exception& e) {
      why = e.what();
      return false;
    }
  }

  LawCheckResult zero_increment(const std::vector<Point>& starts) const {
    LawCheckResult r{"zero increment", true, ""};
    double worst = 0.0;
    for (const Point& start : starts) {
      Point p = start;
      std::string why;
      if (!update(p, Stress{}, nullptr, why)) return {r.check, false, why};
      const double scale = std::max(largest(start.stress), 1.0);
      for (int k = 0; k < kVoigt; ++k)
        worst = std::max(worst, std::fabs(p.stress[k] - start.stress[k]) / scale);
      for (std::size_t k = 0; k < p.state.size(); ++k)
        if (!(std::fabs(p.state[k] - start.state[k]) <=
              1e-12 * std::max(1.0, std::fabs(start.state[k]))))
          return {r.check, false, "state variable " + std::to_string(k + 1) + " changed"};
    }
    r.passed = worst <= 1e-12;
    r.detail = "largest stress change " + text(worst) + " of the stress (limit 1e-12)";
    return r;
  }

  LawCheckResult objectivity(const std::vector<Point>& starts, Random& random) const {
    LawCheckResult r{"objectivity", true, ""};
    if (o_.dimension != 3) return {r.check, true, "not checked in plane strain"};
    Eigen::Vector3d axis(1.0, 2.0, 3.0);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, axis.normalized()).toRotationMatrix();
    double worst = 0.0;
    for (const Point& start : starts)
      for (int n = 0; n < 4; ++n) {
        const Stress d = random_increment(random, 3, 10.0 * o_.strain_increment);
        Point a = start, b = start;
        b.stress = voigt(R * tensor(start.stress) * R.transpose());
        std::string why;
        if (!update(a, d, nullptr, why) ||
            !update(b, voigt(R * tensor(d) * R.transpose()), nullptr, why))
          return {r.check, false, why};
        const Stress expected = voigt(R * tensor(a.stress) * R.transpose());
        const double scale = std::max(largest(expected), 1.0);
        for (int k = 0; k < kVoigt; ++k)
          worst = std::max(worst, std::fabs(b.stress[k] - expected[k]) / scale);
        for (std::size_t k = 0; k < a.state.size(); ++k)
          worst = std::max(
              worst, std::fabs(a.state[k] - b.state[k]) / std::max(1.0, std::fabs(a.state[k])));
      }
    r.passed = worst <= 1e-10;
    r.detail =
        "rotated by 0.7 rad: largest difference from R sigma R^T " + text(worst) + " (limit 1e-10)";
    return r;
  }

  LawCheckResult convergence(const std::vector<Point>& starts) const {
    LawCheckResult r{"convergence", true, ""};
    // compression along y with shear in xy: a path that goes plastic in most soils
    Stress direction{0.25, -1.0, o_.dimension == 3 ? 0.25 : 0.0, 0, 0, 0.3};
    double norm = 0.0;
    for (int k = 0; k < kVoigt; ++k) norm += (k < 3 ? 1.0 : 2.0) * direction[k] * direction[k];
    for (double& v : direction) v *= o_.path_strain / std::sqrt(norm);
    std::ostringstream detail;
    for (const Point& start : starts) {
      Stress end[3];
      for (int level = 0; level < 3; ++level) {
        const int n = o_.path_increments << level;
        Point p = start;
        Stress d;
        for (int k = 0; k < kVoigt; ++k) d[k] = direction[k] / n;
        std::string why;
        for (int i = 0; i < n; ++i)
          if (!update(p, d, nullptr, why)) return {r.check, false, why};
        end[level] = p.stress;
      }
      double coarse = 0.0, fine = 0.0;
      const double scale = std::max(largest(end[2]), 1.0);
      for (int k = 0; k < kVoigt; ++k) {
        coarse = std::max(coarse, std::fabs(end[0][k] - end[1][k]) / scale);
        fine = std::max(fine, std::fabs(end[1][k] - end[2][k]) / scale);
      }
      const bool exact = fine <= 1e-10;
      const double observed = exact ? INFINITY : std::log2(coarse / fine);
      const bool ok = exact || (fine <= o_.tolerance && observed >= 0.8 * o_.order);
      r.passed = r.passed && ok;
      detail << (detail.tellp() > 0 ? "; " : "") << "|s_4N - s_2N| = " << text(fine)
             << " of the stress" << (exact ? " (round-off)" : ", observed order " + text(observed));
    }
    r.detail = detail.str() + " (N = " + std::to_string(o_.path_increments) + ", declared order " +
               text(o_.order) + ", tolerance " + text(o_.tolerance) + ")";
    return r;
  }

  // Random paths; the points they end at are kept for the next checks.
  LawCheckResult random_paths(const std::vector<Point>& starts, Random& random,
                              std::vector<Point>& ends) const {
    LawCheckResult r{"random paths", true, ""};
    double worst = -INFINITY;
    bool declared = true;
    long on_surface = 0, updates = 0;  // increments that ended on the surface (plastic)
    for (const Point& start : starts)
      for (int path = 0; path < o_.paths; ++path) {
        Point p = start;
        // each path drifts along a direction of its own (so that most reach the surface), with
        // a random increment on top
        const Stress drift = random_increment(random, o_.dimension, 0.7 * o_.strain_increment);
        for (int i = 0; i < o_.increments; ++i) {
          std::string why;
          Stress d = random_increment(random, o_.dimension, 0.3 * o_.strain_increment);
          for (int k = 0; k < kVoigt; ++k) d[k] += drift[k];
          if (!update(p, d, nullptr, why))
            return {r.check, false,
                    "path " + std::to_string(path) + ", increment " + std::to_string(i + 1) + ": " +
                        why};
          const double f = law_.yield_function(p.stress.data(), p.state.data());
          if (std::isnan(f)) {
            declared = false;
            continue;
          }
          const double scale = std::max(largest(p.stress), 1.0);
          worst = std::max(worst, f / scale);
          ++updates;
          if (f >= -1e-6 * scale) ++on_surface;
          if (f > 1e-6 * scale) {
            std::ostringstream msg;
            msg << "path " << path << ", increment " << i + 1 << ": the stress lies outside the "
                << "yield surface, f = " << f << " Pa (" << f / scale << " of the stress)";
            return {r.check, false, msg.str()};
          }
        }
        ends.push_back(p);
      }
    r.detail = std::to_string(starts.size() * o_.paths) + " paths of " +
               std::to_string(o_.increments) + " increments: no NaN, no failure" +
               (declared ? ", largest f " + text(worst) + " of the stress (limit 1e-6); " +
                               text(100.0 * static_cast<double>(on_surface) /
                                    static_cast<double>(std::max(updates, 1L))) +
                               " % of the increments ended on the surface"
                         : "; the law declares no yield function");
    return r;
  }

  LawCheckResult wave_modulus(const std::vector<Point>& points, Random& random) const {
    LawCheckResult r{"wave modulus", true, ""};
    double worst = 0.0;
    const double h = 1e-7;
    for (const Point& start : points)
      for (int n = 0; n < 4; ++n) {
        Eigen::Vector3d u(random.normal(), random.normal(),
                          o_.dimension == 3 ? random.normal() : 0.0);
        u.normalize();
        const Eigen::Matrix3d nn = u * u.transpose();
        const Stress d = voigt(-h * nn);  // a small compression along n
        Point p = start;
        double modulus = 0.0;
        std::string why;
        if (!update(p, d, &modulus, why)) return {r.check, false, why};
        if (!(modulus > 0.0 && std::isfinite(modulus)))
          return {r.check, false, "max_wave_modulus is " + text(modulus) + " Pa"};
        const Eigen::Matrix3d change = tensor(p.stress) - tensor(start.stress);
        const double stiffness = -(u.transpose() * change * u)(0) / h;
        worst = std::max(worst, stiffness / modulus);
      }
    r.passed = worst <= 1.0 + 1e-6;
    r.detail = "largest n.(d sigma).n / (h max_wave_modulus) " + text(worst) + " (limit 1 + 1e-6)";
    return r;
  }

  LawCheckResult threads(const std::vector<Point>& points, Random& random) const {
    LawCheckResult r{"threads", true, ""};
    const std::size_t count = std::max<std::size_t>(points.size(), 64);
    const std::size_t vars = law_.state_variables().size();
    std::vector<double> stress(count * kVoigt), state(count * vars), increment(count * kVoigt);
    std::vector<double> density(count, o_.density), strain(count * kVoigt, 0.0);
    std::vector<double> spin(count * kSpin, 0.0), position(count * o_.dimension, 0.0);
    for (std::size_t i = 0; i < count; ++i) {
      const Point& p = points[i % points.size()];
      std::copy(p.stress.begin(), p.stress.end(), &stress[i * kVoigt]);
      std::copy(p.state.begin(), p.state.end(), state.begin() + static_cast<long>(i * vars));
      const Stress d = random_increment(random, o_.dimension, 10.0 * o_.strain_increment);
      std::copy(d.begin(), d.end(), &increment[i * kVoigt]);
    }
    // F = I at the start of the increment and I + d_eps at its end (small strain, no rotation)
    std::vector<double> F_old(count * 9, 0.0), F_new(count * 9, 0.0);
    const int voigt[3][3] = {{XX, XY, XZ}, {XY, YY, YZ}, {XZ, YZ, ZZ}};
    for (std::size_t i = 0; i < count; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          F_old[i * 9 + a * 3 + b] = a == b;
          F_new[i * 9 + a * 3 + b] = (a == b) + increment[i * kVoigt + voigt[a][b]];
        }
    auto run = [&](std::vector<double>& s, std::vector<double>& st, std::size_t begin,
                   std::size_t end, std::string& why) {
      MaterialPointBatch b;
      b.count = static_cast<Index>(end - begin);
      b.dimension = o_.dimension;
      b.stress = &s[begin * kVoigt];
      b.strain_increment = &increment[begin * kVoigt];
      b.rotation_increment = &spin[begin * kSpin];
      b.state = vars ? &st[begin * vars] : nullptr;
      b.density = &density[begin];
      b.dt = 1.0;
      b.strain = &strain[begin * kVoigt];
      b.position = &position[begin * o_.dimension];
      if (law_.needs_deformation_gradient()) {
        b.deformation_gradient_old = &F_old[begin * 9];
        b.deformation_gradient = &F_new[begin * 9];
      }
      b.first_point = static_cast<Index>(begin);
      try {
        law_.update(b);
      } catch (...) {
        why = detail::exception_text(std::current_exception());
      }
      if (b.failed >= 0) why = b.failure;
    };
    std::vector<double> s1 = stress, st1 = state, s2 = stress, st2 = state;
    std::string why1, why2, why3;
    run(s1, st1, 0, count, why1);
    const std::size_t half = count / 2;
    std::thread other([&] { run(s2, st2, half, count, why3); });
    run(s2, st2, 0, half, why2);
    other.join();
    for (const std::string* why : {&why1, &why2, &why3})
      if (!why->empty()) return {r.check, false, *why};
    // bit for bit (memcmp: NaN == NaN too); a law without state variables has no st arrays
    const bool same =
        std::memcmp(s1.data(), s2.data(), s1.size() * sizeof(double)) == 0 &&
        (st1.empty() || std::memcmp(st1.data(), st2.data(), st1.size() * sizeof(double)) == 0);
    r.passed = same;
    r.detail = same ? std::to_string(count) +
                          " points: one batch on one thread and two halves "
                          "on two threads agree to the bit"
                    : "one thread and two threads differ";
    return r;
  }

 private:
  const ConstitutiveLaw& law_;
  const LawCheckOptions& o_;
};

}  // namespace

std::vector<LawCheckResult> check_law(const ConstitutiveLaw& law, const LawCheckOptions& options) {
  const Checker checker(law, options);
  std::string why;
  const std::vector<Point> starts = checker.starts(why);
  if (starts.empty()) return {{"initial state", false, why}};
  Random random(options.seed);
  std::vector<LawCheckResult> results;
  results.push_back(checker.zero_increment(starts));
  results.push_back(checker.objectivity(starts, random));
  results.push_back(checker.convergence(starts));
  std::vector<Point> ends = starts;
  results.push_back(checker.random_paths(starts, random, ends));
  results.push_back(checker.wave_modulus(ends, random));
  results.push_back(checker.threads(ends, random));
  return results;
}

}  // namespace tsuchi

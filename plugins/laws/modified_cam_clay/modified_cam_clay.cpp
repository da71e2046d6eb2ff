// `modified_cam_clay`: the Modified Cam Clay model (Roscoe & Burland 1968) with pressure-
// dependent elasticity, integrated by an implicit (backward Euler, closest point) return map.
// Inside the law p = -tr(sigma)/3 and the strains' volumetric part eps_v = -tr(eps) are
// compression positive; q = sqrt(3 J2). docs/theory.md, "Modified Cam Clay", has the details.
//   yield surface   f = q^2 / M^2 + p (p - p_c)                       (an ellipse in p-q)
//   flow rule       associated: d_eps_p = d_phi df/dsigma
//   hardening       d p_c = v p_c / (lambda - kappa) d_eps_v^p         (isotropic NCL slope lambda)
//   elasticity      K = v p / kappa, G = 3 K (1 - 2 nu) / (2 (1 + nu))  (swelling slope kappa)
//   M               given, or from the critical-state friction angle in triaxial compression,
//                   M = 6 sin(phi_cs) / (3 - sin(phi_cs))
// Integration over an increment (exact for a constant specific volume): the specific volume
// follows the total volumetric strain exactly, v_{n+1} = v_n exp(tr d_eps), and the increment
// uses its secant value v_bar = (v_n - v_{n+1}) / d_eps_v, so that
//   p   = p_n exp(v_bar d_eps_v^e / kappa),  p_c = p_c,n exp(v_bar d_eps_v^p / (lambda - kappa))
// put an isotropic path exactly on the e-ln p lines (de = -lambda d ln p on the NCL, -kappa on
// a swelling line) whatever the increment's size. G is taken at the start of the increment
// (from max(p_n, p_min)), so the deviatoric return is radial, s = s_trial / (1 + 6 G d_phi /
// M^2). The consistency condition is one equation in d_phi, solved by Newton iteration inside
// a bracket [0, d_phi_hi] (bisection where a Newton step leaves it: F(0) > 0 and F(inf) < 0
// always, so a root is always bracketed); for each d_phi the plastic volumetric strain
// x = d_phi (2 p - p_c) is the root of a strictly increasing scalar function, found the same
// way. No convergence in 200 iterations: the point fails (b.failed).
// Low pressures: below p_min the bulk modulus stays at K_min = v p_min / kappa (p is linear in
// the elastic volumetric strain there, continuing smoothly into tension), the shear modulus is
// taken at max(p, p_min), and p_c never falls below p_min. A trial stress in tension lies
// outside every ellipse and returns to it (to the apex p = q = 0 for a stretched point, with
// plastic dilation softening p_c): the law never holds a tensile mean stress and stays finite.
// Initial state (set_initial_state): p_c = OCR times the p_c of the ellipse through the
// initial stress, p_y = p + q^2 / (M^2 p) (for an isotropic start the isotropic OCR on p), or
// the given preconsolidation_pressure; at least p_min. The void ratio is e0 at the start, or
// from the NCL and a swelling line: e = N - lambda ln p_c + kappa ln(p_c / max(p, p_min)) - 1
// (pressures in kPa). A start outside the surface (f > 1e-9 of its scale) is refused.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"
#include "tsuchi/stress.hpp"

namespace {

using namespace tsuchi;

constexpr double kDegree = M_PI / 180.0;
constexpr double kKilopascal = 1000.0;  // N's reference pressure
constexpr int kIterations = 200;
// exp() arguments are capped here (a trial far outside the bracket must not overflow)
constexpr double kLargestExponent = 600.0;

struct Parameters {
  Schema schema;
  Parameter<double> lambda =
      schema.real("lambda", "1", "slope of the normal compression line in e-ln p").above(0.0);
  Parameter<double> kappa =
      schema.real("kappa", "1", "slope of the swelling lines in e-ln p (below lambda)").above(0.0);
  Parameter<double> M =
      schema.real("M", "1", "critical state stress ratio q/p").above(0.0).optional();
  Parameter<double> friction_angle_cs =
      schema
          .real("friction_angle_cs", "deg",
                "critical state friction angle: M = 6 sin(phi) / (3 - sin(phi)), triaxial "
                "compression")
          .above(0.0)
          .below(90.0)
          .optional();
  Parameter<double> poisson_ratio =
      schema.real("poisson_ratio", "1", "Poisson's ratio nu: G = 3 K (1 - 2 nu) / (2 (1 + nu))")
          .at_least(0.0)
          .below(0.5);
  Parameter<double> e0 =
      schema.real("e0", "1", "void ratio at the initial state (every point)").above(0.0).optional();
  Parameter<double> N = schema
                            .real("N", "1",
                                  "specific volume of the normal compression line at p = 1 kPa "
                                  "(v = N - lambda ln p): the void ratio from each point's p_c, p")
                            .above(1.0)
                            .optional();
  Parameter<double> OCR = schema
                              .real("OCR", "1",
                                    "overconsolidation ratio on the ellipse: p_c = OCR times the "
                                    "p_c of the ellipse through the initial stress")
                              .at_least(1.0)
                              .optional();
  Parameter<double> preconsolidation_pressure =
      schema
          .real("preconsolidation_pressure", "Pa", "initial p_c of every point (the ellipse's tip)")
          .above(0.0)
          .optional();
  Parameter<double> p_min = schema
                                .real("p_min", "Pa",
                                      "the smallest pressure the moduli and p_c use: K = v "
                                      "max(p, p_min) / kappa, p_c >= p_min")
                                .above(0.0)
                                .fallback(1000.0);
  Parameters() {
    schema.exactly_one_of({"M", "friction_angle_cs"}, "the critical state");
    schema.exactly_one_of({"e0", "N"}, "the void ratio");
    schema.exactly_one_of({"OCR", "preconsolidation_pressure"}, "the preconsolidation");
  }
};
const Parameters& parameters() {
  static const Parameters declared;
  return declared;
}

const std::vector<StateVariable> kStateVariables = {
    {"preconsolidation_pressure", 0.0,
     "p_c, the tip of the yield ellipse (set from OCR or given; at least p_min)", "Pa"},
    {"void_ratio", 0.0, "e = v - 1 (set from e0 or from N)", "1"},
    {"plastic_volumetric_strain", 0.0, "accumulated, compression positive", "1"},
    {"plastic_shear_strain", 0.0, "accumulated eps_q^p = sqrt(2/3 e_p:e_p)", "1"}};
enum State { kPc = 0, kVoid = 1, kPlasticVolume = 2, kPlasticShear = 3, kStateCount = 4 };

// The elastic volumetric law, dp = K d_eps_v^e with K = v max(p, p_min) / kappa: the pressure
// reached from p0 by the elastic strain eps (compression positive); c = v / kappa.
double elastic_pressure(double p0, double eps, double c, double p_min) {
  if (p0 >= p_min) {
    const double p = p0 * std::exp(std::min(c * eps, kLargestExponent));
    if (p >= p_min) return p;
    return p_min + c * p_min * (eps - std::log(p_min / p0) / c);  // below p_min: linear
  }
  const double p = p0 + c * p_min * eps;
  if (p <= p_min) return p;
  return p_min * std::exp(std::min(c * eps - (p_min - p0) / p_min, kLargestExponent));
}

// The elastic strain that takes p0 to zero (compression positive: negative for p0 > 0).
double elastic_strain_to_zero(double p0, double c, double p_min) {
  if (p0 >= p_min) return (std::log(p_min / p0) - 1.0) / c;
  return -p0 / (c * p_min);
}

// The root of f in [lo, hi], where f goes from negative to positive (`increasing`) or from
// positive to negative, from x: Newton steps where they stay inside the bracket and at least halve
// the step before the last, bisection otherwise (Numerical Recipes' rtsafe). f(x, slope) returns
// the value and sets the derivative. ok = false if 200 iterations do not converge.
template <class F>
double safeguarded_newton(F&& f, double lo, double hi, double x, bool increasing, bool& ok) {
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  double step = hi - lo, previous = step;
  double slope = 0.0;
  double value = f(x, slope);
  const double sign = increasing ? 1.0 : -1.0;
  for (int it = 0; it < kIterations; ++it) {
    if (value == 0.0) return x;
    (sign * value < 0.0 ? lo : hi) = x;
    const double newton = x - value / slope;
    if (!(newton > lo && newton < hi) || std::fabs(2.0 * value) > std::fabs(previous * slope)) {
      previous = step;
      step = 0.5 * (hi - lo);
      x = lo + step;
    } else {
      previous = step;
      step = std::fabs(newton - x);
      x = newton;
    }
    if (step <= 1e-16 + 1e-15 * std::fabs(x) ||
        hi - lo <= 1e-16 + 1e-15 * std::max(std::fabs(lo), std::fabs(hi)))
      return x;
    value = f(x, slope);
  }
  ok = false;
  return x;
}

double shear_over_bulk(double nu) {
  return 1.5 * (1.0 - 2.0 * nu) / (1.0 + nu);
}

class ModifiedCamClay final : public ConstitutiveLaw {
 public:
  explicit ModifiedCamClay(const ParameterSet& p) {
    const Parameters& d = parameters();
    lambda_ = p[d.lambda];
    kappa_ = p[d.kappa];
    if (!(kappa_ < lambda_)) p.fail(d.kappa, "must be below lambda");
    if (p.has(d.M)) {
      M_ = p[d.M];
    } else {
      const double s = std::sin(p[d.friction_angle_cs] * kDegree);
      M_ = 6.0 * s / (3.0 - s);
    }
    nu_ = p[d.poisson_ratio];
    has_e0_ = p.has(d.e0);
    e0_ = has_e0_ ? p[d.e0] : NAN;
    N_ = has_e0_ ? NAN : p[d.N];
    has_ocr_ = p.has(d.OCR);
    ocr_ = has_ocr_ ? p[d.OCR] : NAN;
    pc0_ = has_ocr_ ? NAN : p[d.preconsolidation_pressure];
    p_min_ = p[d.p_min];
    if (!has_ocr_ && pc0_ < p_min_) p.fail(d.preconsolidation_pressure, "must be at least p_min");
  }

  std::vector<StateVariable> state_variables() const override { return kStateVariables; }
  // For the law test kit: (q^2 / M^2 + p (p - p_c)) / p_c, in Pa, <= 0 inside the ellipse.
  double yield_function(const double* s, const double* state) const override {
    const double p = -mean_stress(s), q = std::sqrt(3.0 * second_invariant(s));
    return yield_function(p, q, state[kPc]) / std::max(state[kPc], p_min_);
  }

  // For the first time step only (later steps use the batch's max_wave_modulus): the modulus
  // at p = max(10 MPa, the given p_c) with the largest plausible specific volume (1 + e0, or
  // N), an overestimate for soils, so that the first step is no longer than a stable one.
  double initial_wave_modulus() const override {
    const double p = std::max(10.0e6, has_ocr_ ? 0.0 : pc0_);
    return wave_modulus(p, has_e0_ ? 1.0 + e0_ : N_);
  }
  // Jaky (1944) with the critical-state friction angle: K0 = 1 - sin(phi_cs), sin(phi_cs) =
  // 3 M / (6 + M).
  double at_rest_earth_pressure() const override { return 1.0 - 3.0 * M_ / (6.0 + M_); }

  void set_initial_state(InitialStateBatch& b) const override {
    for (Index i = 0; i < b.count; ++i) {
      const double* s = &b.stress[i * kVoigt];
      double* state = &b.state[i * kStateCount];
      const double p = -mean_stress(s), q = std::sqrt(3.0 * second_invariant(s));
      double pc = pc0_;
      if (has_ocr_) {
        const double through = p > 0.0 ? p + q * q / (M_ * M_ * p) : 0.0;  // the ellipse's p_c
        pc = std::max(ocr_ * through, p_min_);
      }
      const double f = yield_function(p, q, pc);
      const double scale = std::max({pc, std::fabs(p), q / M_});
      if (!(f <= 1e-9 * scale * scale)) {
        refuse(b, i,
               "p = %.6g Pa, q = %.6g Pa lies outside the yield surface of p_c = %.6g Pa (M = "
               "%.6g)",
               p, q, pc, M_);
        continue;
      }
      double e = e0_;
      if (!has_e0_) {
        e = N_ - lambda_ * std::log(pc / kKilopascal) +
            kappa_ * std::log(pc / std::max(p, p_min_)) - 1.0;
        if (!(e > 0.0))
          refuse(b, i,
                 "the normal compression line gives a void ratio of %.6g at p = %.6g Pa, p_c = "
                 "%.6g Pa (N = %.6g is too small)",
                 e, p, pc, N_);
      }
      state[kPc] = pc;
      state[kVoid] = e;
      state[kPlasticVolume] = 0.0;
      state[kPlasticShear] = 0.0;
    }
  }

  void update(MaterialPointBatch& b) const override {
    double largest = 0.0;
    for (Index i = 0; i < b.count; ++i) {
      double* s = &b.stress[i * kVoigt];
      double* state = &b.state[i * kStateCount];
      const double start[kVoigt] = {s[0], s[1], s[2], s[3], s[4], s[5]};
      const double pc = state[kPc];
      if (!update_point(s, state, &b.strain_increment[i * kVoigt])) {
        b.failed = i;
        char text[240];
        std::snprintf(text, sizeof text,
                      "modified_cam_clay: the return map did not converge (or met a non-finite "
                      "value) from p = %.6g Pa, q = %.6g Pa, p_c = %.6g Pa",
                      -mean_stress(start), std::sqrt(3.0 * second_invariant(start)), pc);
        b.failure = text;
        b.max_wave_modulus = std::max(largest, initial_wave_modulus());
        return;
      }
      largest = std::max(largest, wave_modulus(-mean_stress(s), 1.0 + state[kVoid]));
    }
    b.max_wave_modulus = largest > 0.0 ? largest : wave_modulus(p_min_, 1.0);
  }

 private:
  // The batch's first refused point, and why (printf-formatted); later ones are not kept.
  template <class... Values>
  static void refuse(InitialStateBatch& b, Index i, const char* format, Values... values) {
    if (b.refused >= 0) return;
    char text[200];
    std::snprintf(text, sizeof text, format, values...);
    b.refused = i;
    b.refusal = text;
  }
  double yield_function(double p, double q, double pc) const {
    return q * q / (M_ * M_) + p * (p - pc);
  }
  // K + 4G/3 at pressure p and specific volume v.
  double wave_modulus(double p, double v) const {
    const double bulk = std::max(v, 1e-3) * std::max(p, p_min_) / kappa_;
    return bulk * (1.0 + 4.0 / 3.0 * shear_over_bulk(nu_));
  }

  // One point: stress s (tension positive, in/out), its state, the strain increment d.
  bool update_point(double* s, double* state, const double* d) const {
    const double p_n = -mean_stress(s);
    const double v_n = 1.0 + state[kVoid];
    const double volume = d[XX] + d[YY] + d[ZZ];  // tension positive
    const double eps_v = -volume;                 // compression positive
    // v_{n+1} = v_n exp(tr d); the secant specific volume of the increment:
    const double growth = std::expm1(volume);  // v_{n+1} / v_n - 1
    const double v_bar = eps_v != 0.0 ? v_n * growth / volume : v_n;
    const double c = v_bar / kappa_;              // dp/d_eps_v^e = c max(p, p_min)
    const double h = v_bar / (lambda_ - kappa_);  // dp_c/d_eps_v^p = h p_c
    const double shear = shear_over_bulk(nu_) * c * std::max(p_n, p_min_);  // G, from the start
    const double p_t = elastic_pressure(p_n, eps_v, c, p_min_);
    double trial[kVoigt];  // the elastic trial, as increments of s (exact for a zero increment)
    const double d_mean = volume / 3.0;
    for (int k = 0; k < 3; ++k) trial[k] = s[k] - (p_t - p_n) + 2.0 * shear * (d[k] - d_mean);
    for (int k = 3; k < kVoigt; ++k) trial[k] = s[k] + 2.0 * shear * d[k];
    const double q_t = std::sqrt(3.0 * second_invariant(trial));
    const double pc_n = std::max(state[kPc], p_min_);
    const double f_t = yield_function(p_t, q_t, pc_n);
    const double scale_t = std::max({pc_n, std::fabs(p_t), q_t / M_});
    state[kVoid] += v_n * growth;
    if (!(std::isfinite(f_t) && std::isfinite(state[kVoid]))) return false;
    if (f_t <= 1e-10 * scale_t * scale_t) {  // elastic
      for (int k = 0; k < kVoigt; ++k) s[k] = trial[k];
      return true;
    }

    // Plastic: d_phi >= 0 with F(d_phi) = f(p, q, p_c) = 0, where
    //   q = q_t / (1 + 6 G d_phi / M^2), x = d_eps_v^p = d_phi (2 p - p_c),
    //   p = P(eps_v - x) (the elastic law from p_n), p_c = max(p_min, p_c,n exp(h x)).
    const double m2 = M_ * M_;
    auto pc_of = [&](double x) {
      return std::max(p_min_, pc_n * std::exp(std::min(h * x, kLargestExponent)));
    };
    auto p_of = [&](double x) { return elastic_pressure(p_n, eps_v - x, c, p_min_); };
    const double x_zero = eps_v - elastic_strain_to_zero(p_n, c, p_min_);  // p(x_zero) = 0
    // As d_phi grows, x tends to x_limit, where 2 p = p_c (the ellipse's top); on the
    // exponential branches x_limit = ln(2 p_t / p_c,n) / (c + h).
    const double x_limit = std::log(std::max(2.0 * p_t, 1e-300) / pc_n) / (c + h);
    auto g_of = [&](double dphi, double x) { return x - dphi * (2.0 * p_of(x) - pc_of(x)); };
    // The plastic volumetric strain of d_phi > 0: the root of the increasing
    // g(x) = x - d_phi (2 p(x) - p_c(x)), bracketed by [0, 2 d_phi p_t] (wet side, g(0) < 0)
    // or [min(0, x_zero) - d_phi p_c,n, 0] (dry side), and by x_limit where it lies between.
    auto solve_x = [&](double dphi, double x, bool& ok) {
      const double g0 = -dphi * (2.0 * p_t - pc_n);
      if (g0 == 0.0) return 0.0;
      double lo = g0 < 0.0 ? 0.0 : std::min(0.0, x_zero) - dphi * pc_n;
      double hi = g0 < 0.0 ? 2.0 * dphi * p_t : 0.0;
      if (x_limit > lo && x_limit < hi) {
        const double g = g_of(dphi, x_limit);
        (g > 0.0 ? hi : lo) = x_limit;
      }
      return safeguarded_newton(
          [&](double y, double& slope) {
            const double p = p_of(y), pc = pc_of(y);
            slope = 1.0 + dphi * (2.0 * c * std::max(p, p_min_) + (pc > p_min_ ? h * pc : 0.0));
            return y - dphi * (2.0 * p - pc);
          },
          lo, hi, x, true, ok);
    };
    struct Evaluation {
      double x, p, pc, q, F, slope;
    };
    auto evaluate = [&](double dphi, double x_guess, bool& ok) {
      Evaluation e;
      e.x = dphi > 0.0 ? solve_x(dphi, x_guess, ok) : 0.0;
      e.p = p_of(e.x);
      e.pc = pc_of(e.x);
      const double factor = 1.0 + 6.0 * shear * dphi / m2;
      e.q = q_t / factor;
      e.F = yield_function(e.p, e.q, e.pc);
      // dF/d_phi, x(d_phi) by implicit differentiation of g(x, d_phi) = 0
      const double bulk = c * std::max(e.p, p_min_);
      const double hardening = e.pc > p_min_ ? h * e.pc : 0.0;
      const double dx = (2.0 * e.p - e.pc) / (1.0 + dphi * (2.0 * bulk + hardening));
      const double dq = -q_t * (6.0 * shear / m2) / (factor * factor);
      e.slope = 2.0 * e.q * dq / m2 - (2.0 * e.p - e.pc) * bulk * dx - e.p * hardening * dx;
      return e;
    };
    // F decreases from f_t > 0 at d_phi = 0 to -p^2 < 0 as d_phi grows: find an upper end of
    // the bracket by Newton steps or by growing it, then iterate inside it.
    bool ok = true;
    double lo = 0.0, hi = INFINITY, dphi = 0.0;
    Evaluation now = evaluate(0.0, 0.0, ok);
    auto converged = [&](const Evaluation& e) {
      const double scale = std::max({e.pc, std::fabs(e.p), e.q / M_});
      return std::fabs(e.F) <= 1e-12 * scale * scale;
    };
    bool done = false;
    for (int it = 0; it < kIterations && ok && !done && !(hi < INFINITY); ++it) {
      double next = now.slope < 0.0 ? dphi - now.F / now.slope : NAN;
      if (!(next > lo && std::isfinite(next))) next = lo > 0.0 ? 4.0 * lo : m2 / (6.0 * shear);
      dphi = next;
      now = evaluate(dphi, now.x, ok);
      if (!std::isfinite(now.F)) return false;
      done = converged(now);
      (now.F > 0.0 ? lo : hi) = dphi;
    }
    if (!ok || !(done || hi < INFINITY)) return false;
    if (!done) {
      Evaluation at = now;
      dphi = safeguarded_newton(
          [&](double y, double& slope) {
            at = evaluate(y, at.x, ok);
            slope = at.slope;
            return converged(at) ? 0.0 : at.F;  // close enough: a root
          },
          lo, hi, dphi, false, ok);
      if (!ok) return false;
      now = evaluate(dphi, at.x, ok);
      if (!ok) return false;
    }
    const double factor = q_t > 0.0 ? now.q / q_t : 0.0;
    const double trial_mean = mean_stress(trial);
    for (int k = 0; k < 3; ++k) s[k] = -now.p + factor * (trial[k] - trial_mean);
    for (int k = 3; k < kVoigt; ++k) s[k] = factor * trial[k];
    state[kPc] = now.pc;
    state[kPlasticVolume] += now.x;
    state[kPlasticShear] += 2.0 * dphi * now.q / m2;
    return std::isfinite(now.p) && std::isfinite(now.q);
  }

  double lambda_ = 0.0, kappa_ = 0.0, M_ = 0.0, nu_ = 0.0;
  bool has_e0_ = false, has_ocr_ = false;
  double e0_ = NAN, N_ = NAN, ocr_ = NAN, pc0_ = NAN, p_min_ = 1000.0;
};

}  // namespace

TSUCHI_PLUGIN("modified_cam_clay", registry) {
  registry.add_law<ModifiedCamClay>(
      "modified_cam_clay",
      "Modified Cam Clay (Roscoe & Burland 1968): elliptical yield surface, e-ln p hardening, "
      "pressure-dependent elasticity, implicit return map",
      parameters().schema, kStateVariables);
}

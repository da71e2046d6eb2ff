// `gravity`: a uniform body force b (eq. 61b: f_i^ext = sum_p M_p b N_i = m_i b), times an
// amplitude in time (a time function evaluated at mid-step; {half_cosine_ramp: T} so that a
// body settles without a shock).
// Reaction: the total body force applied [N].
#include <array>
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
class Gravity final : public Load<Dim> {
 public:
  explicit Gravity(const ParameterSet& p) : amplitude_(p.time_function("amplitude")) {
    const auto& g = p.real_list("acceleration");
    for (int d = 0; d < Dim; ++d) acceleration_[d] = g[d];
  }
  void add_forces(const LoadView<Dim>& view) override {
    const Grid<Dim>& grid = view.grid;
    double* force = view.force;
    const double f = amplitude_.value(view.context.time + 0.5 * view.context.dt);
    const Index n = grid.node_count();
    double total_mass = 0.0;
#pragma omp parallel for schedule(static) if (n > 65536)
    for (Index i = 0; i < n; ++i)
      for (int d = 0; d < Dim; ++d) force[i * Dim + d] += grid.mass[i] * f * acceleration_[d];
    for (Index i = 0; i < n; ++i) total_mass += grid.mass[i];
    view.reduce.sum(&total_mass, 1);
    for (int d = 0; d < Dim; ++d) reaction_[d] = total_mass * f * acceleration_[d];
  }

  std::vector<std::string> reaction_names() const override {
    return force_component_names<Dim>();
  }
  const double* reactions() const override {
    return reaction_.data();
  }

 private:
  TimeFunction amplitude_;
  std::array<double, Dim> acceleration_{};
  std::array<double, Dim> reaction_{};
};

Schema schema() {
  Schema s;
  s.real_list("acceleration", "m/s^2", "gravitational acceleration vector, e.g. [0, -9.81]")
      .length(-1);
  add_amplitude_parameter(s, "gravity");
  return s;
}

}  // namespace

TSUCHI_PLUGIN("gravity", registry) {
  registry.add_condition<Gravity>(
      "gravity", "Uniform body force (gravity), times an amplitude in time", schema());
}

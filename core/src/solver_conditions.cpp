// Phases: the conditions (docs/theory.md, "Conditions: loads, constraints, probes"): probes
// measure, constraints emit their rows, loads add forces, and the core applies the rows at
// USF's v^k, in the grid update and after the MUSL re-map.
#include "tsuchi/solver.hpp"

#include "solver_internal.hpp"

namespace tsuchi {

using namespace detail;

template <int Dim>
StepContext Solver<Dim>::context_of(std::size_t c, double dt) const {
  return StepContext{step, condition_started_.empty() ? time : time - condition_started_[c], dt};
}

template <int Dim>
void Solver<Dim>::measure_probes(double dt) {
  PhaseTimer timer(phase_seconds_[kConditionPhase]);
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    if (conditions[c]->kind() != ConditionKind::probe || !condition_active(c)) continue;
    const ProbeView<Dim> view{grid, particles, stencils, context_of(c, dt), reducer_};
    static_cast<Probe<Dim>&>(*conditions[c]).measure(view);
  }
}

template <int Dim>
void Solver<Dim>::collect_constraints(double dt) {
  PhaseTimer timer(phase_seconds_[kConditionPhase]);
  constraints_.begin(static_cast<int>(conditions.size()));  // none left from a step that threw
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    if (conditions[c]->kind() != ConditionKind::constraint || !condition_active(c)) continue;
    const ConstraintView<Dim> view{grid, particles, stencils, context_of(c, dt), reducer_};
    static_cast<Constraint<Dim>&>(*conditions[c])
        .emit(view, constraints_.rows_of(static_cast<int>(c)));
  }
  constraints_.prepare(grid, [this](int c) { return conditions[c].name; });
}

template <int Dim>
void Solver<Dim>::apply_loads(LoadPoint point, double dt) {
  PhaseTimer timer(phase_seconds_[kConditionPhase]);
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    if (conditions[c]->kind() != ConditionKind::load || !condition_active(c)) continue;
    Load<Dim>& load = static_cast<Load<Dim>&>(*conditions[c]);
    if (load.point() != point) continue;
    const LoadView<Dim> view{{grid, particles, stencils, context_of(c, dt), reducer_},
                             grid.force.data()};
    load.add_forces(view);
  }
}

template <int Dim>
void Solver<Dim>::constrain_mapped_velocity() {
  PhaseTimer timer(phase_seconds_[kConditionPhase]);
  constraints_.constrain_mapped_velocity(grid);
  if (grid.fields > 1) resolve_velocity_fields(0.0);
}

template <int Dim>
void Solver<Dim>::constrain_grid_velocity(double dt) {
  PhaseTimer timer(phase_seconds_[kConditionPhase]);
  constraints_.constrain_grid_velocity(grid, dt);
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    if (conditions[c]->kind() != ConditionKind::constraint || !condition_active(c)) continue;
    double* force = constraints_.force(static_cast<int>(c));
    reducer_.sum(force, Dim);
    static_cast<Constraint<Dim>&>(*conditions[c]).record(force);
  }
  if (grid.fields > 1) resolve_velocity_fields(dt);
}

template <int Dim>
void Solver<Dim>::constrain_remapped_velocity() {
  PhaseTimer timer(phase_seconds_[kConditionPhase]);
  constraints_.constrain_remapped_velocity(grid);
  if (grid.fields > 1) resolve_velocity_fields(0.0);
}

template StepContext Solver<2>::context_of(std::size_t c, double dt) const;
template StepContext Solver<3>::context_of(std::size_t c, double dt) const;
template void Solver<2>::measure_probes(double dt);
template void Solver<3>::measure_probes(double dt);
template void Solver<2>::collect_constraints(double dt);
template void Solver<3>::collect_constraints(double dt);
template void Solver<2>::apply_loads(LoadPoint point, double dt);
template void Solver<3>::apply_loads(LoadPoint point, double dt);
template void Solver<2>::constrain_mapped_velocity();
template void Solver<3>::constrain_mapped_velocity();
template void Solver<2>::constrain_grid_velocity(double dt);
template void Solver<3>::constrain_grid_velocity(double dt);
template void Solver<2>::constrain_remapped_velocity();
template void Solver<3>::constrain_remapped_velocity();

}  // namespace tsuchi

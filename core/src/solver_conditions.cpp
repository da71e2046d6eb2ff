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
    std::vector<double>& added = load_force_[c];  // for the energy ledger
    added.assign(grid.force.begin(), grid.force.end());
    load.add_forces(view);
    for (std::size_t i = 0; i < added.size(); ++i) added[i] = grid.force[i] - added[i];
    load_applied_[c] = 1;
  }
}

// The work of each load's force over the step at the nodes' mean velocity (v^k + v^L) / 2 =
// v^L - a dt / 2, after the constraints (a node they hold does no work, whatever the forces):
// with the reactions' work at the same velocities the forces' work adds up to the grid's
// change of kinetic energy m (v^L^2 - v^k^2) / 2. In node order (thread-independent).
template <int Dim>
void Solver<Dim>::book_load_work(double dt) {
  // Where fields move apart, a load's force is shared by mass (update_grid): its work is at
  // the fields' mass-weighted mean velocity.
  auto mean_velocity = [&](Index i) {  // component i = n * Dim + d
    const Index n = i / Dim;
    const int d = static_cast<int>(i % Dim);
    if (grid.fields == 1 || !grid.apart(n))
      return grid.velocity[i] - 0.5 * dt * grid.acceleration[i];
    double v = 0.0;
    for (int f = 0; f < grid.fields; ++f) {
      const Index k = grid.field_node(f, static_cast<NodeId>(n)) * Dim + d;
      v += grid.field_mass[grid.field_node(f, static_cast<NodeId>(n))] *
           (grid.field_velocity[k] - 0.5 * dt * grid.field_acceleration[k]);
    }
    return grid.mass[n] > 0.0 ? v / grid.mass[n] : 0.0;
  };
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    if (!load_applied_[c]) continue;
    load_applied_[c] = 0;
    const std::vector<double>& f = load_force_[c];
    double work = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f[i] != 0.0) work += f[i] * mean_velocity(static_cast<Index>(i));
    condition_work_[c] += work * dt;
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
  if (grid.fields > 1) {
    field_velocity_before_.assign(grid.field_velocity.begin(), grid.field_velocity.end());
    resolve_velocity_fields(dt);
    contact_work_ += contact_work_of_step(dt);
    for (std::size_t c = 0; c < conditions.size(); ++c) {  // the rigid bodies' side
      if (conditions[c]->kind() != ConditionKind::rigid_body) continue;
      const auto& body = static_cast<const RigidBody<Dim>&>(*conditions[c]);
      contact_work_ += body.contact_work_of_step();
      condition_work_[c] += body.drive_work_of_step();
    }
  }
  // the energy ledger, with the step's final velocities v^L: every force at (v^k + v^L) / 2
  constraints_.book_work(grid, dt);
  for (std::size_t c = 0; c < conditions.size(); ++c)
    if (conditions[c]->kind() == ConditionKind::constraint && condition_active(c))
      condition_work_[c] += constraints_.work(static_cast<int>(c));
  book_load_work(dt);
}

// The work of the impulses the contacts between bodies (and the welding of held fields) gave
// each field in this step, J_f . (v_f^k + v_f^L) / 2 with J_f = m_f (v_f^L - v_f before), at
// the nodes where fields are held apart or bodies meet. In node order.
template <int Dim>
double Solver<Dim>::contact_work_of_step(double dt) const {
  double work = 0.0;
  const Index nodes = grid.node_count();
  for (Index n = 0; n < nodes; ++n) {
    if (grid.held[n] == 0 && grid.in_contact[n] == 0) continue;
    for (int f = 0; f < grid.fields; ++f) {
      if (rigid_of_field_[f]) continue;  // a rigid body's field moves with it (not booked)
      const Index k = grid.field_node(f, static_cast<NodeId>(n));
      for (int d = 0; d < Dim; ++d) {
        const double v = grid.field_velocity[k * Dim + d];
        const double impulse = grid.field_mass[k] * (v - field_velocity_before_[k * Dim + d]);
        work += impulse * (v - 0.5 * dt * grid.field_acceleration[k * Dim + d]);
      }
    }
  }
  return work;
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
template void Solver<2>::book_load_work(double dt);
template void Solver<3>::book_load_work(double dt);
template double Solver<2>::contact_work_of_step(double dt) const;
template double Solver<3>::contact_work_of_step(double dt) const;
template void Solver<2>::constrain_grid_velocity(double dt);
template void Solver<3>::constrain_grid_velocity(double dt);
template void Solver<2>::constrain_remapped_velocity();
template void Solver<3>::constrain_remapped_velocity();

}  // namespace tsuchi

#pragma once
// Condition plugin interfaces (docs/theory.md, "Conditions: loads, constraints, probes").
// A condition is one of three kinds, by what it does to the step:
//   - a Load adds nodal forces at a named point of the step (gravity, traction, damping); it
//     reads the grid and the particles and never touches a velocity;
//   - a Constraint states, once per step, what it wants of the grid: prescribed velocity
//     components and contact rows (ConstraintRows). The core applies them wherever the scheme
//     needs them (USF's v^k, the grid update with a consistent acceleration, the MUSL re-map),
//     resolves several on one node and books each constraint's reaction. No constraint knows
//     USF from MUSL;
//   - a Probe reads the particles and the grid and records measurements (shear_plane).
// Every kind records its values through reaction_names() / reactions(), may save and restore
// the state it carries from step to step (restart), and forms global sums through the
// view's Reducer (the sums that must be taken across ranks under MPI).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "tsuchi/grid.hpp"
#include "tsuchi/particles.hpp"
#include "tsuchi/schema.hpp"
#include "tsuchi/shape.hpp"

namespace tsuchi {

struct StepContext {
  Index step = 0;     // step number, from 0
  double time = 0.0;  // time at the start of the step on the condition's clock [s]: the run's
                      // time, or for a condition of a stage the time since the stage began
  double dt = 0.0;    // [s]
};

// Global sums, minima and maxima of values a condition computed from the particles or nodes
// it sees. On one process these change nothing; under MPI each rank sees its own particles
// and nodes, and the reducer combines every rank's values in place (the same on every rank).
class Reducer {
 public:
  virtual ~Reducer() = default;
  virtual void sum(double* values, std::size_t count) const = 0;
  virtual void min(double* values, std::size_t count) const = 0;
  virtual void max(double* values, std::size_t count) const = 0;
};
// The reducer of a run on one process: every value is already global.
class SerialReducer final : public Reducer {
 public:
  void sum(double*, std::size_t) const override {}
  void min(double*, std::size_t) const override {}
  void max(double*, std::size_t) const override {}
};

// What a condition carries from one step to the next, for a restart: named arrays of numbers
// (integers and flags stored as doubles: exact up to 2^53).
struct ConditionState {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  void put(const std::string& name, std::vector<double> v) {
    names.push_back(name);
    values.push_back(std::move(v));
  }
  // The array saved under `name`, or null.
  const std::vector<double>* get(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return &values[k];
    return nullptr;
  }
};

// What a condition sees of the step: the grid after P2G (masses, v^k = (m v) / m, the fields'
// masses and mass gradients), the particles and their stencils, the step on the condition's
// clock, and the reducer for its global sums.
template <int Dim>
struct StepView {
  const Grid<Dim>& grid;
  const Particles<Dim>& particles;
  const StencilTable<Dim>& stencils;
  StepContext context;
  const Reducer& reduce;
};
template <int Dim>
struct LoadView : StepView<Dim> {
  double* force;  // Dim per node: the nodal force f_i, to add to [N]
};
template <int Dim>
using ConstraintView = StepView<Dim>;
template <int Dim>
using ProbeView = StepView<Dim>;

// Reaction names of a condition that reports a force vector: force_x, force_y(, force_z).
template <int Dim>
std::vector<std::string> force_component_names() {
  std::vector<std::string> names;
  for (int d = 0; d < Dim; ++d) names.push_back(std::string("force_") + "xyz"[d]);
  return names;
}
// The unit of a force a condition reports: N in 3-D, N/m in 2-D (plane strain: per metre of
// thickness).
template <int Dim>
std::string force_unit() {
  return Dim == 2 ? "N/m" : "N";
}

// Declares `amplitude` (a time function, default 1: at once and constant) that a load's
// nominal value is multiplied by, as in Abaqus' *AMPLITUDE; {half_cosine_ramp: 0.02} raises it
// from zero without a shock. `what` names the load in the doc line.
inline void add_amplitude_parameter(Schema& schema, const std::string& what) {
  schema
      .time_function("amplitude", "1",
                     "factor on " + what +
                         " in time, e.g. {half_cosine_ramp: 0.02} to raise it "
                         "from zero; 1 = at once")
      .fallback(TimeFunction::constant(1.0));
}

// contact: between two bodies' velocity fields, made by the core from the scenario's `contact`
// list and resolved by it (tsuchi/contact.hpp); rigid_body: a body that moves as one
// (tsuchi/rigid_body.hpp). No plugin is of these two kinds.
enum class ConditionKind { load, constraint, probe, contact, rigid_body };
// "load", "constraint", "probe", "contact", "rigid_body"
const char* to_string(ConditionKind kind);

// Where the particles will be, before any is made: what a condition checks itself against when
// the scenario is read, by `tsuchi check` (which never makes the particles) as by `tsuchi run`.
// The loader answers from the bodies' regions and particle lattices (counts in a box per axis
// without a walk where the body is a box); the solver, for conditions made by hand, from the
// particles. Positions are the particles' initial ones, to the bit.
template <int Dim>
class ParticleLayout {
 public:
  virtual ~ParticleLayout() = default;
  // As Particles::velocity_field_names: the name of each velocity field ("" where the bodies
  // named none); one entry or none for a model with one field.
  std::vector<std::string> velocity_field_names;
  int field_count() const {
    return velocity_field_names.size() > 1 ? static_cast<int>(velocity_field_names.size()) : 1;
  }
  // The number of particles whose initial position lies in the closed box [lo, hi] [m].
  virtual Index count_in_box(const Vec<Dim>& lo, const Vec<Dim>& hi) const = 0;
  // f(position, initial half-width) [m] for each of those particles, in no set order.
  virtual void for_each_in_box(
      const Vec<Dim>& lo, const Vec<Dim>& hi,
      const std::function<void(const Vec<Dim>&, const Vec<Dim>&)>& f) const = 0;
  // The smallest box holding every particle's initial position [m].
  virtual void bounds(Vec<Dim>& lo, Vec<Dim>& hi) const = 0;
  // How many particles a condition may copy out of the layout to check them (`tsuchi check`
  // stays within bounded memory; `tsuchi run` has admitted the model's memory: no limit).
  // Above it, a condition leaves that check out and says so with not_checked().
  virtual Index copy_limit() const = 0;
  virtual void not_checked(const std::string& what) const = 0;
};

// The layout of particles that exist (conditions made by hand, validated by Solver::initialize):
// their reference positions and initial half-widths. With the model built there is no copy
// limit, and nothing is left unchecked.
template <int Dim>
class LayoutOfParticles final : public ParticleLayout<Dim> {
 public:
  explicit LayoutOfParticles(const Particles<Dim>& particles) : P_(particles) {
    this->velocity_field_names = particles.velocity_field_names;
  }
  Index count_in_box(const Vec<Dim>& lo, const Vec<Dim>& hi) const override {
    Index count = 0;
    for (Index p = 0; p < P_.count; ++p) count += inside(p, lo, hi) ? 1 : 0;
    return count;
  }
  void for_each_in_box(
      const Vec<Dim>& lo, const Vec<Dim>& hi,
      const std::function<void(const Vec<Dim>&, const Vec<Dim>&)>& f) const override {
    Vec<Dim> x, half;
    for (Index p = 0; p < P_.count; ++p) {
      if (!inside(p, lo, hi)) continue;
      for (int d = 0; d < Dim; ++d) {
        x[d] = P_.reference_position[p * Dim + d];
        half[d] = P_.initial_half_width[p * Dim + d];
      }
      f(x, half);
    }
  }
  void bounds(Vec<Dim>& lo, Vec<Dim>& hi) const override {
    lo.fill(INFINITY);
    hi.fill(-INFINITY);
    for (Index p = 0; p < P_.count; ++p)
      for (int d = 0; d < Dim; ++d) {
        lo[d] = std::min(lo[d], P_.reference_position[p * Dim + d]);
        hi[d] = std::max(hi[d], P_.reference_position[p * Dim + d]);
      }
  }
  Index copy_limit() const override { return std::numeric_limits<Index>::max(); }
  void not_checked(const std::string&) const override {}

 private:
  bool inside(Index p, const Vec<Dim>& lo, const Vec<Dim>& hi) const {
    bool in = true;
    for (int d = 0; d < Dim; ++d) {
      const double x = P_.reference_position[p * Dim + d];
      in = in && x >= lo[d] && x <= hi[d];
    }
    return in;
  }
  const Particles<Dim>& P_;
};

// What every kind of condition has: set-up, stages, particle renumbering, its recorded values
// and its state for a restart.
template <int Dim>
class Condition {
 public:
  virtual ~Condition() = default;
  virtual ConditionKind kind() const = 0;
  // Called once when the scenario is read, by `tsuchi check` too, before any particle exists:
  // check the set-up against the grid and the layout (a node set or a box that holds nothing,
  // a field no body names), throwing InputError, and select what depends on the grid alone
  // (node sets), so that contradicting prescriptions are found (emit_fixed). A condition made
  // by hand is validated by Solver::initialize, against the particles.
  virtual void validate(const GridGeometry<Dim>& grid, const ParticleLayout<Dim>& layout) {
    (void)grid;
    (void)layout;
  }
  // Called once before the first step, after validate, on the particles: select particle sets.
  virtual void initialize(const GridGeometry<Dim>& grid, const Particles<Dim>& particles) {
    (void)grid;
    (void)particles;
  }
  // The condition starts or stops acting (stages). Called before the step it applies to.
  virtual void set_active(bool active) { (void)active; }
  // Particles were removed (they left the grid): new_index[p] is the new index of old particle
  // p, or -1. Conditions that keep particle indices renumber them here.
  virtual void renumber_particles(const std::vector<Index>& new_index) { (void)new_index; }
  // Names of the values this condition records (e.g. "force_x"), and a pointer to their
  // values for the last step (reaction_names().size() of them) [N; N/m in 2-D for forces].
  virtual std::vector<std::string> reaction_names() const { return {}; }
  virtual const double* reactions() const { return nullptr; }
  // The SI unit of each of those values, one per name, as reactions.csv-metadata.json gives
  // it ("N", "N/m", "m", "Pa", "rad"; "1" for a pure number). The default: the force_count()
  // leading values are forces (force_unit<Dim>()), the others have no unit declared ("");
  // override it where a value is not a force.
  virtual std::vector<std::string> reaction_units() const {
    std::vector<std::string> units(reaction_names().size());
    std::fill_n(units.begin(), std::min(force_count(), units.size()), force_unit<Dim>());
    return units;
  }
  // How many of the leading values are forces. reactions.csv writes forces averaged over the
  // interval since its previous row (impulse / time); the others (a wall's displacement) as
  // they are at the row's time.
  virtual std::size_t force_count() const { return reaction_names().size(); }
  // Restart: what the condition needs, beyond its parameters and the model's state, to go on
  // exactly as if it had not stopped (written after a step, read before the next one).
  virtual void save_state(ConditionState& state) const { (void)state; }
  virtual void restore_state(const ConditionState& state) { (void)state; }
  // Optional: its shape where it is now, for the fields output (bodies.xdmf, so that ParaView
  // shows the box around the soil): `points` (x, y, z each; z = 0 in 2-D) and `cells` of
  // `corners` points each, indices into the points. 2-D: a segment (2 corners) or a polygon;
  // 3-D: quadrilaterals (4) or a hexahedron (8). The default: no shape (corners 0).
  virtual void outline(std::vector<double>& points, std::vector<std::int32_t>& cells,
                       int& corners) const {
    points.clear();
    cells.clear();
    corners = 0;
  }
};

// ---- Loads --------------------------------------------------------------------------------

enum class LoadPoint {
  nodal_force,       // after eq. 61a: add external nodal forces (eq. 61b)
  unbalanced_force,  // after every nodal_force load: the nodal force is complete (internal +
                     // external); local damping acts here
};

template <int Dim>
class Load : public Condition<Dim> {
 public:
  ConditionKind kind() const final { return ConditionKind::load; }
  virtual LoadPoint point() const { return LoadPoint::nodal_force; }
  virtual void add_forces(const LoadView<Dim>& view) = 0;
};

// ---- Constraints --------------------------------------------------------------------------

// The tangential rule of a contact row.
enum class ContactRule : std::uint8_t { frictionless, coulomb, no_slip };

// What the constraints want of the grid in one step. A constraint adds its rows in emit();
// the core applies them (docs/theory.md, "Constraints").
template <int Dim>
class ConstraintRows {
 public:
  // Velocity component `axis` of node `node` is `value` [m/s] over the step (the mean of a
  // time-varying prescription), on every velocity field. What the particles beside it take
  // (eq. 65; docs/theory.md, "Supports and mirrors"): at a support (`mirror` false) the whole
  // change from the velocity mapped to the node, value - v^k; at a mirror (`mirror` true: a
  // symmetry plane or a fixed frictionless support, the normal component of a face held at a
  // constant 0) none: the velocity mapped there is the artefact of material on one side.
  struct Fixed {
    NodeId node;
    int axis;
    double value;
    bool mirror;
    int owner;  // the constraint that asked (its index among the model's conditions)
  };
  // A contact between the material at `node` and a body: the material may not approach the
  // body along `normal` (unit, from the body towards the material), may separate freely, and
  // slides along it by `rule` (Coulomb: the tangential impulse at most `friction` times the
  // normal one). field >= 0: only that velocity field's material, held apart from the node's
  // other fields for the step; -1: all the node's material.
  struct Contact {
    NodeId node;
    int field;
    Vec<Dim> normal;
    Vec<Dim> body_velocity;  // [m/s]
    ContactRule rule;
    double friction;
    int owner;
  };

  void fix(NodeId node, int axis, double value, bool mirror = false) {
    fixed_.push_back({node, axis, value, mirror, owner_});
  }
  void contact(NodeId node, int field, const Vec<Dim>& normal, const Vec<Dim>& body_velocity,
               ContactRule rule, double friction = 0.0) {
    contacts_.push_back({node, field, normal, body_velocity, rule, friction, owner_});
  }

  // For the core.
  void clear() {
    fixed_.clear();
    contacts_.clear();
  }
  void set_owner(int owner) { owner_ = owner; }
  std::vector<Fixed>& fixed() { return fixed_; }
  std::vector<Contact>& contacts() { return contacts_; }

 private:
  std::vector<Fixed> fixed_;
  std::vector<Contact> contacts_;
  int owner_ = 0;
};

template <int Dim>
class Constraint : public Condition<Dim> {
 public:
  ConditionKind kind() const final { return ConditionKind::constraint; }
  // Once per step, after P2G: add this step's rows.
  virtual void emit(const ConstraintView<Dim>& view, ConstraintRows<Dim>& rows) = 0;
  // Optional: the prescribed components it emits in every step whatever the state (a
  // component that varies in time with the value NaN, which contradicts any other; node sets
  // chosen in validate), so that loading the scenario (and `tsuchi check`) finds two
  // conditions that contradict each other before anything runs.
  virtual void emit_fixed(const GridGeometry<Dim>& grid, ConstraintRows<Dim>& rows) const {
    (void)grid;
    (void)rows;
  }
  // After the grid update: the force this constraint's rows applied to the material in it,
  // their impulse over dt summed over its nodes (Dim components, global) [N; N/m in 2-D].
  virtual void record(const double* force) { (void)force; }
};

// ---- Probes -------------------------------------------------------------------------------

template <int Dim>
class Probe : public Condition<Dim> {
 public:
  ConditionKind kind() const final { return ConditionKind::probe; }
  // Once per step after P2G, on the state at the start of the step.
  virtual void measure(const ProbeView<Dim>& view) = 0;
};

}  // namespace tsuchi

// `velocity`: prescribe velocity components on a node set (a grid face or a box): fixed
// supports (value 0), rollers (one component) or a driven boundary, each component a time
// function (a number, a table, a ramp or an expression in t): over a step from t to t + dt
// the nodes move at the function's mean over the step, so that the boundary is where the
// function's integral puts it whatever the step. A face holding only its normal component at a
// constant 0 is a mirror (a symmetry plane or a fixed frictionless support): the particles
// beside it keep their velocity; any other prescription is a support, which gives them the
// change from the velocity mapped to its nodes (docs/theory.md, "Supports and mirrors"). A
// constraint: it asks the core to fix the components of its nodes each step, and the core imposes
// them wherever the scheme needs them (docs/theory.md, "Constraints"). Reaction: the force the
// constraint applied in the grid update, summed over its nodes.
#include <algorithm>
#include <array>

#include "tsuchi/abi.hpp"
#include "tsuchi/node_set.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
class VelocityCondition final : public Constraint<Dim> {
 public:
  explicit VelocityCondition(const ParameterSet& p) : selection_(read_node_selection(p, Dim)) {
    const char* names[3] = {"velocity_x", "velocity_y", "velocity_z"};
    for (int d = 0; d < 3; ++d) {
      if (!p.has(names[d])) continue;
      if (d >= Dim) p.fail(names[d], "does not exist in 2-D");
      value_[d] = p.time_function(names[d]);
      components_.push_back(d);
    }
    // a face holding only its normal component at a constant 0: a symmetry plane or a fixed
    // frictionless support, the mirror of the material beside it (a moving or starting face
    // is a support: the particles beside it take its impulse)
    mirror_ = selection_.face_axis >= 0 && components_.size() == 1 &&
              components_[0] == selection_.face_axis && value_[components_[0]].is_constant() &&
              value_[components_[0]].constant_value() == 0.0;
    if (components_.empty())
      throw InputError(p.block_location,
                       "velocity condition: give at least one of velocity_x, velocity_y" +
                           std::string(Dim == 3 ? ", velocity_z" : "") + " [m/s]");
  }
  void validate(const GridGeometry<Dim>& grid, const ParticleLayout<Dim>& layout) override {
    const Index count = count_nodes(grid, selection_);
    if (count == 0)
      throw InputError("the velocity condition's " + selection_.description +
                       " selects no grid node; check box_min and box_max against the grid");
    // a node and its prescribed rows (24 B each, sorted in a copy to find contradictions) cost
    // about what four particles' copies do
    const Index rows = count * static_cast<Index>(components_.size());
    if (rows > layout.copy_limit() / 4) {
      layout.not_checked("the velocity condition's " + selection_.description + " selects " +
                         std::to_string(count) +
                         " nodes, too many to check here against the other conditions' "
                         "prescriptions");
      nodes_.clear();
      return;
    }
    nodes_ = select_nodes(grid, selection_);
  }

  void emit(const ConstraintView<Dim>& view, ConstraintRows<Dim>& rows) override {
    const double t = view.context.time, dt = view.context.dt;
    std::array<double, 3> v{};
    for (const int d : components_) v[d] = value_[d].mean(t, t + dt);
    for (const NodeId n : nodes_)
      for (const int d : components_) rows.fix(n, d, v[d], mirror_);
  }
  // every component, a varying one as NaN: "varies in time" (another condition prescribing the
  // same component of a node then contradicts it)
  void emit_fixed(const GridGeometry<Dim>&, ConstraintRows<Dim>& rows) const override {
    for (const int d : components_) {
      const double v = value_[d].is_constant() ? value_[d].constant_value() : NAN;
      for (const NodeId n : nodes_) rows.fix(n, d, v);
    }
  }
  void record(const double* force) override { std::copy_n(force, Dim, reaction_.begin()); }
  void set_active(bool active) override {
    if (!active) reaction_.fill(0.0);
  }

  std::vector<std::string> reaction_names() const override { return force_component_names<Dim>(); }
  const double* reactions() const override { return reaction_.data(); }

 private:
  NodeSelection selection_;
  std::vector<int> components_;
  bool mirror_ = false;
  std::array<TimeFunction, 3> value_{};  // [m/s]
  std::vector<NodeId> nodes_;
  std::array<double, 3> reaction_{};
};

Schema schema() {
  Schema s;
  add_node_set_parameters(s);
  s.time_function("velocity_x", "m/s", "prescribed x velocity of the selected nodes").optional();
  s.time_function("velocity_y", "m/s", "prescribed y velocity of the selected nodes").optional();
  s.time_function("velocity_z", "m/s", "prescribed z velocity of the selected nodes (3-D)")
      .optional();
  return s;
}

}  // namespace

TSUCHI_PLUGIN("velocity", registry) {
  registry.add_condition<VelocityCondition>(
      "velocity", "Prescribed velocity components on a grid face or box of nodes", schema());
}

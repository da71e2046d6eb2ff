// `velocity`: prescribe velocity components on a node set (a grid face or a box): fixed
// supports (value 0), rollers (one component) or a driven boundary. Imposed after the grid
// update, with the acceleration made consistent with the velocity mapped from the particles,
// a = (v_prescribed - v^k) / dt, so that the particles' velocity update (eq. 65) sees the whole
// constraint; again after the MUSL re-map (eq. 66); and, for USF, on the nodal velocities used
// for the stress update. Reaction: the force the constraint applied in the grid update,
// m (a_new - a), summed over its nodes.
#include <array>

#include "tsuchi/abi.hpp"
#include "tsuchi/node_set.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
class VelocityCondition final : public BoundaryCondition<Dim> {
 public:
  explicit VelocityCondition(const ParameterSet& p) : selection_(read_node_selection(p, Dim)) {
    const char* names[3] = {"velocity_x", "velocity_y", "velocity_z"};
    for (int d = 0; d < 3; ++d) {
      if (!p.has(names[d])) continue;
      if (d >= Dim) p.fail(names[d], "does not exist in 2-D");
      value_[d] = p.real(names[d]);
      components_.push_back(d);
    }
    if (components_.empty())
      throw InputError(p.block_location,
                       "velocity condition: give at least one of velocity_x, velocity_y" +
                           std::string(Dim == 3 ? ", velocity_z" : "") + " [m/s]");
  }
  unsigned hooks() const override { return kNodalMomentum | kGridVelocity | kRemappedVelocity; }

  void initialize(const GridGeometry<Dim>& grid, const Particles<Dim>&) override {
    nodes_ = select_nodes(grid, selection_);
    if (nodes_.empty())
      throw InputError("the velocity condition's " + selection_.description +
                       " selects no grid node; check box_min and box_max against the grid");
    mapped_velocity_.assign(nodes_.size() * components_.size(), 0.0);
  }

  void apply(Hook hook, StepView<Dim>& view) override {
    Grid<Dim>& grid = view.grid;
    const std::size_t nc = components_.size();
    switch (hook) {
      case kNodalMomentum:  // keep v^k; USF updates the stress with the constrained v^k
        for (std::size_t k = 0; k < nodes_.size(); ++k)
          for (std::size_t c = 0; c < nc; ++c) {
            const int d = components_[c];
            mapped_velocity_[k * nc + c] = grid.velocity[static_cast<Index>(nodes_[k]) * Dim + d];
            if (view.context.scheme == Scheme::usf) grid.set_velocity(nodes_[k], d, value_[d]);
          }
        break;
      case kGridVelocity:
        reaction_.fill(0.0);
        for (std::size_t k = 0; k < nodes_.size(); ++k)
          for (std::size_t c = 0; c < nc; ++c) {
            const int d = components_[c];
            reaction_[d] += grid.prescribe_velocity(nodes_[k], d, value_[d],
                                                    mapped_velocity_[k * nc + c], view.context.dt);
          }
        break;
      default:  // kRemappedVelocity (MUSL)
        for (const NodeId n : nodes_)
          for (const int d : components_) grid.set_velocity(n, d, value_[d]);
    }
  }

  std::vector<std::string> reaction_names() const override { return force_component_names<Dim>(); }
  const double* reactions() const override { return reaction_.data(); }

 private:
  NodeSelection selection_;
  std::vector<int> components_;
  std::array<double, 3> value_{};
  std::vector<NodeId> nodes_;
  std::vector<double> mapped_velocity_;  // v^k of each constrained component, this step
  std::array<double, 3> reaction_{};
};

Schema schema() {
  Schema s;
  add_node_set_parameters(s);
  s.real("velocity_x", "m/s", "prescribed x velocity of the selected nodes").optional();
  s.real("velocity_y", "m/s", "prescribed y velocity of the selected nodes").optional();
  s.real("velocity_z", "m/s", "prescribed z velocity of the selected nodes (3-D)").optional();
  return s;
}

}  // namespace

TSUCHI_PLUGIN("velocity", registry) {
  registry.add_condition<VelocityCondition>(
      "velocity", "Prescribed velocity components on a grid face or box of nodes", schema());
}

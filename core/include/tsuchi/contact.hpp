#pragma once
// Contact between two MPM bodies (docs/theory.md, "Contact between bodies"): the scenario's
// `contact` list names pairs of bodies; each body of a pair moves on a velocity field of its
// own, and where the two fields meet at a node the core resolves their contact there
// (Bardenhagen et al. 2000, 2001): they may not approach along the normal, separate freely
// and slide by Coulomb's law. Every pair not listed stays welded. A contact is a condition of
// kind `contact` in the model's list, so that reactions.csv records it like the others: the
// force body b applies to body a, and the work friction has dissipated so far.
#include <string>
#include <vector>

#include "tsuchi/condition.hpp"
#include "tsuchi/error.hpp"

namespace tsuchi {

template <int Dim>
class FieldContact final : public Condition<Dim> {
 public:
  // Contact between the material of velocity fields a and b (a != b), friction coefficient mu;
  // the normal from the surface of field normal_from's body (a or b), its mass gradient summed
  // over the nodes within normal_reach of each contact node.
  FieldContact(int field_a, int field_b, double friction, int normal_from, int normal_reach)
      : field_a_(field_a),
        field_b_(field_b),
        normal_from_(normal_from),
        normal_reach_(normal_reach),
        friction_(friction) {}
  ConditionKind kind() const override { return ConditionKind::contact; }
  int field_a() const { return field_a_; }
  int field_b() const { return field_b_; }
  double friction() const { return friction_; }
  int normal_from() const { return normal_from_; }
  int normal_reach() const { return normal_reach_; }

  // For the core, in the grid update: start the step's sums; add the impulse body b gave body
  // a at one node [N s] and the work friction dissipated there [J]; end the step over dt.
  // (begin_step again clears a pass the core repeats: with rigid bodies it resolves the
  // contacts until their velocities settle.)
  void begin_step() {
    for (double& v : impulse_) v = 0.0;
    step_friction_work_ = 0.0;
  }
  void book(const double* impulse_on_a, double friction_work) {
    for (int d = 0; d < Dim; ++d) impulse_[d] += impulse_on_a[d];
    step_friction_work_ += friction_work;
  }
  void end_step(double dt) {
    for (int d = 0; d < Dim; ++d) values_[d] = impulse_[d] / dt;
    values_[Dim] += step_friction_work_;
  }

  // force_x, force_y(, force_z) [N; N/m in 2-D]: on body a by body b in the last step;
  // friction_work [J; J/m in 2-D]: since the start.
  std::vector<std::string> reaction_names() const override {
    std::vector<std::string> names = force_component_names<Dim>();
    names.push_back("friction_work");
    return names;
  }
  std::vector<std::string> reaction_units() const override {
    std::vector<std::string> units(Dim, force_unit<Dim>());
    units.push_back(Dim == 2 ? "J/m" : "J");
    return units;
  }
  const double* reactions() const override { return values_; }
  std::size_t force_count() const override { return Dim; }
  void save_state(ConditionState& state) const override {
    state.put("friction_work", {values_[Dim]});
  }
  void restore_state(const ConditionState& state) override {
    const auto* w = state.get("friction_work");
    if (!w || w->size() != 1) throw InputError("contact: the saved state has no friction work");
    values_[Dim] = (*w)[0];
  }

 private:
  int field_a_, field_b_, normal_from_, normal_reach_;
  double friction_;
  double impulse_[Dim] = {};
  double step_friction_work_ = 0.0;
  double values_[Dim + 1] = {};
};

}  // namespace tsuchi

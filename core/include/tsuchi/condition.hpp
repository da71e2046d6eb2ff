#pragma once
// Boundary-condition plugin interface. A condition acts at named points (hooks) of the step on
// the grid nodes or particles it selects, and records the force it applied (its reaction).
#include <cmath>
#include <string>
#include <vector>

#include "tsuchi/grid.hpp"
#include "tsuchi/particles.hpp"
#include "tsuchi/schema.hpp"
#include "tsuchi/shape.hpp"

namespace tsuchi {

enum Hook : unsigned {
  kNodalMomentum = 1u << 0,     // after eq. 60: mass and v^k = (m v) / m (USF's stress uses v^k)
  kNodalForce = 1u << 1,        // after eq. 61a: add external nodal forces (eq. 61b)
  kGridVelocity = 1u << 2,      // after eqs. 62-63: constrain v^L and a
  kRemappedVelocity = 1u << 3,  // after eq. 66 (MUSL): constrain v^{k+1}
  kUnbalancedForce = 1u << 4,   // after every condition's kNodalForce: the nodal force is
                                // complete (internal + external); local damping acts here
};
const char* hook_name(Hook hook);

struct StepContext {
  Index step = 0;     // step number, from 0
  double time = 0.0;  // time at the start of the step on the condition's clock [s]: the run's
                      // time, or for a condition of a stage the time since the stage began
  double dt = 0.0;    // [s]
  Scheme scheme = Scheme::musl;
};

// Reaction names of a condition that reports a force vector: force_x, force_y(, force_z).
template <int Dim>
std::vector<std::string> force_component_names() {
  std::vector<std::string> names;
  for (int d = 0; d < Dim; ++d) names.push_back(std::string("force_") + "xyz"[d]);
  return names;
}

// Fraction of a load at time t when it rises from zero with a half-cosine over ramp_time
// (1 at once when ramp_time <= 0).
inline double half_cosine_ramp(double t, double ramp_time) {
  if (ramp_time <= 0.0 || t >= ramp_time) return 1.0;
  return 0.5 * (1.0 - std::cos(3.14159265358979323846 * t / ramp_time));
}

// Declares `ramp_time` [s] (>= 0, default 0: at once) for a load that rises with
// half_cosine_ramp; `what` names the load in the doc line.
inline void add_ramp_time_parameter(Schema& schema, const std::string& what) {
  schema
      .real("ramp_time", "s",
            "time over which " + what + " rises from zero (half-cosine); 0 = at once")
      .at_least(0.0)
      .fallback(0.0);
}

template <int Dim>
struct StepView {
  Grid<Dim>& grid;
  const Particles<Dim>& particles;
  const StencilTable<Dim>& stencils;
  StepContext context;
};

template <int Dim>
class BoundaryCondition {
 public:
  virtual ~BoundaryCondition() = default;
  virtual unsigned hooks() const = 0;  // bit mask of Hook
  // Called once before the first step (select node sets, check they are not empty).
  virtual void initialize(const GridGeometry<Dim>& grid, const Particles<Dim>& particles) {
    (void)grid;
    (void)particles;
  }
  virtual void apply(Hook hook, StepView<Dim>& view) = 0;
  // The condition starts or stops acting (stages). Called before the step it applies to.
  virtual void set_active(bool active) { (void)active; }
  // Particles were removed (they left the grid): new_index[p] is the new index of old particle
  // p, or -1. Conditions that keep particle indices renumber them here.
  virtual void renumber_particles(const std::vector<Index>& new_index) { (void)new_index; }
  // Names of the reaction components this condition records (e.g. "force_x"), and a pointer
  // to their values for the last step (reaction_names().size() of them) [N; N/m in 2-D].
  virtual std::vector<std::string> reaction_names() const { return {}; }
  virtual const double* reactions() const { return nullptr; }
  // How many of the leading reactions are forces. reactions.csv writes forces averaged over
  // the interval since its previous row (impulse / time); the others (a wall's displacement)
  // as they are at the row's time.
  virtual std::size_t force_count() const { return reaction_names().size(); }
};

}  // namespace tsuchi

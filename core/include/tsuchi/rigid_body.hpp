#pragma once
// Rigid bodies (docs/theory.md, "Rigid bodies"): a body of the scenario with `rigid:` moves
// as one, 3 degrees of freedom in 2-D and 6 in 3-D (rotation by quaternion), its mass, centroid
// and inertia from its particles. Its particles map to a velocity field of its own, whose
// nodal velocity the core sets to the body's motion, V + omega x (x_i - X); where the body
// meets another, the contact acts on the other alone (the rigid body's velocity is not changed
// there), with the normal of the body's exact outline, and its impulses, with the loads' nodal
// forces on the body's field, drive the body's free degrees of freedom. A held degree of
// freedom keeps its initial velocity (a body driven at a constant velocity or rate), or follows
// time functions of velocity or displacement; a free one answers to the contacts, the loads
// and a force and moment applied at the centroid.
// The body is a condition of kind `rigid_body`, so that reactions.csv records it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tsuchi/condition.hpp"
#include "tsuchi/time_function.hpp"

namespace tsuchi {

// A rigid body's outline at t = 0 (in the scenario's frame): a box, a circle (sphere) or a
// polygon (2-D).
template <int Dim>
struct RigidOutline {
  enum Kind { box, ball, polygon } kind = box;
  Vec<Dim> lo{}, hi{};  // box
  Vec<Dim> centre{};    // ball
  double radius = 0.0;
  std::vector<std::array<double, 2>> vertices;  // polygon (counter-clockwise or not)

  // The outward unit normal of the outline at a point x of the outline's frame at t = 0: of
  // the faces (edges) within `reach` of x, the one that faces `towards` most (the direction in
  // which the other material lies, so that at a corner the face that meets it is chosen);
  // with none that near, the normal at the outline's point nearest x (outside a corner, the
  // direction from the corner to x).
  Vec<Dim> outward_normal(const Vec<Dim>& x, const Vec<Dim>& towards, double reach) const;
  // The signed distance from x to the outline: positive outside, negative inside [m].
  double signed_distance(const Vec<Dim>& x) const;
};

template <int Dim>
class RigidBody final : public Condition<Dim> {
 public:
  static constexpr int kRotations = Dim == 2 ? 1 : 3;  // rotational degrees of freedom

  // The body of velocity field `field` with this outline; `held[d]` for d < Dim: translation
  // along axis d held, then rotation(s); its initial velocity and angular velocity (2-D: about
  // z; 3-D: a vector) [m/s, rad/s].
  RigidBody(int field, RigidOutline<Dim> outline, std::array<bool, Dim + kRotations> held,
            Vec<Dim> velocity, std::array<double, kRotations> angular_velocity)
      : field_(field),
        outline_(std::move(outline)),
        held_(held),
        velocity_(velocity),
        angular_velocity_(angular_velocity) {}

  ConditionKind kind() const override { return ConditionKind::rigid_body; }
  int field() const { return field_; }
  // Degree of freedom `dof` (translations along x, y(, z), then rotations) follows a time
  // function from the start: its velocity [m/s, rad/s], or with `displacement` its
  // displacement from where it starts [m, rad] (0 at t = 0). It is held; over each step it
  // moves by the function's displacement over the step, exactly for a constant, a table or a
  // ramp. Its initial velocity becomes the function's rate at t = 0.
  void drive(int dof, TimeFunction function, bool displacement);
  // A force [N; N/m in 2-D] and moment [N m; N m/m in 2-D] acting at the centroid on the free
  // degrees of freedom, times `amplitude` at mid-step.
  void apply(const Vec<Dim>& force, const std::array<double, kRotations>& moment,
             TimeFunction amplitude);
  void initialize(const GridGeometry<Dim>& grid, const Particles<Dim>& particles) override;

  // For the core, once per step:
  // the loads' forces on the body (its share of each node's external force, summed) and their
  // moment about the centroid give the free degrees of freedom their velocity at the step's
  // end before contact: V* = V + dt F / M, omega* likewise.
  // Driven degrees of freedom take their mean velocity over [time, time + dt].
  void begin_step(const Grid<Dim>& grid, double time, double dt);
  // The body's velocity at point x [m/s] (Dim values): now (in the grid update, the contacts'
  // trial velocity), and at the start of the step (before begin_step's loads and drives).
  Vec<Dim> velocity_at(const Vec<Dim>& x) const {
    return motion_at(x, velocity_, angular_velocity_);
  }
  Vec<Dim> start_velocity_at(const Vec<Dim>& x) const {
    return motion_at(x, start_velocity_, start_angular_velocity_);
  }
  // The outward unit normal of the body's outline at point x (in the current position), of
  // the faces within `reach` the one facing `towards` most (RigidOutline::outward_normal).
  Vec<Dim> outward_normal(const Vec<Dim>& x, const Vec<Dim>& towards, double reach) const;
  // The signed distance from point x (current position) to the body's outline [m].
  double signed_distance(const Vec<Dim>& x) const {
    return outline_.signed_distance(to_initial_frame(x));
  }
  // An impulse the body received at point x in the grid update [N s], from material of mass
  // m_i [kg; kg/m in 2-D] at that node.
  void book(const Vec<Dim>& x, const double* impulse, double material_mass);
  // After a pass of the contacts with the body at its trial velocity: whether that velocity is
  // the one the pass's impulses give it, V* + J / M (and omega* + I^-1 J_omega), to 1e-9 of
  // their change (docs/theory.md, "Rigid bodies").
  bool settled() const;
  // For another pass: the trial velocity u = (V, omega) moves by (M_b + K)^-1 M_b (u' - u) on
  // the free degrees of freedom, M_b the body's mass and inertia, K = sum m_i B_i^T B_i of the
  // material the contacts acted on (B_i u the body's velocity at node i), u' the velocity the
  // impulses gave; the impulses are cleared.
  void retry();
  // After the contacts: the impulses change the free velocities (held ones keep theirs), and
  // the body moves over dt (X += dt V, the rotation by dt omega); then its particles are put
  // where the body is, with its velocity.
  void end_step(double dt);
  void place_particles(Particles<Dim>& particles) const;
  // The energy ledger's share of the last step [J; J/m in 2-D], each degree of freedom at its
  // mean velocity over the step, (start + end) / 2: the work of the contacts' impulses on the
  // body; and that of its drive and applied loads (on a held degree of freedom the impulse that
  // kept it on its course, M dV (3-D rotations: I d(omega) + dt omega x I omega) less the nodal
  // loads' and the contacts' impulses; on a free one the applied force's and moment's). The loads
  // on its nodes (gravity) are booked as loads.
  double contact_work_of_step() const { return contact_work_of_step_; }
  double drive_work_of_step() const { return drive_work_of_step_; }
  // The outline where the body is now (Condition::outline): 2-D one polygon (a circle as 64
  // sides); 3-D a box as one hexahedron, a sphere as 16 x 32 quadrilaterals.
  void outline(std::vector<double>& points, std::vector<std::int32_t>& cells,
               int& corners) const override;

  // force_x, force_y(, force_z), moment (2-D: moment_z; 3-D: moment_x, _y, _z): what the
  // contacts applied to the body in the last step [N, N m; per metre in 2-D]; then
  // position_x, ... of the centroid [m] and the rotation (2-D: angle [rad]; 3-D: the rotation
  // vector, axis times angle [rad]).
  std::vector<std::string> reaction_names() const override;
  std::vector<std::string> reaction_units() const override;  // N, N m, m, rad; per metre in 2-D
  const double* reactions() const override { return values_.data(); }
  std::size_t force_count() const override { return Dim + kRotations; }
  void save_state(ConditionState& state) const override;
  void restore_state(const ConditionState& state) override;

  double mass() const { return mass_; }
  const Vec<Dim>& centroid() const { return position_; }
  const Vec<Dim>& velocity() const { return velocity_; }
  const std::array<double, kRotations>& angular_velocity() const { return angular_velocity_; }

 private:
  Vec<Dim> to_initial_frame(const Vec<Dim>& x) const;  // R^T (x - X) + X0
  void rotate(const double* in, double* out, bool inverse) const;
  void world_inertia(double (&I)[3][3]) const;  // R I0 R^T (3-D)
  // I dw = b on the free rotations, dw = 0 on the held ones (3-D)
  void solve_free(const double (&I)[3][3], const double* b, double* dw) const;

  int field_;
  RigidOutline<Dim> outline_;
  std::array<bool, Dim + kRotations> held_;
  Vec<Dim> velocity_;
  std::array<double, kRotations> angular_velocity_;
  double mass_ = 0.0;
  Vec<Dim> initial_centroid_{}, position_{};
  double inertia_[3][3] = {};  // about the centroid, in the frame at t = 0 (2-D: [2][2] = I_zz)
  // Rotation: 2-D the angle [rad]; 3-D a unit quaternion (w, x, y, z).
  double angle_ = 0.0;
  std::array<double, 4> quaternion_{1.0, 0.0, 0.0, 0.0};
  Vec<Dim> motion_at(const Vec<Dim>& x, const Vec<Dim>& v,
                     const std::array<double, kRotations>& w) const;  // v + w x (x - X)
  // The velocities at the step's start; V* and omega* of begin_step; the contacts' impulses this
  // pass (and K of the material they acted on, below)
  Vec<Dim> start_velocity_{}, predicted_velocity_{};
  std::array<double, kRotations> start_angular_velocity_{}, predicted_angular_velocity_{};
  Vec<Dim> impulse_{};
  std::array<double, kRotations> angular_impulse_{};
  static constexpr int kFreedoms = Dim + kRotations;
  double contact_stiffness_[kFreedoms][kFreedoms] = {};  // K = sum m_i B_i^T B_i this pass
  void mass_matrix(double (&Mb)[kFreedoms][kFreedoms]) const;
  // (V, omega) as one vector over the degrees of freedom
  static void freedoms(const Vec<Dim>& v, const std::array<double, kRotations>& w,
                       double (&u)[kFreedoms]);
  // begin_step's impulses per degree of freedom: the loads' on the body's nodes (gravity), and
  // the applied force's and moment's
  std::array<double, Dim + kRotations> nodal_load_impulse_{}, applied_impulse_{};
  std::array<double, kRotations> gyroscopic_impulse_{};  // dt omega x I omega (3-D)
  double contact_work_of_step_ = 0.0, drive_work_of_step_ = 0.0;
  void book_work();
  void clear_impulses();
  // V* + J / M and omega* + I^-1 J_omega on the free degrees of freedom; the predicted ones on
  // the held ones
  void end_velocity(Vec<Dim>& v, std::array<double, kRotations>& w) const;
  std::vector<double> values_ = std::vector<double>(2 * (Dim + kRotations), 0.0);
  struct Drive {
    bool driven = false;
    TimeFunction function;
    bool displacement = false;
    double at(double t) const { return displacement ? function.value(t) : function.integral(t); }
  };
  std::array<Drive, Dim + kRotations> drive_;
  Vec<Dim> applied_force_{};
  std::array<double, kRotations> applied_moment_{};
  TimeFunction amplitude_ = TimeFunction::constant(1.0);
};

}  // namespace tsuchi

// Rigid bodies (docs/theory.md, "Rigid bodies"): mass and inertia from the particles, the
// loads' and contacts' forces and moments, the motion (symplectic Euler; rotation by angle in
// 2-D and by unit quaternion in 3-D) and the outline's exact normals.
#include "tsuchi/rigid_body.hpp"

#include <algorithm>
#include <cmath>

#include "tsuchi/error.hpp"

namespace tsuchi {

namespace {

template <int Dim>
Vec<Dim> unit(Vec<Dim> v, const Vec<Dim>& fallback) {
  double length = 0.0;
  for (int d = 0; d < Dim; ++d) length += v[d] * v[d];
  if (!(length > 0.0)) return fallback;
  length = std::sqrt(length);
  for (int d = 0; d < Dim; ++d) v[d] /= length;
  return v;
}

template <int Dim>
Vec<Dim> axis_y() {
  Vec<Dim> v{};
  v[1] = 1.0;
  return v;
}

// The cross product of a and b as 3 components (2-D vectors in the xy plane: only z).
void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// Each edge of a polygon with x: per_edge(a, b, t, distance2) for the edge from a to b, t the
// parameter of its point nearest x and distance2 the squared distance to it; returns whether
// x is inside (the even-odd rule).
template <class PerEdge>
bool walk_edges(const std::vector<std::array<double, 2>>& vertices, const double* x,
                PerEdge&& per_edge) {
  bool inside = false;
  for (std::size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
    const auto& a = vertices[j];
    const auto& b = vertices[i];
    if ((a[1] > x[1]) != (b[1] > x[1]) &&
        x[0] < (b[0] - a[0]) * (x[1] - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
    const double ex = b[0] - a[0], ey = b[1] - a[1], length2 = ex * ex + ey * ey;
    const double t = length2 > 0.0
                         ? std::clamp(((x[0] - a[0]) * ex + (x[1] - a[1]) * ey) / length2, 0.0, 1.0)
                         : 0.0;
    const double dx = x[0] - a[0] - t * ex, dy = x[1] - a[1] - t * ey;
    per_edge(a, b, t, dx * dx + dy * dy);
  }
  return inside;
}

// A x = b on the unknowns k < n with free[k] (the others x_k = 0): Gaussian elimination with
// partial pivoting on that block (at most 6 unknowns). A is n x n, row-major.
void solve_free_block(int n, const double* A, const double* b, const bool* free, double* x) {
  int index[6], m = 0;
  for (int k = 0; k < n; ++k) {
    x[k] = 0.0;
    if (free[k]) index[m++] = k;
  }
  double M[6][7];
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) M[i][j] = A[index[i] * n + index[j]];
    M[i][m] = b[index[i]];
  }
  for (int c = 0; c < m; ++c) {
    int pivot = c;
    for (int r = c + 1; r < m; ++r)
      if (std::fabs(M[r][c]) > std::fabs(M[pivot][c])) pivot = r;
    for (int j = 0; j <= m; ++j) std::swap(M[c][j], M[pivot][j]);
    for (int r = c + 1; r < m; ++r) {
      const double f = M[r][c] / M[c][c];
      for (int j = c; j <= m; ++j) M[r][j] -= f * M[c][j];
    }
  }
  for (int i = m - 1; i >= 0; --i) {
    double v = M[i][m];
    for (int j = i + 1; j < m; ++j) v -= M[i][j] * x[index[j]];
    x[index[i]] = v / M[i][i];
  }
}

}  // namespace

template <int Dim>
Vec<Dim> RigidOutline<Dim>::outward_normal(const Vec<Dim>& x, const Vec<Dim>& towards,
                                           double reach) const {
  auto facing = [&](const Vec<Dim>& n) {
    double dot = 0.0;
    for (int d = 0; d < Dim; ++d) dot += n[d] * towards[d];
    return dot;
  };
  switch (kind) {
    case box: {
      // the faces within reach of x (x within reach of the face's rectangle)
      Vec<Dim> best{};
      double best_facing = -INFINITY;
      for (int d = 0; d < Dim; ++d)
        for (const double side : {-1.0, 1.0}) {
          const double plane = side < 0 ? lo[d] : hi[d];
          bool near = std::fabs(x[d] - plane) <= reach;
          for (int e = 0; e < Dim && near; ++e)
            if (e != d) near = x[e] >= lo[e] - reach && x[e] <= hi[e] + reach;
          if (!near) continue;
          Vec<Dim> n{};
          n[d] = side;
          if (facing(n) > best_facing) best_facing = facing(n), best = n;
        }
      if (best_facing > -INFINITY) return best;
      bool inside = true;
      Vec<Dim> nearest = x;
      for (int d = 0; d < Dim; ++d) {
        nearest[d] = std::clamp(x[d], lo[d], hi[d]);
        inside = inside && nearest[d] == x[d];
      }
      if (!inside) {
        Vec<Dim> out{};
        for (int d = 0; d < Dim; ++d) out[d] = x[d] - nearest[d];
        return unit<Dim>(out, axis_y<Dim>());
      }
      int face_axis = 0;  // inside: the nearest face's normal
      double face_distance = INFINITY, side = 1.0;
      for (int d = 0; d < Dim; ++d) {
        if (x[d] - lo[d] < face_distance) face_distance = x[d] - lo[d], face_axis = d, side = -1.0;
        if (hi[d] - x[d] < face_distance) face_distance = hi[d] - x[d], face_axis = d, side = 1.0;
      }
      Vec<Dim> n{};
      n[face_axis] = side;
      return n;
    }
    case ball: {
      Vec<Dim> out{};
      for (int d = 0; d < Dim; ++d) out[d] = x[d] - centre[d];
      return unit<Dim>(out, axis_y<Dim>());
    }
    case polygon: {
      // of the edges within reach, the one facing `towards` most; else the nearest point of
      // the edges: outside, the direction from it to x; inside, from x to it; on the edge,
      // the edge's outward normal
      double area = 0.0, best = INFINITY, near_facing = -INFINITY;
      for (std::size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++)
        area += vertices[j][0] * vertices[i][1] - vertices[i][0] * vertices[j][1];
      const double orientation = area > 0.0 ? 1.0 : -1.0;  // counter-clockwise: (ey, -ex) out
      Vec<Dim> normal = axis_y<Dim>(), outwards{}, near_normal{};
      const bool inside = walk_edges(vertices, x.data(),
                                     [&](const auto& a, const auto& b, double t, double distance2) {
                                       Vec<Dim> edge{};
                                       edge[0] = orientation * (b[1] - a[1]);
                                       edge[1] = -orientation * (b[0] - a[0]);
                                       edge = unit<Dim>(edge, axis_y<Dim>());
                                       if (distance2 <= reach * reach && facing(edge) > near_facing)
                                         near_facing = facing(edge), near_normal = edge;
                                       if (distance2 < best) {
                                         best = distance2;
                                         outwards[0] = x[0] - (a[0] + t * (b[0] - a[0]));
                                         outwards[1] = x[1] - (a[1] + t * (b[1] - a[1]));
                                         normal = edge;
                                       }
                                     });
      if (near_facing > -INFINITY) return near_normal;
      if (best > 1e-24) {
        if (inside)
          for (int d = 0; d < Dim; ++d) outwards[d] = -outwards[d];
        return unit<Dim>(outwards, normal);
      }
      return normal;
    }
  }
  return axis_y<Dim>();
}

template <int Dim>
double RigidOutline<Dim>::signed_distance(const Vec<Dim>& x) const {
  switch (kind) {
    case box: {
      double outside = 0.0, inside = -INFINITY;
      for (int d = 0; d < Dim; ++d) {
        const double q = std::max(lo[d] - x[d], x[d] - hi[d]);  // > 0 outside along d
        outside += q > 0.0 ? q * q : 0.0;
        inside = std::max(inside, q);
      }
      return outside > 0.0 ? std::sqrt(outside) : inside;
    }
    case ball: {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) r2 += (x[d] - centre[d]) * (x[d] - centre[d]);
      return std::sqrt(r2) - radius;
    }
    case polygon: {
      double best = INFINITY;
      const bool inside =
          walk_edges(vertices, x.data(), [&](const auto&, const auto&, double, double distance2) {
            best = std::min(best, distance2);
          });
      return inside ? -std::sqrt(best) : std::sqrt(best);
    }
  }
  return INFINITY;
}

template <int Dim>
void RigidBody<Dim>::initialize(const GridGeometry<Dim>&, const Particles<Dim>& P) {
  mass_ = 0.0;
  Vec<Dim> moment{};
  for (Index p = 0; p < P.count; ++p) {
    if (P.velocity_field.empty() || P.velocity_field[p] != field_) continue;
    mass_ += P.mass[p];
    for (int d = 0; d < Dim; ++d) moment[d] += P.mass[p] * P.reference_position[p * Dim + d];
  }
  if (!(mass_ > 0.0)) throw InputError("a rigid body has no particles");
  for (int d = 0; d < Dim; ++d) initial_centroid_[d] = position_[d] = moment[d] / mass_;
  // About the centroid: sum m (|r|^2 1 - r r), each particle with its own share, a box of
  // 2 l0 a side: m (|a|^2 1 - a a) / 3 summed over its half-widths a.
  for (auto& row : inertia_)
    for (double& v : row) v = 0.0;
  for (Index p = 0; p < P.count; ++p) {
    if (P.velocity_field[p] != field_) continue;
    double r[3] = {}, l[3] = {};
    for (int d = 0; d < Dim; ++d) {
      r[d] = P.reference_position[p * Dim + d] - initial_centroid_[d];
      l[d] = P.initial_half_width[p * Dim + d];
    }
    const double m = P.mass[p];
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    const double l2 = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) / 3.0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) inertia_[i][j] -= m * r[i] * r[j];
      inertia_[i][i] += m * (r2 + l2 - l[i] * l[i] / 3.0);
    }
  }
  values_.assign(2 * (Dim + kRotations), 0.0);
  for (int d = 0; d < Dim; ++d) values_[Dim + kRotations + d] = position_[d];
}

template <int Dim>
void RigidBody<Dim>::rotate(const double* in, double* out, bool inverse) const {
  if constexpr (Dim == 2) {
    const double c = std::cos(angle_), s = inverse ? -std::sin(angle_) : std::sin(angle_);
    out[0] = c * in[0] - s * in[1];
    out[1] = s * in[0] + c * in[1];
  } else {
    const double w = quaternion_[0];
    const double u[3] = {inverse ? -quaternion_[1] : quaternion_[1],
                         inverse ? -quaternion_[2] : quaternion_[2],
                         inverse ? -quaternion_[3] : quaternion_[3]};
    double t[3], ut[3];  // v' = v + 2 w (u x v) + 2 u x (u x v)
    cross(u, in, t);
    cross(u, t, ut);
    for (int d = 0; d < 3; ++d) out[d] = in[d] + 2.0 * w * t[d] + 2.0 * ut[d];
  }
}

template <int Dim>
Vec<Dim> RigidBody<Dim>::to_initial_frame(const Vec<Dim>& x) const {
  double r[Dim], r0[Dim];
  for (int d = 0; d < Dim; ++d) r[d] = x[d] - position_[d];
  rotate(r, r0, true);
  Vec<Dim> out{};
  for (int d = 0; d < Dim; ++d) out[d] = r0[d] + initial_centroid_[d];
  return out;
}

template <int Dim>
Vec<Dim> RigidBody<Dim>::outward_normal(const Vec<Dim>& x, const Vec<Dim>& towards,
                                        double reach) const {
  Vec<Dim> towards0{};
  rotate(towards.data(), towards0.data(), true);
  const Vec<Dim> n0 = outline_.outward_normal(to_initial_frame(x), towards0, reach);
  Vec<Dim> n{};
  rotate(n0.data(), n.data(), false);
  return n;
}

template <int Dim>
Vec<Dim> RigidBody<Dim>::motion_at(const Vec<Dim>& x, const Vec<Dim>& velocity,
                                   const std::array<double, kRotations>& angular) const {
  Vec<Dim> v = velocity;
  double r[3] = {}, w[3] = {}, wr[3];
  for (int d = 0; d < Dim; ++d) r[d] = x[d] - position_[d];
  if constexpr (Dim == 2)
    w[2] = angular[0];
  else
    for (int d = 0; d < 3; ++d) w[d] = angular[d];
  cross(w, r, wr);
  for (int d = 0; d < Dim; ++d) v[d] += wr[d];
  return v;
}

template <int Dim>
void RigidBody<Dim>::freedoms(const Vec<Dim>& v, const std::array<double, kRotations>& w,
                              double (&u)[kFreedoms]) {
  for (int d = 0; d < Dim; ++d) u[d] = v[d];
  for (int k = 0; k < kRotations; ++k) u[Dim + k] = w[k];
}

// I dw = b on the free rotations only (held ones: dw = 0): the free block of I.
template <int Dim>
void RigidBody<Dim>::solve_free(const double (&I)[3][3], const double* b, double* dw) const {
  bool free[3] = {false, false, false};
  if constexpr (Dim == 3)
    for (int k = 0; k < 3; ++k) free[k] = !held_[Dim + k];
  else
    free[2] = !held_[Dim];  // 2-D: the rotation about z
  solve_free_block(3, &I[0][0], b, free, dw);
}

// The inertia about the centroid in the current frame, R I0 R^T (3-D).
template <int Dim>
void RigidBody<Dim>::world_inertia(double (&I)[3][3]) const {
  double R[3][3];
  for (int j = 0; j < 3; ++j) {  // columns of R: the rotated axes
    double e[3] = {}, c[3];
    e[j] = 1.0;
    rotate(e, c, false);
    for (int i = 0; i < 3; ++i) R[i][j] = c[i];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      I[i][j] = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) I[i][j] += R[i][a] * inertia_[a][b] * R[j][b];
    }
}

template <int Dim>
void RigidBody<Dim>::drive(int dof, TimeFunction function, bool displacement) {
  drive_[dof] = {true, std::move(function), displacement};
  held_[dof] = true;
  const Drive& d = drive_[dof];
  // the rate at t = 0: a velocity's value, a displacement's slope
  const double start = displacement ? d.function.slope_after(0.0) : d.function.value(0.0);
  if (dof < Dim)
    velocity_[dof] = start;
  else
    angular_velocity_[dof - Dim] = start;
}

template <int Dim>
void RigidBody<Dim>::apply(const Vec<Dim>& force, const std::array<double, kRotations>& moment,
                           TimeFunction amplitude) {
  applied_force_ = force;
  applied_moment_ = moment;
  amplitude_ = std::move(amplitude);
}

template <int Dim>
void RigidBody<Dim>::begin_step(const Grid<Dim>& grid, double time, double dt) {
  start_velocity_ = velocity_;
  start_angular_velocity_ = angular_velocity_;
  // the loads' share of each node's external force: (m_body / m) (f - sum_f f_f^int)
  double force[Dim] = {}, moment[3] = {};
  const Index nodes = grid.node_count();
  for (Index n = 0; n < nodes; ++n) {
    const double mb = grid.field_mass[grid.field_node(field_, static_cast<NodeId>(n))];
    if (!(mb > 0.0)) continue;
    double f[3] = {}, r[3] = {}, rf[3];
    for (int d = 0; d < Dim; ++d) {
      double external = grid.force[n * Dim + d];
      for (int k = 0; k < grid.fields; ++k)
        external -= grid.field_force[grid.field_node(k, static_cast<NodeId>(n)) * Dim + d];
      f[d] = mb / grid.mass[n] * external;
      force[d] += f[d];
    }
    const Vec<Dim> x = grid.geometry.node_position(static_cast<NodeId>(n));
    for (int d = 0; d < Dim; ++d) r[d] = x[d] - position_[d];
    cross(r, f, rf);
    for (int k = 0; k < 3; ++k) moment[k] += rf[k];
  }
  const double factor = amplitude_.value(time + 0.5 * dt);
  for (int d = 0; d < Dim; ++d) force[d] += factor * applied_force_[d];
  if constexpr (Dim == 2)
    moment[2] += factor * applied_moment_[0];
  else
    for (int k = 0; k < 3; ++k) moment[k] += factor * applied_moment_[k];
  for (int d = 0; d < Dim; ++d) {
    applied_impulse_[d] = dt * factor * applied_force_[d];
    nodal_load_impulse_[d] = dt * force[d] - applied_impulse_[d];
  }
  for (int k = 0; k < kRotations; ++k) {
    applied_impulse_[Dim + k] = dt * factor * applied_moment_[k];
    nodal_load_impulse_[Dim + k] = dt * moment[Dim == 2 ? 2 : k] - applied_impulse_[Dim + k];
  }
  for (int d = 0; d < Dim; ++d)
    if (!held_[d]) velocity_[d] += dt * force[d] / mass_;
  double dw[3] = {};
  if constexpr (Dim == 2) {
    dw[2] = dt * moment[2] / inertia_[2][2];
    if (!held_[Dim]) angular_velocity_[0] += dw[2];
  } else {
    double I[3][3], w[3] = {angular_velocity_[0], angular_velocity_[1], angular_velocity_[2]};
    world_inertia(I);
    double Iw[3], gyro[3], rhs[3];
    for (int i = 0; i < 3; ++i) Iw[i] = I[i][0] * w[0] + I[i][1] * w[1] + I[i][2] * w[2];
    cross(w, Iw, gyro);
    for (int i = 0; i < 3; ++i) {
      rhs[i] = dt * (moment[i] - gyro[i]);
      gyroscopic_impulse_[i] = dt * gyro[i];
    }
    solve_free(I, rhs, dw);
    for (int k = 0; k < 3; ++k) angular_velocity_[k] += dw[k];
  }
  // driven: the function's displacement over the step, as a velocity
  for (int k = 0; k < Dim + kRotations; ++k) {
    if (!drive_[k].driven) continue;
    const double rate = (drive_[k].at(time + dt) - drive_[k].at(time)) / dt;
    if (k < Dim)
      velocity_[k] = rate;
    else
      angular_velocity_[k - Dim] = rate;
  }
  predicted_velocity_ = velocity_;
  predicted_angular_velocity_ = angular_velocity_;
  clear_impulses();
}

template <int Dim>
void RigidBody<Dim>::clear_impulses() {
  for (int d = 0; d < Dim; ++d) impulse_[d] = 0.0;
  for (double& a : angular_impulse_) a = 0.0;
  for (auto& row : contact_stiffness_)
    for (double& k : row) k = 0.0;
}

template <int Dim>
void RigidBody<Dim>::book(const Vec<Dim>& x, const double* impulse, double material_mass) {
  double r[3] = {}, J[3] = {}, rJ[3];
  for (int d = 0; d < Dim; ++d) {
    r[d] = x[d] - position_[d];
    J[d] = impulse[d];
    impulse_[d] += impulse[d];
  }
  cross(r, J, rJ);
  if constexpr (Dim == 2)
    angular_impulse_[0] += rJ[2];
  else
    for (int k = 0; k < 3; ++k) angular_impulse_[k] += rJ[k];
  // B maps (V, omega) to the body's velocity at x, V + omega x r: 2-D [1 0 -r_y; 0 1 r_x], 3-D
  // [1, -[r]x]; K += m B^T B
  double B[Dim][kFreedoms] = {};
  for (int d = 0; d < Dim; ++d) B[d][d] = 1.0;
  if constexpr (Dim == 2) {
    B[0][2] = -r[1];
    B[1][2] = r[0];
  } else {
    const double cross_matrix[3][3] = {{0, -r[2], r[1]}, {r[2], 0, -r[0]}, {-r[1], r[0], 0}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) B[i][3 + j] = -cross_matrix[i][j];
  }
  for (int i = 0; i < kFreedoms; ++i)
    for (int j = 0; j < kFreedoms; ++j)
      for (int d = 0; d < Dim; ++d) contact_stiffness_[i][j] += material_mass * B[d][i] * B[d][j];
}

template <int Dim>
void RigidBody<Dim>::end_velocity(Vec<Dim>& v, std::array<double, kRotations>& w) const {
  for (int d = 0; d < Dim; ++d)
    v[d] = predicted_velocity_[d] + (held_[d] ? 0.0 : impulse_[d] / mass_);
  if constexpr (Dim == 2) {
    w[0] =
        predicted_angular_velocity_[0] + (held_[Dim] ? 0.0 : angular_impulse_[0] / inertia_[2][2]);
  } else {
    double I[3][3], dw[3];
    world_inertia(I);
    solve_free(I, angular_impulse_.data(), dw);
    for (int k = 0; k < 3; ++k) w[k] = predicted_angular_velocity_[k] + dw[k];
  }
}

// The body's mass matrix over (V, omega): M on the translations, I (2-D: I_zz; 3-D: R I0 R^T)
// on the rotations.
template <int Dim>
void RigidBody<Dim>::mass_matrix(double (&Mb)[kFreedoms][kFreedoms]) const {
  for (auto& row : Mb)
    for (double& m : row) m = 0.0;
  for (int d = 0; d < Dim; ++d) Mb[d][d] = mass_;
  if constexpr (Dim == 2) {
    Mb[2][2] = inertia_[2][2];
  } else {
    double I[3][3];
    world_inertia(I);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Mb[3 + i][3 + j] = I[i][j];
  }
}

// The contacts resolved the material against the body moving with its trial velocity u; their
// impulses give it u' = u* + M_b^-1 J. The two agree at the fixed point, the velocity the body
// and the material it stops share at the step's end. Where the material sticks J = -K (u - u_m)
// exactly (u_m the material's velocity), so the step (M_b + K)^-1 M_b (u' - u) lands on the
// fixed point at once; where it may only not approach (or slips) the impulse falls with u more
// slowly than K says, and the step is shorter than Newton's. Convergence is not proven (nodes
// that start touching, slip, material two bodies share): the core stops after 100 passes.
template <int Dim>
bool RigidBody<Dim>::settled() const {
  Vec<Dim> v;
  std::array<double, kRotations> w;
  end_velocity(v, w);
  double Mb[kFreedoms][kFreedoms], end[kFreedoms], trial[kFreedoms], predicted[kFreedoms];
  mass_matrix(Mb);
  freedoms(v, w, end);
  freedoms(velocity_, angular_velocity_, trial);
  freedoms(predicted_velocity_, predicted_angular_velocity_, predicted);
  double trace = 0.0;
  for (int k = Dim; k < kFreedoms; ++k) trace += Mb[k][k];
  const double gyration2 = trace / kRotations / mass_;  // the radius of gyration, squared
  double residual = 0.0, change = 0.0, speed = 0.0;
  for (int k = 0; k < kFreedoms; ++k) {
    const double weight = k < Dim ? 1.0 : gyration2;  // rotations as speeds at that radius
    residual += weight * (end[k] - trial[k]) * (end[k] - trial[k]);
    change += weight * (end[k] - predicted[k]) * (end[k] - predicted[k]);
    speed += weight * end[k] * end[k];
  }
  return std::sqrt(residual) <= 1e-9 * std::sqrt(change) + 1e-15 * std::sqrt(speed);
}

template <int Dim>
void RigidBody<Dim>::retry() {
  Vec<Dim> v;
  std::array<double, kRotations> w;
  end_velocity(v, w);
  double Mb[kFreedoms][kFreedoms], A[kFreedoms][kFreedoms], end[kFreedoms], trial[kFreedoms];
  double rhs[kFreedoms] = {};
  mass_matrix(Mb);
  freedoms(v, w, end);
  freedoms(velocity_, angular_velocity_, trial);
  for (int i = 0; i < kFreedoms; ++i)
    for (int j = 0; j < kFreedoms; ++j) {
      rhs[i] += Mb[i][j] * (end[j] - trial[j]);
      A[i][j] = Mb[i][j] + contact_stiffness_[i][j];
    }
  bool free[kFreedoms];
  for (int k = 0; k < kFreedoms; ++k) free[k] = !held_[k];
  double step[kFreedoms];
  solve_free_block(kFreedoms, &A[0][0], rhs, free, step);
  for (int d = 0; d < Dim; ++d) velocity_[d] += step[d];
  for (int k = 0; k < kRotations; ++k) angular_velocity_[k] += step[Dim + k];
  clear_impulses();
}

template <int Dim>
void RigidBody<Dim>::book_work() {
  double Mb[kFreedoms][kFreedoms], start[kFreedoms], end[kFreedoms], contact[kFreedoms];
  mass_matrix(Mb);
  freedoms(start_velocity_, start_angular_velocity_, start);
  freedoms(velocity_, angular_velocity_, end);
  freedoms(impulse_, angular_impulse_, contact);
  contact_work_of_step_ = drive_work_of_step_ = 0.0;
  for (int k = 0; k < kFreedoms; ++k) {
    const double mean = 0.5 * (start[k] + end[k]);
    contact_work_of_step_ += contact[k] * mean;
    if (!held_[k]) {
      drive_work_of_step_ += applied_impulse_[k] * mean;
      continue;
    }
    // held: the drive's impulse and the applied one together, M_b du (3-D rotations: plus
    // dt omega x I omega) less the nodes' loads and the contacts
    double momentum = k >= Dim ? gyroscopic_impulse_[k - Dim] : 0.0;
    for (int j = 0; j < kFreedoms; ++j) momentum += Mb[k][j] * (end[j] - start[j]);
    drive_work_of_step_ += (momentum - nodal_load_impulse_[k] - contact[k]) * mean;
  }
}

template <int Dim>
void RigidBody<Dim>::end_step(double dt) {
  end_velocity(velocity_, angular_velocity_);
  book_work();
  for (int d = 0; d < Dim; ++d) values_[d] = impulse_[d] / dt;
  for (int k = 0; k < kRotations; ++k) values_[Dim + k] = angular_impulse_[k] / dt;
  // the motion over the step, with the velocities at its end (symplectic Euler)
  for (int d = 0; d < Dim; ++d) position_[d] += dt * velocity_[d];
  if constexpr (Dim == 2) {
    angle_ += dt * angular_velocity_[0];
  } else {  // q = exp(dt omega / 2) q: the turn by |omega| dt about omega (exact for the step)
    const double* w = angular_velocity_.data();
    const double rate = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double half = 0.5 * rate * dt;
    const double c = std::cos(half), s = rate > 0.0 ? std::sin(half) / rate : 0.0;
    const double r[4] = {c, s * w[0], s * w[1], s * w[2]};
    const std::array<double, 4> q = quaternion_;
    quaternion_[0] = r[0] * q[0] - r[1] * q[1] - r[2] * q[2] - r[3] * q[3];
    quaternion_[1] = r[0] * q[1] + r[1] * q[0] + r[2] * q[3] - r[3] * q[2];
    quaternion_[2] = r[0] * q[2] - r[1] * q[3] + r[2] * q[0] + r[3] * q[1];
    quaternion_[3] = r[0] * q[3] + r[1] * q[2] - r[2] * q[1] + r[3] * q[0];
    double norm = 0.0;
    for (const double e : quaternion_) norm += e * e;
    for (double& e : quaternion_) e /= std::sqrt(norm);
  }
  for (int d = 0; d < Dim; ++d) values_[Dim + kRotations + d] = position_[d];
  if constexpr (Dim == 2) {
    values_[2 * Dim + kRotations] = angle_;
  } else {  // the rotation vector: axis times angle
    const double s = std::sqrt(quaternion_[1] * quaternion_[1] + quaternion_[2] * quaternion_[2] +
                               quaternion_[3] * quaternion_[3]);
    const double angle = 2.0 * std::atan2(s, quaternion_[0]);
    for (int k = 0; k < 3; ++k)
      values_[2 * Dim + kRotations + k] = s > 0.0 ? angle * quaternion_[k + 1] / s : 0.0;
  }
}

template <int Dim>
void RigidBody<Dim>::place_particles(Particles<Dim>& P) const {
  for (Index p = 0; p < P.count; ++p) {
    if (P.velocity_field[p] != field_) continue;
    double r0[Dim], r[Dim];
    for (int d = 0; d < Dim; ++d) r0[d] = P.reference_position[p * Dim + d] - initial_centroid_[d];
    rotate(r0, r, false);
    Vec<Dim> x{};
    for (int d = 0; d < Dim; ++d) x[d] = P.position[p * Dim + d] = position_[d] + r[d];
    const Vec<Dim> v = velocity_at(x);
    for (int d = 0; d < Dim; ++d) P.velocity[p * Dim + d] = v[d];
  }
}

template <int Dim>
void RigidBody<Dim>::outline(std::vector<double>& points, std::vector<std::int32_t>& cells,
                             int& corners) const {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Vec<Dim>> at_start;  // in the frame at t = 0
  cells.clear();
  const RigidOutline<Dim>& o = outline_;
  if constexpr (Dim == 2) {
    if (o.kind == RigidOutline<Dim>::box) {
      at_start = {{o.lo[0], o.lo[1]}, {o.hi[0], o.lo[1]}, {o.hi[0], o.hi[1]}, {o.lo[0], o.hi[1]}};
    } else if (o.kind == RigidOutline<Dim>::ball) {
      for (int k = 0; k < 64; ++k)
        at_start.push_back({o.centre[0] + o.radius * std::cos(2.0 * kPi * k / 64.0),
                            o.centre[1] + o.radius * std::sin(2.0 * kPi * k / 64.0)});
    } else {
      for (const auto& v : o.vertices) at_start.push_back({v[0], v[1]});
    }
    corners = static_cast<int>(at_start.size());
    for (int k = 0; k < corners; ++k) cells.push_back(k);
  } else {
    if (o.kind == RigidOutline<Dim>::box) {  // VTK's hexahedron order
      for (const int k : {0, 1, 3, 2, 4, 5, 7, 6})
        at_start.push_back({(k & 1) ? o.hi[0] : o.lo[0], (k & 2) ? o.hi[1] : o.lo[1],
                            (k & 4) ? o.hi[2] : o.lo[2]});
      corners = 8;
      for (int k = 0; k < 8; ++k) cells.push_back(k);
    } else {  // rings of latitude from pole to pole, 32 points each
      const int rings = 17, around = 32;
      for (int i = 0; i < rings; ++i) {
        const double polar = kPi * i / (rings - 1);
        for (int j = 0; j < around; ++j) {
          const double azimuth = 2.0 * kPi * j / around;
          at_start.push_back({o.centre[0] + o.radius * std::sin(polar) * std::cos(azimuth),
                              o.centre[1] + o.radius * std::sin(polar) * std::sin(azimuth),
                              o.centre[2] + o.radius * std::cos(polar)});
        }
      }
      corners = 4;
      for (int i = 0; i + 1 < rings; ++i)
        for (int j = 0; j < around; ++j) {
          const int a = i * around + j, b = i * around + (j + 1) % around;
          // counter-clockwise seen from outside: the normals point out
          for (const int k : {a, a + around, b + around, b}) cells.push_back(k);
        }
    }
  }
  points.assign(3 * at_start.size(), 0.0);
  for (std::size_t k = 0; k < at_start.size(); ++k) {
    double r0[Dim], r[Dim];
    for (int d = 0; d < Dim; ++d) r0[d] = at_start[k][d] - initial_centroid_[d];
    rotate(r0, r, false);
    for (int d = 0; d < Dim; ++d) points[3 * k + d] = position_[d] + r[d];
  }
}

template <int Dim>
std::vector<std::string> RigidBody<Dim>::reaction_names() const {
  std::vector<std::string> names = force_component_names<Dim>();
  if (Dim == 2) {
    names.push_back("moment_z");
  } else {
    for (const char* a : {"moment_x", "moment_y", "moment_z"}) names.push_back(a);
  }
  for (int d = 0; d < Dim; ++d) names.push_back(std::string("position_") + "xyz"[d]);
  if (Dim == 2) {
    names.push_back("rotation");
  } else {
    for (const char* a : {"rotation_x", "rotation_y", "rotation_z"}) names.push_back(a);
  }
  return names;
}

template <int Dim>
std::vector<std::string> RigidBody<Dim>::reaction_units() const {
  std::vector<std::string> units(Dim, force_unit<Dim>());
  units.insert(units.end(), kRotations, Dim == 2 ? "N m/m" : "N m");
  units.insert(units.end(), Dim, "m");
  units.insert(units.end(), kRotations, "rad");
  return units;
}

template <int Dim>
void RigidBody<Dim>::save_state(ConditionState& state) const {
  state.put("position", std::vector<double>(position_.begin(), position_.end()));
  state.put("velocity", std::vector<double>(velocity_.begin(), velocity_.end()));
  state.put("angular_velocity",
            std::vector<double>(angular_velocity_.begin(), angular_velocity_.end()));
  state.put("rotation", Dim == 2 ? std::vector<double>{angle_}
                                 : std::vector<double>(quaternion_.begin(), quaternion_.end()));
}

template <int Dim>
void RigidBody<Dim>::restore_state(const ConditionState& state) {
  auto take = [&](const char* name, double* out, std::size_t n) {
    const auto* v = state.get(name);
    if (!v || v->size() != n)
      throw InputError(std::string("rigid body: the saved state has no ") + name + " of " +
                       std::to_string(n) + " values");
    std::copy(v->begin(), v->end(), out);
  };
  take("position", position_.data(), Dim);
  take("velocity", velocity_.data(), Dim);
  take("angular_velocity", angular_velocity_.data(), kRotations);
  if (Dim == 2)
    take("rotation", &angle_, 1);
  else
    take("rotation", quaternion_.data(), 4);
}

template struct RigidOutline<2>;
template struct RigidOutline<3>;
template class RigidBody<2>;
template class RigidBody<3>;

}  // namespace tsuchi

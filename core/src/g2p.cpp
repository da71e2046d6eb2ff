// Phase: grid-to-particle, eqs. 64-65 (FLIP, a FLIP/PIC blend, APIC or XPIC), and the MUSL
// re-map of eq. 66.
#include "tsuchi/solver.hpp"

#include <omp.h>

#include <algorithm>

#include "solver_internal.hpp"

namespace tsuchi {

using namespace detail;

// APIC's affine velocity C_p = B_p D_p^-1 from the grid velocities v_j at particle p's stencil
// (Jiang et al. 2015): B_p = sum_j N_j v_j (x_j - x_p)^T, D_p = sum_j N_j (x_j - x_p)(x_j - x_p)^T
// about the stencil's centre (APIC refuses linear shapes; Solver::initialize).
template <int Dim, class NodalVelocity>
void affine_velocity_of(const GridGeometry<Dim>& g, const StencilTable<Dim>& stencils, Index p,
                        NodalVelocity&& velocity_at, double* C) {
  const int S = stencils.nodes_per_particle;
  const double* w = &stencils.weight[p * S];
  // D_p vanishes along an axis for shapes folded at the grid's faces (B-splines) on the face
  // itself: there the gradient form, which is B_p D_p^-1 wherever D_p is invertible.
  auto gradient_form = [&] {
    for (int k = 0; k < Dim * Dim; ++k) C[k] = 0.0;
    for (int j = 0; j < S; ++j) {
      const double* v = velocity_at(j);
      const double* grad = &stencils.gradient[(p * S + j) * Dim];
      for (int d = 0; d < Dim; ++d)
        for (int c = 0; c < Dim; ++c) C[d * Dim + c] += v[d] * grad[c];
    }
  };
  const StencilCoordinates<Dim> at(g, stencils.first_node[p], stencils.width);
  double centre[Dim];
  stencil_centre(at, w, S, centre);
  double B[Dim][Dim] = {}, D[Dim][Dim] = {};
  for (int j = 0; j < S; ++j) {
    const double* v = velocity_at(j);
    double r[Dim];
    for (int c = 0; c < Dim; ++c) r[c] = at.at(c, j) - centre[c];
    for (int a = 0; a < Dim; ++a)
      for (int c = 0; c < Dim; ++c) {
        B[a][c] += w[j] * v[a] * r[c];
        D[a][c] += w[j] * r[a] * r[c];
      }
  }
  double trace = 0.0, Dinv[Dim][Dim];
  for (int a = 0; a < Dim; ++a) trace += D[a][a];
  const double det = symmetric_inverse(D, Dinv);
  if (!(det > 1e-12 * std::pow(trace / Dim, Dim))) return gradient_form();
  for (int a = 0; a < Dim; ++a)
    for (int c = 0; c < Dim; ++c) {
      double sum = 0.0;
      for (int k = 0; k < Dim; ++k) sum += B[a][k] * Dinv[k][c];
      C[a * Dim + c] = sum;
    }
}

// eq. 64: X_p += dt sum_i v_i^L N_ip with every transfer; eq. 65 by velocity_transfer:
//   flip:  v_p += dt sum_i a_i N_ip
//   blend: v_p = alpha (v_p + dt sum_i a_i N_ip) + (1 - alpha) sum_i v_i^L N_ip
//   apic:  v_p = sum_i v_i^L N_ip, and C_p from the same v_i^L
//   xpic:  v_p = sum_i v*_i N_ip, v* the grid velocity of extend_pic_velocity
template <int Dim>
void Solver<Dim>::update_particles(double dt) {
  if (velocity_transfer == VelocityTransfer::xpic) extend_pic_velocity(dt);
  PhaseTimer timer(phase_seconds_[kG2PPhase]);
  const int S = stencils.nodes_per_particle;
  const VelocityTransfer transfer = velocity_transfer;
  const double alpha = transfer == VelocityTransfer::blend ? flip_fraction : 1.0;
#pragma omp parallel for schedule(static) if (parallel_)
  for (Index p = 0; p < particles.count; ++p) {
    double dx[Dim] = {}, dv[Dim] = {}, extended[Dim] = {};
    const Index first = stencils.first_node[p];
    for (int j = 0; j < S; ++j) {
      const Index e = p * S + j;
      const Index n = first + stencils.offset[j];
      const double w = stencils.weight[e];
      const double* v = nodal_value(grid.velocity, grid.field_velocity, p, n);
      const double* a = nodal_value(grid.acceleration, grid.field_acceleration, p, n);
      for (int d = 0; d < Dim; ++d) {
        dx[d] += w * v[d];
        dv[d] += w * a[d];
      }
      if (transfer == VelocityTransfer::xpic) {
        const double* x = nodal_value(xpic_velocity_, xpic_field_velocity_, p, n);
        for (int d = 0; d < Dim; ++d) extended[d] += w * x[d];
      }
    }
    double* velocity = &particles.velocity[p * Dim];
    for (int d = 0; d < Dim; ++d) {
      particles.position[p * Dim + d] += dt * dx[d];  // eq. 64
      switch (transfer) {                             // eq. 65
        case VelocityTransfer::flip:
          velocity[d] += dt * dv[d];
          break;
        case VelocityTransfer::blend:
          velocity[d] = alpha * (velocity[d] + dt * dv[d]) + (1.0 - alpha) * dx[d];
          break;
        case VelocityTransfer::apic:
          velocity[d] = dx[d];
          break;
        case VelocityTransfer::xpic:
          velocity[d] = extended[d];
          break;
      }
    }
    if (transfer == VelocityTransfer::apic)
      affine_velocity_of(
          grid.geometry, stencils, p,
          [&](int j) {
            return nodal_value(grid.velocity, grid.field_velocity, p, first + stencils.offset[j]);
          },
          &particles.affine_velocity[p * Dim * Dim]);
  }
}

// XPIC(m) (Hammerquist & Nairn 2017): the particles take the grid velocity v* + dt a, with
//   v* = sum_{k=1..m} (-1)^(k+1) C(m, k) (S+ S)^(k-1) v^k,
// v^k = v^L - dt a the velocity mapped from the particles, and S+ S the map grid -> particles
// -> grid. Then S (v* + dt a) = v_p - (I - S S+)^m v_p + dt S a: the FLIP update less the part
// of the particles' velocities that the grid does not see, filtered to order m (m = 1: PIC).
// A mirror's component (ConstraintRows::Fixed::mirror) is the prescription's in every term: v^k
// there is the prescription (v^L - dt a with a = 0, docs/theory.md, "Supports and mirrors"),
// and each (S+ S)^(k-1) v^k is held to it, so that v* is the prescription's there (the
// coefficients sum to one) and a symmetry face is the mirror (tests/test_symmetry_face.cpp). With
// several velocity fields each field's values go through the same series (a particle reads its own
// field where fields are apart, as in G2P). The constraints, and the contacts between bodies, hold
// the result as they hold MUSL's re-mapped velocity.
template <int Dim>
void Solver<Dim>::extend_pic_velocity(double dt) {
  const int m = xpic_order;
  // fn(mass, v^L, a, term, sum, result) for the nodes' values and, with several fields, the
  // fields'
  auto for_each_part = [&](auto&& fn) {
    fn(grid.mass, grid.velocity, grid.acceleration, xpic_term_, xpic_sum_, xpic_velocity_);
    if (grid.fields > 1)
      fn(grid.field_mass, grid.field_velocity, grid.field_acceleration, xpic_field_term_,
         xpic_field_sum_, xpic_field_velocity_);
  };
  for_each_part([&](const std::vector<double>& mass, const std::vector<double>& v,
                    const std::vector<double>& a, std::vector<double>& term,
                    std::vector<double>& sum, std::vector<double>&) {
    term.resize(v.size());
    sum.resize(v.size());
    const Index n = static_cast<Index>(mass.size());
#pragma omp parallel for schedule(static) if (parallel_)
    for (Index i = 0; i < n; ++i)
      for (int d = 0; d < Dim; ++d) {
        const Index k = i * Dim + d;
        term[k] = mass[i] > 0.0 ? m * (v[k] - dt * a[k]) : 0.0;  // C(m, 1) v^k
        sum[k] = term[k];
      }
  });
  double coefficient = m;  // C(m, k - 1)
  for (int k = 2; k <= m; ++k) {
    project_through_particles(xpic_term_, xpic_field_term_);  // (S+ S) term
    hold_prescribed_components(coefficient);
    const double ratio = static_cast<double>(m - k + 1) / k;  // C(m, k) / C(m, k - 1)
    coefficient *= ratio;
    const double sign = k % 2 == 0 ? -1.0 : 1.0;
    for_each_part([&](const std::vector<double>&, const std::vector<double>&,
                      const std::vector<double>&, std::vector<double>& term,
                      std::vector<double>& sum, std::vector<double>&) {
      const Index n = static_cast<Index>(term.size());
#pragma omp parallel for schedule(static) if (parallel_)
      for (Index i = 0; i < n; ++i) {
        term[i] *= ratio;
        sum[i] += sign * term[i];
      }
    });
  }
  for_each_part([&](const std::vector<double>& mass, const std::vector<double>&,
                    const std::vector<double>& a, std::vector<double>&,
                    const std::vector<double>& sum, std::vector<double>& result) {
    result.resize(sum.size());
    const Index n = static_cast<Index>(mass.size());
#pragma omp parallel for schedule(static) if (parallel_)
    for (Index i = 0; i < n; ++i)
      for (int d = 0; d < Dim; ++d) {
        const Index k = i * Dim + d;
        result[k] = mass[i] > 0.0 ? sum[k] + dt * a[k] : 0.0;
      }
  });
  std::swap(grid.velocity, xpic_velocity_);  // the constraints act on the grid's velocities
  std::swap(grid.field_velocity, xpic_field_velocity_);
  constrain_remapped_velocity();
  std::swap(grid.velocity, xpic_velocity_);
  std::swap(grid.field_velocity, xpic_field_velocity_);
}

// XPIC's terms at the mirrors' components: C(m, k - 1) times the prescription (v^L - dt a
// there), on every field.
template <int Dim>
void Solver<Dim>::hold_prescribed_components(double coefficient) {
  const bool fields = grid.fields > 1;
  for (const auto& f : constraints_.fixed_rows()) {
    if (!f.mirror) continue;  // a support's v^k is the mapped velocity (v^L - dt a) already
    const double start = coefficient * f.value;
    xpic_term_[static_cast<Index>(f.node) * Dim + f.axis] = start;
    if (fields)
      for (int field = 0; field < grid.fields; ++field)
        xpic_field_term_[grid.field_node(field, f.node) * Dim + f.axis] = start;
  }
}

template <int Dim>
void Solver<Dim>::project_through_particles(std::vector<double>& u, std::vector<double>& u_field) {
  const int S = stencils.nodes_per_particle;
  xpic_particle_.resize(particles.count * Dim);
#pragma omp parallel for schedule(static) if (parallel_)
  for (Index p = 0; p < particles.count; ++p) {
    double up[Dim] = {};
    const Index first = stencils.first_node[p];
    for (int j = 0; j < S; ++j) {
      const double w = stencils.weight[p * S + j];
      const double* value = nodal_value(u, u_field, p, first + stencils.offset[j]);
      for (int d = 0; d < Dim; ++d) up[d] += w * value[d];
    }
    for (int d = 0; d < Dim; ++d) xpic_particle_[p * Dim + d] = up[d];
  }
  std::fill(u.begin(), u.end(), 0.0);
  std::fill(u_field.begin(), u_field.end(), 0.0);
  const bool fields = grid.fields > 1;
  const Index nodes = grid.node_count();
  for_each_particle_by_strip([&](Index p) {
    const Index first = stencils.first_node[p];
    const double mp = particles.mass[p];
    const Index field_offset = fields ? particles.velocity_field[p] * nodes : 0;
    for (int j = 0; j < S; ++j) {
      const double wm = stencils.weight[p * S + j] * mp;
      const Index n = first + stencils.offset[j];
      for (int d = 0; d < Dim; ++d) {
        u[n * Dim + d] += wm * xpic_particle_[p * Dim + d];
        if (fields) u_field[(n + field_offset) * Dim + d] += wm * xpic_particle_[p * Dim + d];
      }
    }
  });
  auto divide = [&](std::vector<double>& values, const std::vector<double>& mass) {
    const Index n = static_cast<Index>(mass.size());
#pragma omp parallel for schedule(static) if (parallel_)
    for (Index i = 0; i < n; ++i)
      for (int d = 0; d < Dim; ++d)
        values[i * Dim + d] = mass[i] > 0.0 ? values[i * Dim + d] / mass[i] : 0.0;
  };
  divide(u, grid.mass);
  if (fields) divide(u_field, grid.field_mass);
}

template <int Dim>
void Solver<Dim>::remap_velocity() {
  // eq. 66: v_i^{k+1} = sum_p M_p v_p^{k+1} N_i(X_p^k) / m_i, with the step's stencils and mass.
  const Index n = grid.node_count() * Dim;
#pragma omp parallel for schedule(static) if (parallel_)
  for (Index i = 0; i < n; ++i) grid.velocity[i] = 0.0;
  std::fill(grid.field_velocity.begin(), grid.field_velocity.end(), 0.0);
  map_momentum();
  compute_nodal_velocity();
}

template void Solver<2>::extend_pic_velocity(double dt);
template void Solver<3>::extend_pic_velocity(double dt);
template void Solver<2>::project_through_particles(std::vector<double>& u,
                                                   std::vector<double>& u_field);
template void Solver<3>::project_through_particles(std::vector<double>& u,
                                                   std::vector<double>& u_field);
template void Solver<2>::hold_prescribed_components(double coefficient);
template void Solver<3>::hold_prescribed_components(double coefficient);
template void Solver<2>::update_particles(double dt);
template void Solver<3>::update_particles(double dt);
template void Solver<2>::remap_velocity();
template void Solver<3>::remap_velocity();

}  // namespace tsuchi

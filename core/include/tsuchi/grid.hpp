#pragma once
// The structured background grid: cells of size h (cell_size), nodes at the cell corners, or
// graded along an axis (grid.refine in a scenario): there each coarse cell of size h is split
// into 2^level equal cells, and adjacent coarse cells differ by at most one level, so that
// neighbouring cells differ in size by at most a factor of two (docs/theory.md, "Graded
// grids"). Node (i, j[, k]) has the flat index i + n0 * (j + n1 * k).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "tsuchi/types.hpp"

namespace tsuchi {

template <int Dim>
struct GridGeometry {
  Vec<Dim> origin{};             // position of node 0 [m]
  double cell_size = 1.0;        // h [m]: the coarse cell size (every cell's, where uniform)
  std::array<int, Dim> cells{};  // cells per direction
  std::array<int, Dim> nodes{};  // cells + 1 per direction
  // Graded axes only (empty where the axis is uniform):
  std::array<std::vector<double>, Dim> coordinate{};  // the nodes' coordinates [m]
  std::array<std::vector<int>, Dim> coarse_first{};   // per coarse cell: its first cell
  std::array<std::vector<int>, Dim> coarse_level{};   // per coarse cell: split into 2^level

  bool graded(int d) const { return !coordinate[d].empty(); }
  bool graded() const {
    for (int d = 0; d < Dim; ++d)
      if (graded(d)) return true;
    return false;
  }
  int coarse_cells(int d) const {
    return graded(d) ? static_cast<int>(coarse_first[d].size()) : cells[d];
  }
  Index node_count() const {
    Index n = 1;
    for (int d = 0; d < Dim; ++d) n *= nodes[d];
    return n;
  }
  NodeId flat(const std::array<int, Dim>& ijk) const {
    NodeId id = ijk[Dim - 1];
    for (int d = Dim - 2; d >= 0; --d) id = id * nodes[d] + ijk[d];
    return id;
  }
  std::array<int, Dim> multi(NodeId id) const {
    std::array<int, Dim> ijk{};
    for (int d = 0; d < Dim; ++d) {
      ijk[d] = id % nodes[d];
      id /= nodes[d];
    }
    return ijk;
  }
  double node_coordinate(int d, int i) const {
    return graded(d) ? coordinate[d][i] : origin[d] + i * cell_size;
  }
  // The width of cell c along axis d [m].
  double cell_width(int d, int c) const {
    return graded(d) ? coordinate[d][c + 1] - coordinate[d][c] : cell_size;
  }
  double smallest_cell_size() const {
    double h = cell_size;
    for (int d = 0; d < Dim; ++d)
      for (int c = 0; graded(d) && c < cells[d]; ++c) h = std::min(h, cell_width(d, c));
    return h;
  }
  // The cell along axis d that holds coordinate x (cell c spans [x_c, x_c+1)), or -1 where x
  // is outside [origin, upper) or NaN.
  int cell_of(int d, double x) const {
    const double u = (x - origin[d]) / cell_size;  // in coarse cells
    const int coarse = coarse_cells(d);
    if (!(u >= 0.0 && u < coarse)) return -1;
    const int cc = std::min(static_cast<int>(u), coarse - 1);
    if (!graded(d)) return cc;
    const int split = 1 << coarse_level[d][cc];
    int c = coarse_first[d][cc] + std::min(static_cast<int>((u - cc) * split), split - 1);
    const std::vector<double>& X = coordinate[d];  // round-off at a node: the exact test
    while (c > 0 && x < X[c]) --c;
    while (c + 1 < cells[d] && x >= X[c + 1]) ++c;
    return c;
  }
  // The lowest node along axis d at or above x - tol, and the highest at or below x + tol, in
  // [0, cells]; tol in coarse cells.
  int node_at_or_above(int d, double x, double tol) const {
    if (!graded(d))
      return std::max(0, static_cast<int>(std::ceil((x - origin[d]) / cell_size - tol)));
    const double y = x - tol * cell_size;
    const int c = cell_of(d, y);
    if (c < 0) return y < origin[d] ? 0 : (y <= upper(d) ? cells[d] : cells[d] + 1);  // + 1: none
    return coordinate[d][c] >= y ? c : c + 1;
  }
  int node_at_or_below(int d, double x, double tol) const {
    if (!graded(d))
      return std::min(cells[d], static_cast<int>(std::floor((x - origin[d]) / cell_size + tol)));
    const double y = x + tol * cell_size;
    const int c = cell_of(d, y);
    if (c < 0) return y < origin[d] ? -1 : cells[d];
    return c;
  }
  double upper(int d) const {
    return graded(d) ? coordinate[d].back() : origin[d] + cells[d] * cell_size;
  }
  Vec<Dim> node_position(NodeId id) const {
    const auto ijk = multi(id);
    Vec<Dim> x{};
    for (int d = 0; d < Dim; ++d) x[d] = node_coordinate(d, ijk[d]);
    return x;
  }
  Vec<Dim> upper() const {
    Vec<Dim> x{};
    for (int d = 0; d < Dim; ++d) x[d] = upper(d);
    return x;
  }

  // Grade axis d: coarse cell c (of level.size()) split into 2^level[c] cells; neighbouring
  // levels must differ by at most one (the GIMP stencil relies on it). All zeros: uniform.
  void grade(int d, const std::vector<int>& level) {
    for (std::size_t c = 0; c < level.size(); ++c)
      if (level[c] < 0 || level[c] > 20 || (c > 0 && std::abs(level[c] - level[c - 1]) > 1))
        throw std::invalid_argument(
            "GridGeometry::grade: levels must lie in [0, 20] and differ "
            "by at most one between neighbouring coarse cells");
    coordinate[d].clear();
    coarse_first[d].clear();
    coarse_level[d].clear();
    cells[d] = static_cast<int>(level.size());
    nodes[d] = cells[d] + 1;
    if (std::all_of(level.begin(), level.end(), [](int l) { return l == 0; })) return;
    coarse_level[d] = level;
    for (int cc = 0; cc < static_cast<int>(level.size()); ++cc) {
      coarse_first[d].push_back(static_cast<int>(coordinate[d].size()));
      const int split = 1 << level[cc];
      for (int k = 0; k < split; ++k)
        coordinate[d].push_back(origin[d] + (cc + static_cast<double>(k) / split) * cell_size);
    }
    coordinate[d].push_back(origin[d] + static_cast<double>(level.size()) * cell_size);
    cells[d] = static_cast<int>(coordinate[d].size()) - 1;
    nodes[d] = cells[d] + 1;
  }
};

// Nodal fields (eqs. 60-66). velocity holds v_i = (m v)_i / m_i after P2G, v^L after the grid
// update (eq. 63) and the re-mapped v^{k+1} after eq. 66; acceleration holds a_i of eq. 62 as
// modified by the conditions (the particle velocity update, eq. 65, uses it).
//
// Velocity fields (docs/theory.md, "Velocity fields"). With more than one (bodies that name a
// `velocity_field`), every particle also maps to the arrays of its own field, and a condition
// may hold one field apart at a node (`hold_field`): that field then moves there with its own
// momentum and forces, the node's other fields with theirs, and their particles read each
// their own; the fields there are in frictionless contact (they may slip past each other and
// separate, not interpenetrate; the normal from their mass gradients). At every other node
// all fields move together (velocity, acceleration), exactly as with one field.
template <int Dim>
struct Grid {
  GridGeometry<Dim> geometry;
  std::vector<double> mass;          // m_i
  std::vector<double> velocity;      // Dim per node
  std::vector<double> force;         // Dim per node: f^int + f^ext
  std::vector<double> acceleration;  // Dim per node
  // More than one field only (else empty); field f of node n at f * node_count() + n:
  int fields = 1;
  std::vector<double> field_mass;           // m_i of the field's particles
  std::vector<double> field_mass_gradient;  // Dim per field node: sum_p m_p grad N_ip (it
                                            // points out of the field's material)
  std::vector<double> field_velocity;       // Dim per field node: as velocity, the field's own
  std::vector<double> field_force;          // Dim per field node: the field's f^int
  std::vector<double> field_acceleration;   // Dim per field node: as acceleration
  std::vector<std::uint32_t> held;          // per node: bit f = field f held apart this step
  // per node: bit f = field f has mass there and so has a field it is in contact with (the
  // scenario's `contact` pairs); set each step after P2G
  std::vector<std::uint32_t> in_contact;

  void allocate(const GridGeometry<Dim>& g, int field_count = 1) {
    geometry = g;
    const Index n = g.node_count();
    mass.assign(n, 0.0);
    velocity.assign(n * Dim, 0.0);
    force.assign(n * Dim, 0.0);
    acceleration.assign(n * Dim, 0.0);
    fields = field_count;
    const Index nf = fields > 1 ? n * fields : 0;
    field_mass.assign(nf, 0.0);
    field_mass_gradient.assign(nf * Dim, 0.0);
    field_velocity.assign(nf * Dim, 0.0);
    field_force.assign(nf * Dim, 0.0);
    field_acceleration.assign(nf * Dim, 0.0);
    held.assign(fields > 1 ? n : 0, 0u);
    in_contact.assign(fields > 1 ? n : 0, 0u);
  }
  Index node_count() const { return geometry.node_count(); }
  Index field_node(int f, NodeId n) const { return f * node_count() + n; }
  // Whether the fields at node n move apart in this step (a field held apart there, or bodies
  // in contact): each particle then reads its own field's values there.
  bool apart(Index n) const { return fields > 1 && (held[n] | in_contact[n]) != 0; }

  // Impose velocity component `d` of node `n` to `value` after the grid update (eq. 63), with
  // the acceleration from the velocity v_start the node is taken to have had after P2G
  // (eq. 65 uses it): a = (value - v_start) / dt. v_start is the velocity mapped from the
  // particles at a support, the prescription itself at a mirror (a = 0 there;
  // ConstraintRows::Fixed::mirror). Returns the force the constraint applied to
  // the node, m_i (a_new - a_old) [N].
  // With several fields every field's component is prescribed too, with the node's
  // acceleration (so that the fields' impulses sum to the reaction), so that the constraint
  // holds where a field is held apart.
  double prescribe_velocity(NodeId n, int d, double value, double v_start, double dt) {
    double& v = velocity[static_cast<Index>(n) * Dim + d];
    double& a = acceleration[static_cast<Index>(n) * Dim + d];
    const double a_new = (value - v_start) / dt;
    const double reaction = mass[n] * (a_new - a);
    a = a_new;
    v = value;
    if (fields > 1)
      for (int f = 0; f < fields; ++f) {
        const Index k = field_node(f, n) * Dim + d;
        field_acceleration[k] = a_new;
        field_velocity[k] = value;
      }
    return reaction;
  }

  // Set velocity component d of node n (and of every field there) without a reaction: the
  // MUSL re-map's and USF's v^k constraints.
  void set_velocity(NodeId n, int d, double value) {
    velocity[static_cast<Index>(n) * Dim + d] = value;
    if (fields > 1)
      for (int f = 0; f < fields; ++f) field_velocity[field_node(f, n) * Dim + d] = value;
  }

  // Field f moves on its own at node n for the rest of the step.
  void hold_field(NodeId n, int f) { held[n] |= 1u << f; }
  // Change field f's velocity at node n by dv (and its acceleration by dv / dt where dt > 0),
  // a constraint on that field alone; the node's centre of mass takes the same impulse.
  void change_field_velocity(NodeId n, int f, const double* dv, double dt) {
    const Index k = field_node(f, n);
    const double share = field_mass[k] / mass[n];
    for (int d = 0; d < Dim; ++d) {
      field_velocity[k * Dim + d] += dv[d];
      velocity[n * Dim + d] += share * dv[d];
      if (dt > 0.0) {
        field_acceleration[k * Dim + d] += dv[d] / dt;
        acceleration[n * Dim + d] += share * dv[d] / dt;
      }
    }
  }
};

}  // namespace tsuchi

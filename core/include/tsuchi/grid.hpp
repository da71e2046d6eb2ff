#pragma once
// The dense structured background grid: square (cubic) cells of size h, nodes at the cell
// corners. Node (i, j[, k]) has the flat index i + n0 * (j + n1 * k).
#include <cmath>
#include <vector>

#include "tsuchi/types.hpp"

namespace tsuchi {

template <int Dim>
struct GridGeometry {
  Vec<Dim> origin{};             // position of node 0 [m]
  double cell_size = 1.0;        // h [m]
  std::array<int, Dim> cells{};  // cells per direction
  std::array<int, Dim> nodes{};  // cells + 1 per direction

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
  double node_coordinate(int d, int i) const { return origin[d] + i * cell_size; }
  Vec<Dim> node_position(NodeId id) const {
    const auto ijk = multi(id);
    Vec<Dim> x{};
    for (int d = 0; d < Dim; ++d) x[d] = node_coordinate(d, ijk[d]);
    return x;
  }
  Vec<Dim> upper() const {
    Vec<Dim> x{};
    for (int d = 0; d < Dim; ++d) x[d] = origin[d] + cells[d] * cell_size;
    return x;
  }
};

// Nodal fields (eqs. 60-66). velocity holds v_i = (m v)_i / m_i after P2G, v^L after the grid
// update (eq. 63) and the re-mapped v^{k+1} after eq. 66; acceleration holds a_i of eq. 62 as
// modified by the conditions (the particle velocity update, eq. 65, uses it).
template <int Dim>
struct Grid {
  GridGeometry<Dim> geometry;
  std::vector<double> mass;          // m_i
  std::vector<double> velocity;      // Dim per node
  std::vector<double> force;         // Dim per node: f^int + f^ext
  std::vector<double> acceleration;  // Dim per node

  void allocate(const GridGeometry<Dim>& g) {
    geometry = g;
    const Index n = g.node_count();
    mass.assign(n, 0.0);
    velocity.assign(n * Dim, 0.0);
    force.assign(n * Dim, 0.0);
    acceleration.assign(n * Dim, 0.0);
  }
  Index node_count() const { return geometry.node_count(); }

  // Impose velocity component `d` of node `n` to `value` after the grid update (eq. 63),
  // keeping the acceleration consistent with the velocity the node had after P2G, v_start
  // (eq. 65 uses it): a = (value - v_start) / dt. Returns the force the constraint applied to
  // the node, m_i (a_new - a_old) [N].
  double prescribe_velocity(NodeId n, int d, double value, double v_start, double dt) {
    double& v = velocity[static_cast<Index>(n) * Dim + d];
    double& a = acceleration[static_cast<Index>(n) * Dim + d];
    const double a_new = (value - v_start) / dt;
    const double reaction = mass[n] * (a_new - a);
    a = a_new;
    v = value;
    return reaction;
  }
};

}  // namespace tsuchi

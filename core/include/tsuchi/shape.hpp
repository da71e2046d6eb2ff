#pragma once
// Shape-function plugin interface. A shape function declares its support (nodes per direction
// per particle, W) and, for a batch of particles, writes each stencil's lowest node and its
// W^Dim weights N_i(X_p) and gradients G_ip = grad N_i(X_p) into the stencil table the core
// owns. Per-particle sizes
// (half-widths, for GIMP) and the deformation gradient (for cpGIMP) are inputs; a shape
// function may update the current half-widths. Weights must sum to one to round-off.
#include <array>
#include <vector>

#include "tsuchi/error.hpp"
#include "tsuchi/grid.hpp"
#include "tsuchi/types.hpp"

namespace tsuchi {

// A particle's stencil is the block of W nodes per direction from its lowest node, in
// flat-index order (x fastest): entry j is node first_node[p] + offset[j], the same offsets for
// every particle. So one node id per particle is stored, not W^Dim.
template <int Dim>
struct StencilTable {
  static constexpr int kMaxNodes = Dim == 2 ? 16 : 64;  // W <= 4
  int width = 0;                                        // W: nodes per direction
  int nodes_per_particle = 0;                           // S = W^Dim
  std::vector<NodeId> first_node;                       // per particle: the stencil's lowest node
  std::array<NodeId, kMaxNodes> offset{};               // node of entry j minus the lowest node
  std::vector<double> weight;                           // S per particle
  std::vector<double> gradient;                         // S * Dim per particle [1/m]

  NodeId node(Index p, int j) const { return first_node[p] + offset[j]; }

  void allocate(Index particles, int w, const GridGeometry<Dim>& grid) {
    if (w < 1 || w > 4) throw InputError("a shape function's support must be 1 to 4 nodes wide");
    width = w;
    nodes_per_particle = 1;
    for (int d = 0; d < Dim; ++d) nodes_per_particle *= w;
    for (int j = 0; j < nodes_per_particle; ++j) {
      NodeId o = 0, stride = 1;
      for (int d = 0, k = j; d < Dim; ++d, k /= w) {
        o += static_cast<NodeId>(k % w) * stride;
        stride *= static_cast<NodeId>(grid.nodes[d]);
      }
      offset[j] = o;
    }
    first_node.assign(particles, 0);
    weight.assign(particles * nodes_per_particle, 0.0);
    gradient.assign(particles * nodes_per_particle * Dim, 0.0);
  }
};

// The particles [begin, end) to evaluate; arrays are the core's full particle arrays.
template <int Dim>
struct ShapeBatch {
  Index begin = 0, end = 0;
  const double* position = nullptr;              // Dim per particle
  const double* deformation_gradient = nullptr;  // Dim*Dim per particle
  const double* initial_half_width = nullptr;    // Dim per particle
  double* half_width = nullptr;  // Dim per particle, written if updates_half_width(), else null
  StencilTable<Dim>* table = nullptr;
};

template <int Dim>
class ShapeFunction {
 public:
  virtual ~ShapeFunction() = default;
  // Nodes per direction that one particle touches (2 for linear, 3 for GIMP and B-splines).
  virtual int support_width() const = 0;
  // Fill the stencils of the batch: each particle's lowest node (first_node) and the weights
  // and gradients of its W nodes per direction in flat-index order (write_tensor_product_stencil
  // does both). Returns the index of the first particle whose stencil does not fit in the grid,
  // or -1.
  virtual Index evaluate(const GridGeometry<Dim>& grid, const ShapeBatch<Dim>& batch) const = 0;
  // Whether evaluate() writes particles' current half-widths (a deforming domain, as in
  // cpGIMP). Where it does not, the core keeps only the initial ones, and batch.half_width is
  // null.
  virtual bool updates_half_width() const { return false; }
  // Whether evaluate() handles graded axes (GridGeometry::graded). The core refuses a graded
  // grid for a shape function that does not.
  virtual bool supports_graded_grid() const { return false; }
};

// For tensor-product shape functions: write particle p's stencil from its lowest node `base`
// and the 1-D weights n[d][k] and derivatives dn[d][k] of the W nodes base[d] + k along each
// direction, in flat-index order (x fastest).
template <int Dim, int W>
inline void write_tensor_product_stencil(const GridGeometry<Dim>& grid, const int* base,
                                         const double (*n)[W], const double (*dn)[W],
                                         StencilTable<Dim>& table, Index p) {
  static_assert(Dim == 2 || Dim == 3);
  constexpr int S = Dim == 2 ? W * W : W * W * W;
  double* weight = table.weight.data();
  double* gradient = table.gradient.data();
  Index e = p * S;
  if constexpr (Dim == 2) {
    table.first_node[p] = base[1] * grid.nodes[0] + base[0];
    for (int j = 0; j < W; ++j) {
      for (int i = 0; i < W; ++i, ++e) {
        weight[e] = n[0][i] * n[1][j];
        gradient[2 * e] = dn[0][i] * n[1][j];
        gradient[2 * e + 1] = n[0][i] * dn[1][j];
      }
    }
  } else {
    table.first_node[p] = (base[2] * grid.nodes[1] + base[1]) * grid.nodes[0] + base[0];
    for (int k = 0; k < W; ++k)
      for (int j = 0; j < W; ++j) {
        for (int i = 0; i < W; ++i, ++e) {
          weight[e] = n[0][i] * n[1][j] * n[2][k];
          gradient[3 * e] = dn[0][i] * n[1][j] * n[2][k];
          gradient[3 * e + 1] = n[0][i] * dn[1][j] * n[2][k];
          gradient[3 * e + 2] = n[0][i] * n[1][j] * dn[2][k];
        }
      }
  }
}

}  // namespace tsuchi

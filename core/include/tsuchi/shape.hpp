#pragma once
// Shape-function plugin interface. A shape function declares its support (nodes per direction
// per particle, W) and, for a batch of particles, writes W^Dim node ids, weights N_i(X_p) and
// gradients G_ip = grad N_i(X_p) into the stencil table the core owns. Per-particle sizes
// (half-widths, for GIMP) and the deformation gradient (for cpGIMP) are inputs; a shape
// function may update the current half-widths. Weights must sum to one to round-off.
#include <vector>

#include "tsuchi/grid.hpp"
#include "tsuchi/types.hpp"

namespace tsuchi {

template <int Dim>
struct StencilTable {
  int width = 0;                 // W: nodes per direction
  int nodes_per_particle = 0;    // S = W^Dim
  std::vector<NodeId> node;      // S per particle
  std::vector<double> weight;    // S per particle
  std::vector<double> gradient;  // S * Dim per particle [1/m]

  void allocate(Index particles, int w) {
    width = w;
    nodes_per_particle = 1;
    for (int d = 0; d < Dim; ++d) nodes_per_particle *= w;
    node.assign(particles * nodes_per_particle, 0);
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
  double* half_width = nullptr;                  // Dim per particle (may be updated)
  StencilTable<Dim>* table = nullptr;
};

template <int Dim>
class ShapeFunction {
 public:
  virtual ~ShapeFunction() = default;
  // Nodes per direction that one particle touches (2 for linear, 3 for GIMP and B-splines).
  virtual int support_width() const = 0;
  // Fill the stencils of the batch. The first node of each particle's stencil is its lowest
  // corner; the stencil then runs over W nodes per direction in flat-index order. Returns the
  // index of the first particle whose stencil does not fit in the grid, or -1.
  virtual Index evaluate(const GridGeometry<Dim>& grid, const ShapeBatch<Dim>& batch) const = 0;
};

}  // namespace tsuchi

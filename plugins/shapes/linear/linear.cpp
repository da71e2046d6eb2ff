// `linear`: the standard MPM shape functions (bilinear in 2-D, trilinear in 3-D), a stencil of
// 2 nodes per direction. Their gradient jumps at cell faces (see the gimp plugin).
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
class LinearShape final : public ShapeFunction<Dim> {
 public:
  explicit LinearShape(const ParameterSet&) {}
  int support_width() const override { return 2; }

  Index evaluate(const GridGeometry<Dim>& grid, const ShapeBatch<Dim>& batch) const override {
    StencilTable<Dim>& table = *batch.table;
    const double inv_h = 1.0 / grid.cell_size;
    for (Index p = batch.begin; p < batch.end; ++p) {
      int cell[Dim];
      double n[Dim][2], dn[Dim][2];
      for (int d = 0; d < Dim; ++d) {
        const double xi = (batch.position[p * Dim + d] - grid.origin[d]) * inv_h;
        const double c = std::floor(xi);
        if (!(c >= 0.0 && c < grid.cells[d])) return p;  // also catches NaN
        cell[d] = static_cast<int>(c);
        const double f = xi - c;
        n[d][0] = 1.0 - f;
        n[d][1] = f;
        dn[d][0] = -inv_h;
        dn[d][1] = inv_h;
      }
      write_tensor_product_stencil<Dim, 2>(grid, cell, n, dn, table, p);
    }
    return -1;
  }
};

}  // namespace

TSUCHI_PLUGIN("linear", registry) {
  registry.add_shape<LinearShape>(
      "linear", "Linear (bi-/trilinear) shape functions: 2 nodes per direction", tsuchi::Schema{});
}

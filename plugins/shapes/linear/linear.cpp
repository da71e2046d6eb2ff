// `linear`: the standard MPM shape functions (bilinear in 2-D, trilinear in 3-D), a stencil of
// 2 nodes per direction. Their gradient jumps at cell faces (see the gimp plugin). On a graded
// grid each cell's hats are those of its own width.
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

  bool supports_graded_grid() const override { return true; }

  Index evaluate(const GridGeometry<Dim>& grid, const ShapeBatch<Dim>& batch) const override {
    StencilTable<Dim>& table = *batch.table;
    const double inv_h = 1.0 / grid.cell_size;
    for (Index p = batch.begin; p < batch.end; ++p) {
      int cell[Dim];
      double n[Dim][2], dn[Dim][2];
      for (int d = 0; d < Dim; ++d) {
        const double x = batch.position[p * Dim + d];
        double f, inv_width;
        if (grid.graded(d)) {  // within the cell that holds x, of its own width
          const int c = grid.cell_of(d, x);
          if (c < 0) return p;  // also NaN
          cell[d] = c;
          inv_width = 1.0 / grid.cell_width(d, c);
          f = (x - grid.coordinate[d][c]) * inv_width;
        } else {
          const double xi = (x - grid.origin[d]) * inv_h;
          const double c = std::floor(xi);
          if (!(c >= 0.0 && c < grid.cells[d])) return p;  // also catches NaN
          cell[d] = static_cast<int>(c);
          f = xi - c;
          inv_width = inv_h;
        }
        n[d][0] = 1.0 - f;
        n[d][1] = f;
        dn[d][0] = -inv_width;
        dn[d][1] = inv_width;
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

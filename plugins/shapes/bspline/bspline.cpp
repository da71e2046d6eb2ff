// `bspline`: quadratic B-spline shape functions (Steffen, Kirby & Berzins 2008), one per grid
// node, centred on it: with u = (x_p - x_i) / h,
//   N = 3/4 - u^2 for |u| <= 1/2;  N = (3/2 - |u|)^2 / 2 for 1/2 <= |u| <= 3/2;  0 beyond,
// tensor products in 2-D and 3-D; 3 nodes per direction.
// Next to the grid boundary the function of the missing node outside the grid (i = -1 or
// n + 1) is replaced by linear extrapolation from the two nearest nodes: N_0 += 2 N_-1,
// N_1 -= N_-1 (and mirrored at the far end). The modified functions keep the partition of
// unity and linear completeness, stay C1 and non-negative (in the half cell next to the
// boundary they become linear: N_0 = 1 - u, N_1 = u) and interpolate at the boundary.
#include <algorithm>
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
class QuadraticBSpline final : public ShapeFunction<Dim> {
 public:
  explicit QuadraticBSpline(const ParameterSet&) {}
  int support_width() const override { return 3; }

  Index evaluate(const GridGeometry<Dim>& grid, const ShapeBatch<Dim>& batch) const override {
    constexpr int W = 3;
    StencilTable<Dim>& table = *batch.table;
    const double inv_h = 1.0 / grid.cell_size;
    for (Index p = batch.begin; p < batch.end; ++p) {
      int base[Dim];
      double n[Dim][W], dn[Dim][W];
      for (int d = 0; d < Dim; ++d) {
        const double x = (batch.position[p * Dim + d] - grid.origin[d]) * inv_h;
        if (!(x >= 0.0 && x < grid.cells[d])) return p;  // also NaN
        int b = static_cast<int>(std::floor(x + 0.5)) - 1;
        const double f = x - b;  // in [0.5, 1.5): distances to the three nodes f, f-1, f-2
        n[d][0] = 0.5 * (1.5 - f) * (1.5 - f);
        n[d][1] = 0.75 - (f - 1.0) * (f - 1.0);
        n[d][2] = 0.5 * (f - 0.5) * (f - 0.5);
        dn[d][0] = -(1.5 - f) * inv_h;
        dn[d][1] = -2.0 * (f - 1.0) * inv_h;
        dn[d][2] = (f - 0.5) * inv_h;
        if (b < 0) {  // node -1 is outside: extrapolate it from nodes 0 and 1
          fold(n[d], 0, 1, 2);
          fold(dn[d], 0, 1, 2);
          shift_down(n[d]);
          shift_down(dn[d]);
          b = 0;
        } else if (b + 2 > grid.cells[d]) {  // node n + 1 is outside
          fold(n[d], 2, 1, 0);
          fold(dn[d], 2, 1, 0);
          shift_up(n[d]);
          shift_up(dn[d]);
          b = grid.cells[d] - 2;
        }
        base[d] = b;
      }
      write_tensor_product_stencil<Dim, W>(grid, base, n, dn, table, p);
    }
    return -1;
  }

 private:
  // The missing node `out`, next to `near` and then `far`: x_out = 2 x_near - x_far.
  static void fold(double* v, int out, int near, int far) {
    v[near] += 2.0 * v[out];
    v[far] -= v[out];
    v[out] = 0.0;
  }
  // Stencil [-1, 0, 1] -> [0, 1, 2] (entry 0 is zero) and [n-1, n, n+1] -> [n-2, n-1, n].
  static void shift_down(double* v) {
    v[0] = v[1];
    v[1] = v[2];
    v[2] = 0.0;
  }
  static void shift_up(double* v) {
    v[2] = v[1];
    v[1] = v[0];
    v[0] = 0.0;
  }
};

}  // namespace

TSUCHI_PLUGIN("bspline", registry) {
  registry.add_shape<QuadraticBSpline>(
      "bspline", "Quadratic B-spline shape functions: 3 nodes per direction", tsuchi::Schema{});
}

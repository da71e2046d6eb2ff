#include "tsuchi/node_set.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tsuchi {

void add_node_set_parameters(Schema& schema) {
  schema.string("face", "grid boundary face whose nodes are selected")
      .one_of({"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
      .optional();
  schema.real_list("box_min", "m", "lower corner of a box whose nodes are selected (with box_max)")
      .length(-1)
      .optional();
  schema.real_list("box_max", "m", "upper corner of the box").length(-1).optional();
}

NodeSelection read_node_selection(const ParameterSet& params, int dimension) {
  NodeSelection s;
  const bool face = params.has("face");
  const bool box = params.has("box_min") || params.has("box_max");
  if (face == box)
    throw InputError(params.block_location,
                     "select the nodes with either face (x_min, x_max, y_min, ...) or "
                     "box_min and box_max, not both and not neither");
  if (face) {
    const std::string& f = params.string("face");
    s.face_axis = f[0] - 'x';
    s.face_upper = f.substr(2) == "max";
    if (s.face_axis >= dimension) params.fail("face", "'" + f + "' does not exist in 2-D");
    s.description = "face " + f;
  } else {
    if (!params.has("box_min") || !params.has("box_max"))
      throw InputError(params.block_location, "a box needs both box_min and box_max");
    s.box_min = params.real_list("box_min");
    s.box_max = params.real_list("box_max");
    for (int d = 0; d < dimension; ++d)
      if (s.box_max[d] < s.box_min[d]) params.fail("box_max", "must not be below box_min");
    s.description = "box";
  }
  return s;
}

namespace {
// Per axis, the node indices of the face, or within the box (to 1e-9 cells), ascending: the
// set is their product. Only the face's or the box's index range (one node wider each way, each
// then tested) is visited: a face of a grid of 10^9 cells costs its own nodes, not the grid's.
template <int Dim>
std::array<std::vector<int>, Dim> node_indices(const GridGeometry<Dim>& grid,
                                               const NodeSelection& s) {
  std::array<std::vector<int>, Dim> along;
  const double tol = 1e-9 * grid.cell_size;
  for (int d = 0; d < Dim; ++d) {
    int lo = 0, hi = grid.nodes[d] - 1;
    if (s.face_axis == d) {
      lo = hi = s.face_upper ? grid.nodes[d] - 1 : 0;
    } else if (s.face_axis < 0) {
      // clamped to just outside the grid first: no overflow for any box
      const double below = grid.origin[d] - grid.cell_size, above = grid.upper(d) + grid.cell_size;
      const double a = std::isnan(s.box_min[d]) ? below : std::clamp(s.box_min[d], below, above);
      const double b = std::isnan(s.box_max[d]) ? above : std::clamp(s.box_max[d], below, above);
      lo = std::max(0, grid.node_at_or_above(d, a, 1e-9) - 1);
      hi = std::min(grid.nodes[d] - 1, grid.node_at_or_below(d, b, 1e-9) + 1);
    }
    for (int i = lo; i <= hi; ++i) {
      const double x = grid.node_coordinate(d, i);
      if (s.face_axis >= 0 || (x >= s.box_min[d] - tol && x <= s.box_max[d] + tol))
        along[d].push_back(i);
    }
  }
  return along;
}
}  // namespace

template <int Dim>
std::vector<NodeId> select_nodes(const GridGeometry<Dim>& grid, const NodeSelection& s) {
  const std::array<std::vector<int>, Dim> along = node_indices(grid, s);
  for (int d = 0; d < Dim; ++d)
    if (along[d].empty()) return {};
  std::vector<NodeId> nodes;
  nodes.reserve(static_cast<std::size_t>(count_nodes(grid, s)));
  std::array<std::size_t, Dim> k{};
  std::array<int, Dim> ijk;
  while (true) {  // axis 0 fastest: ascending node ids
    for (int d = 0; d < Dim; ++d) ijk[d] = along[d][k[d]];
    nodes.push_back(grid.flat(ijk));
    int d = 0;
    for (; d < Dim && ++k[d] == along[d].size(); ++d) k[d] = 0;
    if (d == Dim) break;
  }
  return nodes;
}

template <int Dim>
Index count_nodes(const GridGeometry<Dim>& grid, const NodeSelection& s) {
  const std::array<std::vector<int>, Dim> along = node_indices(grid, s);
  Index count = 1;
  for (int d = 0; d < Dim; ++d) count *= static_cast<Index>(along[d].size());
  return count;
}

template Index count_nodes(const GridGeometry<2>&, const NodeSelection&);
template Index count_nodes(const GridGeometry<3>&, const NodeSelection&);
template std::vector<NodeId> select_nodes(const GridGeometry<2>&, const NodeSelection&);
template std::vector<NodeId> select_nodes(const GridGeometry<3>&, const NodeSelection&);

}  // namespace tsuchi

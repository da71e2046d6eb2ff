#pragma once
// Node sets for grid conditions: a boundary face of the grid, or the nodes inside a box.
// Conditions declare the parameters with add_node_set_parameters() and resolve them with
// select_nodes() when they are initialised.
#include <string>
#include <vector>

#include "tsuchi/grid.hpp"
#include "tsuchi/schema.hpp"

namespace tsuchi {

struct NodeSelection {
  int face_axis = -1;       // 0, 1, 2 for a face, -1 for a box
  bool face_upper = false;  // x_max rather than x_min
  std::vector<double> box_min, box_max;
  std::string description;
};

// Adds `face` (x_min, x_max, y_min, y_max, z_min, z_max) and `box_min` / `box_max`.
void add_node_set_parameters(Schema& schema);
// Exactly one of face and box must be given; throws InputError at the parameter otherwise.
NodeSelection read_node_selection(const ParameterSet& params, int dimension);

template <int Dim>
std::vector<NodeId> select_nodes(const GridGeometry<Dim>& grid, const NodeSelection& selection);
// How many nodes select_nodes would give, without storing them.
template <int Dim>
Index count_nodes(const GridGeometry<Dim>& grid, const NodeSelection& selection);

}  // namespace tsuchi

#!/bin/bash
# Real readers on Tsuchi's output (docs/user-guide.md, "Output"): meshio (python3-meshio) and
# ParaView's default XDMF reader (pvpython under xvfb-run, Debian paraview) open fields.xdmf of
# a 2-D run with a rigid body, of a 3-D one with a rigid ball, of a 2-D shear box of rigid walls
# and of a 3-D block pressed by a wall: one vertex cell per particle, every array equal to the
# HDF5 datasets, principal stresses in ParaView equal to numpy's, bodies.xdmf (the rigid
# bodies' and walls' outlines) at every output time, its points those of the HDF5 files, and
# for the last two grid.xdmf (output.grid), the nodal arrays and the nodes as written.
# usage: test_readers.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
for tool in pvpython xvfb-run; do
  command -v $tool >/dev/null || { echo "FAIL: $tool is missing: bash share/tools/install-dependencies.sh --tests"; exit 1; }
done
# the rolling disk, its first 0.02 s
sed -e 's/^time: {duration: [0-9.e+-]*/time: {duration: 0.02/' \
  -e 's/^output: {field_interval: [0-9.e+-]*/output: {field_interval: 0.005/' \
  "$source/share/scenarios/verification/rigid_disk_rolling.yaml" >"$work/rolling.yaml"
"$build/bin/tsuchi" run "$work/rolling.yaml" --out "$work/rolling" --quiet
"$build/bin/tsuchi" run "$source/tests/scenarios/ball_on_block_3d.yaml" --out "$work/ball" --quiet
# the shear box of eight walls, 0.01 s of each stage
sed -e 's/duration: 0.3$/duration: 0.01/' -e 's/min_duration: 0.06/min_duration: 0/' \
  -e 's/duration: 0.5$/duration: 0.01/' \
  -e 's/^output: .*/output: {field_interval: 0.005, series_interval: 0.001, grid: true}/' \
  "$source/share/scenarios/examples/shear_box.yaml" >"$work/box.yaml"
"$build/bin/tsuchi" run "$work/box.yaml" --out "$work/box" --quiet
# the 3-D block pressed by a wall, with the background grid
sed -e 's/^output: {\(.*\)}/output: {\1, grid: true}/' \
  "$source/tests/scenarios/block_pressed_by_wall_3d.yaml" >"$work/press.yaml"
"$build/bin/tsuchi" run "$work/press.yaml" --out "$work/press" --quiet
for case in rolling ball box press; do
  /usr/bin/python3 "$source/tests/readers/check_meshio.py" "$work/$case"
  xvfb-run -a pvpython "$source/tests/readers/check_paraview.py" "$work/$case"
done

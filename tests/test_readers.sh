#!/bin/bash
# Real readers on Tsuchi's output (docs/user-guide.md, "Output"): meshio (python3-meshio) and
# ParaView's default XDMF reader (pvpython under xvfb-run, Debian paraview) open fields.xdmf of
# a 2-D run with a rigid body and of a 3-D one with a rigid ball: one vertex cell per particle,
# every array equal to the HDF5 datasets, principal stresses in ParaView equal to numpy's.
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
for case in rolling ball; do
  /usr/bin/python3 "$source/tests/readers/check_meshio.py" "$work/$case"
  xvfb-run -a pvpython "$source/tests/readers/check_paraview.py" "$work/$case"
done

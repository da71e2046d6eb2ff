#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job, writing HDF5 + XDMF
# fields, CSV series and PNG plots under results/. For now the main job is the colliding-disks
# verification case (Sulsky et al. 1995); the direct-shear study replaces it.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash share/tools/install-dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTSUCHI_WERROR=ON -DTSUCHI_BUILD_TESTS=ON
cmake --build build -j "$(nproc)"
out=results/colliding_disks
build/bin/tsuchi run share/scenarios/verification/colliding_disks.yaml --out "$out"
/usr/bin/python3 share/plots/plot_run.py "$out"
echo "main job done: open $out/fields.xdmf in ParaView; plots: $out/*.png; series: $out/series.csv"

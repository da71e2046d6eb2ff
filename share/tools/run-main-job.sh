#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job: the direct
# shear Model 30x20 of a Japanese research report's section on the MPM simulation of direct box
# shear (share/scenarios/direct_shear/model_30x20.yaml), writing HDF5 + XDMF fields, CSV series
# and reactions, and the report's figures as PNG under results/.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash share/tools/install-dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTSUCHI_WERROR=ON -DTSUCHI_BUILD_TESTS=ON
cmake --build build -j "$(nproc)"
out=results/direct_shear_30x20
scenario=share/scenarios/direct_shear/model_30x20.yaml
build/bin/tsuchi run "$scenario" --out "$out" --overwrite  # a rerun replaces the last
export PYTHONPATH="$PWD/share/python${PYTHONPATH:+:$PYTHONPATH}"  # the package tsuchi
/usr/bin/python3 share/plots/direct_shear.py model "$out" "$scenario"
/usr/bin/python3 share/plots/plot_run.py "$out"
echo "main job done: $out/shear_stress_time.png (the report's fig. 2.2.1-5), $out/shear_stress_displacement.png"
echo "(fig. 2.2.1-6), dilatancy.png, shear_band.png; data: reactions.csv, series.csv (units in their"
echo "-metadata.json), fields.xdmf (ParaView; in Python: PYTHONPATH=share/python, tsuchi.open(\"$out\"))"

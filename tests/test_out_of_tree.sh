#!/usr/bin/env bash
# Out-of-tree plugins, as share/examples/undrained_clay/README.md tells a third party: install
# this build of Tsuchi into a temporary prefix, build the example law against it with
# find_package(Tsuchi), and run its scenario with the installed app. Physics: a vertical cut
# in undrained clay stands below Taylor's critical height H_c = 3.83 s_u / (rho g) = 2.17 m
# and fails above it: in 1 s the 1.5 m cut's face moves < 2 cm, the 3 m cut's > 30 cm. Also:
# the installed element-test file of share/element_tests runs with the installed app.
# Usage: test_out_of_tree.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
# the element-test files and examples installed with it (<prefix>/share/tsuchi) run with the
# installed app and its installed plugins
shared="$work/prefix/share/tsuchi"
test -f "$shared/examples/modified_cam_clay/element_tests.yaml"
test -f "$shared/scenarios/verification/vibrating_bar.yaml"
OMP_NUM_THREADS=1 "$work/prefix/bin/tsuchi" element-test "$shared/element_tests/report_triaxial.yaml" \
  --out "$work/installed_triaxial" --no-plot > "$work/element_test.log" 2>&1
for sigma3 in 10 20 30; do test -s "$work/installed_triaxial/triaxial_${sigma3}kPa.csv"; done
example="$source/share/examples/undrained_clay"
cmake -S "$example" -B "$work/clay" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log"
cmake --build "$work/clay" > "$work/build.log"
test -f "$work/clay/libtsuchi_undrained_clay.so"
export TSUCHI_PLUGIN_PATH="$work/clay" OMP_NUM_THREADS=1
"$work/prefix/bin/tsuchi" plugins | grep "undrained_clay - Example out-of-tree law" > /dev/null
# `tsuchi new-law`, as the plugin guide starts: the template builds against the installed
# Tsuchi, its tests (the law test kit, a triaxial yield check) pass, its element tests run
"$work/prefix/bin/tsuchi" new-law my_soil "$work/my_soil" > "$work/new_law.log"
cmake -S "$work/my_soil" -B "$work/my_soil/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  > "$work/my_soil_configure.log"
cmake --build "$work/my_soil/build" > "$work/my_soil_build.log"
ctest --test-dir "$work/my_soil/build" --output-on-failure > "$work/my_soil_test.log"
(cd "$work/my_soil" && TSUCHI_PLUGIN_PATH=build "$work/prefix/bin/tsuchi" element-test \
  element_tests.yaml --out "$work/my_soil/results" --no-plot > /dev/null)
test -f "$work/my_soil/results/triaxial_100kPa.csv"
(cd "$work/my_soil" && TSUCHI_PLUGIN_PATH=build "$work/prefix/bin/tsuchi" run scenario.yaml \
  --out "$work/my_soil/cut" --quiet)
test -f "$work/my_soil/cut/series.csv"
# the law test kit on the third party's law, from its file
"$work/prefix/bin/tsuchi" law-check "$example/law_check.yaml" > "$work/law_check.log"
grep -q "every check passed" "$work/law_check.log"
# docs/plugin-guide.md's CMakeLists.txt, copied as written and configured with no build type
# (an empty one used to build a debug plugin that this release Tsuchi refused)
guide="$work/clay_guide_source"
rm -rf "$guide" && cp -r "$example" "$guide"
awk '/^3\. \*\*CMakeLists.txt\*\*/ {part = 1; next}
     part && /```cmake/ {code = 1; next}
     code && /```/ {exit}
     code {sub(/^   /, ""); print}' "$source/docs/plugin-guide.md" > "$guide/CMakeLists.txt"
grep -q "tsuchi_add_plugin(undrained_clay" "$guide/CMakeLists.txt"
cmake -S "$guide" -B "$work/clay_guide" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure_guide.log"
cmake --build "$work/clay_guide" > "$work/build_guide.log"
TSUCHI_PLUGIN_PATH="$work/clay_guide" "$work/prefix/bin/tsuchi" plugins \
  | grep "undrained_clay - Example out-of-tree law" > /dev/null
# the JSON Schema for editors carries the plugin's parameters: the example's scenario is valid
/usr/bin/python3 "$source/tests/schema/check_json_schema.py" "$work/prefix/bin/tsuchi" "$source" \
  "$example/slope.yaml"
"$work/prefix/bin/tsuchi" run "$example/slope.yaml" --out "$work/tall" --quiet
sed 's/max: \[3, 3\]/max: [3, 1.5]/' "$example/slope.yaml" > "$work/low.yaml"
"$work/prefix/bin/tsuchi" run "$work/low.yaml" --out "$work/low" --quiet
/usr/bin/python3 - "$work" <<'PY'
import glob, sys
import h5py
work = sys.argv[1]
def runout(run):
    last = sorted(glob.glob(f"{work}/{run}/fields_*.h5"))[-1]
    with h5py.File(last, "r") as h5:
        return float(h5["position"][:, 0].max() + h5["half_width"][:, 0].max())
tall, low = runout("tall"), runout("low")
print(f"out-of-tree undrained_clay: 3 m cut runs out to {tall:.2f} m, 1.5 m cut to {low:.3f} m (face at 3 m)")
assert tall > 3.3, "the 3 m cut (above Taylor's 2.17 m) should fail"
assert low < 3.02, "the 1.5 m cut (below Taylor's 2.17 m) should stand"
PY
echo "out-of-tree plugin: built against the installed Tsuchi and ran"

#!/bin/bash
# Restart under real kills (docs/user-guide.md, "Restart"): the study's direct-shear model (two
# stages), a rigid disk rolling down an incline, a block squeezed by a driven wall and a body
# removed as it leaves the grid, killed with SIGKILL at seeded random times (a fraction of the
# whole run's time each), stopped by SIGTERM, and killed in the middle of a checkpoint's write,
# are continued with --restart until they end; each ends with the same CSV bytes and field
# datasets as the run that never stopped.
# usage: test_restart_kill.sh BUILD_DIR SOURCE_DIR WORK_DIR [SEED]
set -u
build=$1 source=$2 work=$3 seed=${4:-$(date +%s)}
echo "seed $seed (again with: bash $0 $build $source $work $seed)"
RANDOM=$seed
tsuchi=$build/bin/tsuchi
compare=$build/bin/compare_outputs
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() {
  echo "FAIL: $*"
  exit 1
}

# scenario file NAME INTERVAL: a copy of it with checkpoints every INTERVAL seconds
with_checkpoints() {
  sed "s/^output: {/output: {checkpoint_interval: $3, /" "$source/share/scenarios/$1" >"$work/$2.yaml"
  grep -q checkpoint_interval "$work/$2.yaml" || fail "no flow-style output block in $1"
}

# continue NAME OUT KILLS MS: run (or restart) until it ends, killing it KILLS times after a
# random 10-90 % of MS milliseconds (the whole run's time)
continue_run() {
  local name=$1 out=$2 kills=$3 ms=$4 rc
  while true; do
    local args=("run" "$work/$name.yaml" "--out" "$out" "--quiet")
    if ls "$out"/checkpoint_*.h5 >/dev/null 2>&1; then args+=("--restart" "$out"); else args+=("--overwrite"); fi
    if [ "$kills" -gt 0 ]; then
      local delay
      delay=$(printf "%d.%03d" $((ms * (RANDOM % 80 + 10) / 100000)) $((ms * (RANDOM % 80 + 10) / 100 % 1000)))
      timeout -s KILL "$delay" "$tsuchi" "${args[@]}" >>"$work/$name.log" 2>&1
      rc=$?
      kills=$((kills - 1))
      echo "  $name: ${args[*]:4} killed after ${delay} s: rc $rc, checkpoints: $(ls "$out" | grep -c '^checkpoint_.*h5$')"
      [ $rc -eq 137 ] || [ $rc -eq 0 ] || fail "$name: rc $rc (see $work/$name.log)"
      [ $rc -eq 0 ] && return 0
    else
      "$tsuchi" "${args[@]}" >>"$work/$name.log" 2>&1 || fail "$name: the last piece failed (see $work/$name.log)"
      return 0
    fi
  done
}

check_same() {
  "$compare" "$1" "$2" || fail "$3: the output differs from the run that never stopped"
}

with_checkpoints direct_shear/model_30x10.yaml shear 0.02
with_checkpoints verification/rigid_disk_rolling.yaml rolling 0.01
with_checkpoints verification/wall_compression.yaml wall 0.005
# tests/scenarios/leaving_the_grid.yaml on a grid four times finer, cpGIMP, over 0.2 s
sed -e 's/cell_size: 0.02,/cell_size: 0.005,/' -e 's/particles_per_cell: 3/particles_per_cell: 2/' \
  -e 's/box_min: \[0.35, 0.06\]/box_min: [0.3575, 0.06]/' -e 's/duration: 0.1,/duration: 0.2,/' \
  -e 's/^shape_function: linear/shape_function: {type: gimp, variant: cpGIMP}/' \
  "$source/tests/scenarios/leaving_the_grid.yaml" >"$work/removal.yaml"
echo "output: {checkpoint_interval: 0.005, field_interval: 0.02, series_interval: 0}" >>"$work/removal.yaml"
declare -A whole_ms
for name in shear rolling wall removal; do
  start=$(date +%s%N)
  "$tsuchi" run "$work/$name.yaml" --out "$work/$name-whole" --quiet --overwrite >"$work/$name.log" 2>&1 ||
    fail "$name: the whole run failed"
  whole_ms[$name]=$((($(date +%s%N) - start) / 1000000))
  echo "$name: the whole run takes ${whole_ms[$name]} ms"
done
grep -q "removed" "$work/removal.log" || fail "removal: no particle was removed"

echo "SIGKILL at seeded random times"
for name in shear rolling wall removal; do
  continue_run $name "$work/$name-killed" 3 "${whole_ms[$name]}"
  check_same "$work/$name-whole" "$work/$name-killed" "$name, killed"
done

echo "SIGTERM: a checkpoint after the step under way, exit 4"
"$tsuchi" run "$work/shear.yaml" --out "$work/shear-term" --quiet >"$work/shear-term.log" 2>&1 &
pid=$!
sleep "$(printf "0.%03d" $((RANDOM % 500 + 100)))"
kill -TERM $pid
wait $pid
rc=$?
echo "  rc $rc: $(tail -1 "$work/shear-term.log")"
[ $rc -eq 4 ] || [ $rc -eq 0 ] || fail "SIGTERM: rc $rc"
if [ $rc -eq 4 ]; then
  grep -q "continue with: tsuchi run" "$work/shear-term.log" || fail "SIGTERM: no line saying how to continue"
  "$tsuchi" run "$work/shear.yaml" --restart "$work/shear-term" --quiet >>"$work/shear-term.log" 2>&1 ||
    fail "SIGTERM: the restart failed"
fi
check_same "$work/shear-whole" "$work/shear-term" "shear, SIGTERM"

echo "killed in the middle of writing its third checkpoint"
"$tsuchi" run "$work/shear.yaml" --out "$work/shear-cut" --quiet --test-exit-in-checkpoint 3 \
  >"$work/shear-cut.log" 2>&1
rc=$?
[ $rc -eq 9 ] || fail "the exit hook: rc $rc"
ls "$work/shear-cut"/checkpoint_*.h5.tmp >/dev/null 2>&1 || fail "no cut checkpoint (*.tmp) was left"
[ "$(ls "$work/shear-cut" | grep -c '^checkpoint_.*h5$')" -eq 2 ] || fail "not two complete checkpoints before the cut one"
"$tsuchi" run "$work/shear.yaml" --restart "$work/shear-cut" --quiet >>"$work/shear-cut.log" 2>&1 ||
  fail "the restart after a cut checkpoint failed"
check_same "$work/shear-whole" "$work/shear-cut" "shear, cut checkpoint"
echo "all restarts ended as the runs that never stopped"

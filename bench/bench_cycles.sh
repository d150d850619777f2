#!/usr/bin/env bash
# Fur against Blender's Cycles on the same strands, in the same run: the
# standard scene (bench/bench_scene.hpp: a 1024x1024 photo-like input, about
# 500,000 strands, 64 lights from the photo plus the test light, 16 samples a
# pixel) as one whole `fur render` process, and Cycles on the CPU rendering
# the very strands that `fur grow` writes for it (same HAIR file, same size and
# samples, 64 directional lights and the test light; bench/cycles/). Prints
# both wall times and their ratio; a benchmark, not a test.
#
# Usage: bench/bench_cycles.sh FUR [SIZE] [THREADS]
#   FUR: the built or installed fur; SIZE: the photo's edge (1024);
#   THREADS: for both renderers (all cores). Needs Blender (tools/setup --reference).
set -euo pipefail

fur=$(realpath "$1")
size=${2:-1024}
threads=${3:-$(nproc)}
here=$(cd "$(dirname "$0")" && pwd)
command -v blender >/dev/null || { echo "bench_cycles: blender is not installed (tools/setup --reference)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
blend() { blender -b --factory-startup --python-exit-code 1 --python "$@"; }

# The standard scene's settings (bench_scene.hpp's standard_settings).
settings=(--set lighting_model=0 --set hair_density=1.1e6 --set samples=16 --set light_count=64
          --set test_light=1 --set test_light_x=0.5 --set test_light_y=0.5 --set test_light_z=-1)

blend "$here/cycles/standard_photo.py" -- "$size" "$work/photo.exr" "$work/mask.png" >"$work/photo.log" 2>&1 ||
  { cat "$work/photo.log" >&2; exit 1; }
"$fur" grow "$work/photo.exr" --mask "$work/mask.png" "${settings[@]}" -o "$work/strands.hair" -q

# Runs a command and leaves its wall time in seconds in $elapsed.
timed() {
  local start status=0
  start=$(date +%s.%N)
  "$@" || status=$?
  elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  return "$status"
}

timed "$fur" render "$work/photo.exr" --mask "$work/mask.png" "${settings[@]}" \
  --threads "$threads" -o "$work/fur.png" -q
fur_s=$elapsed
timed blend "$here/cycles/render_hair.py" -- "$work/strands.hair" "$size" "$size" 16 "$threads" \
  "$work/cycles.png" >"$work/cycles.log" 2>&1 || { cat "$work/cycles.log" >&2; exit 1; }
cycles_s=$elapsed
cycles_render=$(grep -o 'Time: [0-9:.]*' "$work/cycles.log" | tail -1 | cut -d' ' -f2)

grep '^cycles:' "$work/cycles.log"
printf 'fur render (whole process)  %7.1f s\n' "$fur_s"
printf 'Cycles (whole process)      %7.1f s  (its render alone %s)\n' "$cycles_s" "$cycles_render"
awk -v c="$cycles_s" -v f="$fur_s" 'BEGIN { printf "Cycles / Fur                %7.1f x\n", c / f }'

#!/usr/bin/env bash
# The GIMP plug-in's own overhead on a 12-megapixel (4000x3000) image: the
# time it takes to read the layer and the selection from GIMP and to write
# the fur layer back, beside the core's time, as the plug-in reports them
# with FUR_TIMING=1. Few strands keep the core quick; "dense" fur touches most
# of the layer's tiles, which is what writing costs.
#
# Usage: bench/bench_plugin.sh PLUGIN [RUNS]   (PLUGIN: the built or installed plug-in binary)
# Or:    meson test -C build --benchmark plugin
# The GIMP is the one the plug-in is built for (gimp-console-2.10 or, for a
# plug-in linked to libgimp 3, gimp-console-3.0).
set -euo pipefail

plugin=$(realpath "$1")
runs=${2:-3}
budget=0.5  # seconds of overhead the plug-in may add to the core's time

profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
mkdir -p "$profile/plug-ins/fur" "$profile/home"
ln -s "$plugin" "$profile/plug-ins/fur/fur"
echo "(plug-in-path \"\${gimp_dir}/plug-ins:\${gimp_plug_in_dir}/plug-ins:$profile/plug-ins\")" \
  > "$profile/gimprc"
export HOME="$profile/home" XDG_CONFIG_HOME="$profile/config" XDG_CACHE_HOME="$profile/cache"
export LC_ALL=C.UTF-8 FUR_TIMING=1
unset DISPLAY

if ldd "$plugin" | grep -q 'libgimp-3\.0'; then
  gimp_major=3
else
  gimp_major=2
fi

# GIMP 3 takes its batch interpreter by name and the drawables as a vector.
gimp_batch() {
  if [ "$gimp_major" = 3 ]; then
    gimp-console-3.0 --gimprc "$profile/gimprc" -i -d -f --batch-interpreter=plug-in-script-fu-eval --quit \
      -b "$1" -b '(gimp-quit 1)' 2>&1
  else
    gimp-console-2.10 --gimprc "$profile/gimprc" -i -d -f -b "$1" -b '(gimp-quit 1)' 2>&1
  fi
}
if [ "$gimp_major" = 3 ]; then
  new_layer='(gimp-layer-new image "photo" 4000 3000 RGB-IMAGE 100 LAYER-MODE-NORMAL)'
  drawables='(vector layer)'
  u8=PRECISION-U8-NON-LINEAR
else
  new_layer='(gimp-layer-new image 4000 3000 RGB-IMAGE "photo" 100 LAYER-MODE-NORMAL)'
  drawables='layer'
  u8=PRECISION-U8-GAMMA
fi

# A radial gradient with an ellipse selected on 60% of it; PRECISION converts
# the 8-bit image first.
scene() {
  local precision=$1 settings=$2
  cat <<SCHEME
(let* ((image (car (gimp-image-new 4000 3000 RGB)))
       (layer (car $new_layer)))
  (gimp-image-insert-layer image layer 0 0)
  (gimp-context-set-foreground '(230 200 160))
  (gimp-context-set-background '(40 30 20))
  (gimp-drawable-edit-gradient-fill layer GRADIENT-RADIAL 0 FALSE 1 0 TRUE 2000 1500 3600 3000)
  (if (not (= (car (gimp-image-get-precision image)) $precision))
      (gimp-image-convert-precision image $precision))
  (gimp-image-select-ellipse image CHANNEL-OP-REPLACE 500 300 3000 2400)
  (plug-in-fur RUN-NONINTERACTIVE image $drawables "" "$settings" -1 -1 -1 -1 FALSE)
  (gimp-image-delete image))
SCHEME
}

gimp_batch '(gimp-message "first start")' > /dev/null  # GIMP registers its plug-ins once

echo "GIMP $gimp_major"
printf "%-24s %8s %8s %8s %10s\n" "case" "read" "core" "write" "overhead"
worst_best=0
for case in "8-bit sparse|$u8|hair_density=100" \
            "8-bit dense|$u8|hair_density=20000" \
            "float sparse|PRECISION-FLOAT-LINEAR|hair_density=100"; do
  IFS='|' read -r name precision density <<<"$case"
  best=""
  for ((run = 1; run <= runs; ++run)); do
    log=$(gimp_batch "$(scene "$precision" "$density; samples=1; light_count=1; shadowmap_resolution=256")") || true
    phase() { sed -n "s/^fur-timing: $1 \([0-9.]*\) s$/\1/p" <<<"$log"; }
    read_s=$(phase read) core_s=$(phase core) write_s=$(phase write)
    if [ -z "$read_s" ] || [ -z "$write_s" ]; then
      echo "bench_plugin: the plug-in did not run:" >&2
      echo "$log" >&2
      exit 1
    fi
    overhead=$(awk -v r="$read_s" -v w="$write_s" 'BEGIN { printf "%.3f", r + w }')
    printf "%-24s %8s %8s %8s %10s\n" "$name (run $run)" "$read_s" "$core_s" "$write_s" "$overhead"
    best=$(awk -v a="$overhead" -v b="${best:-$overhead}" 'BEGIN { print (a < b ? a : b) }')
  done
  worst_best=$(awk -v a="$best" -v b="$worst_best" 'BEGIN { print (a > b ? a : b) }')
done
verdict=$(awk -v o="$worst_best" -v b="$budget" 'BEGIN { print (o <= b ? "within" : "over") }')
echo "plug-in overhead (best run of the worst case): $worst_best s, $verdict the budget of $budget s"

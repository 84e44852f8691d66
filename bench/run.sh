#!/usr/bin/env bash
# bench/run.sh BUILD: issue 4's benchmark, valgus against Mesa's llvmpipe.
#
# For every scene in bench/scenes and for 2 and 1 threads it runs `valgus
# render` and bench/gl_reference alternately, BENCH_ROUNDS times each, and
# takes the median of the per-run median frame times. The first round of each
# also writes both images, compared by bench/compare_png (PSNR, pixels off by
# more than 2/255). Then the scaling runs (2 threads): ms/frame against
# triangle count and against resolution, plotted with gnuplot into docs/.
# Writes bench/results.md; conventions in docs/performance.md.
#
# Environment: BENCH_REPEAT (timed frames per run, default 10), BENCH_ROUNDS
# (default 3), BENCH_SCALING=0 skips the scaling runs.
# Exit status 1 when a program failed or an agreement is below 40 dB.
set -euo pipefail
source "$(dirname "$0")/bench_lib.sh"
bench_start run.sh "$@"
MAKE_MESHES=$BUILD/bench/make_meshes
PROBE=$BUILD/bench/speed_probe
REPEAT=${BENCH_REPEAT:-10}
ROUNDS=${BENCH_ROUNDS:-3}
SCALING=${BENCH_SCALING:-1}
MESHES=$BUILD/bench-meshes  # generated, never committed
OUT=$BUILD/bench-out        # images and logs of this run
SCENES=(bunny-phong dense-gouraud overdraw-phong tiny-triangles many-objects sphere-grid damaged-helmet
        big-sphere-gouraud big-sphere-phong)
TRIANGLE_STEPS=(10000 30000 100000 300000 1000000 2000000 4000000)
RESOLUTIONS=(640x480 1280x720 1920x1080 2560x1440 3840x2160)
require_tools "$GL_REFERENCE" "$COMPARE" "$MAKE_MESHES" "$PROBE"
mkdir -p "$MESHES" "$OUT"
failures=0

# --- meshes ------------------------------------------------------------------
# Written once per build folder (the generator renames complete files into
# place, so an existing file is a whole one).
mesh() {  # mesh FILE GENERATOR-ARGS...
  local file=$MESHES/$1; shift
  [[ -f $file ]] || "$MAKE_MESHES" "$@" "$file" > /dev/null
}
mesh quad.ply quad
mesh grid-2000000.ply grid 2000000
mesh sphere-131072.ply sphere 131072
for n in 196 484 784 "${TRIANGLE_STEPS[@]}"; do mesh "torus-$n.ply" torus "$n"; done
# The committed scenes name their generated meshes generated/...: point that
# at this build's meshes.
ln -sfn "$MESHES" "$ROOT/bench/scenes/generated"

# --- helpers -----------------------------------------------------------------

# run_one WHO THREADS SCENE IMAGE [--width W --height H]: one run, prints its
# stats line (empty on failure; stderr kept in $OUT/*.log).
run_one() {
  local who=$1 threads=$2 scene=$3 image=$4; shift 4
  local log=$OUT/$(basename "$scene" .json)-$who-t$threads.log output=()
  # valgus always writes its image (after the timed frames): without IMAGE
  # into a scratch file here, not as SCENE.png in the current folder.
  [[ $who == valgus && -z $image ]] && image=$OUT/scratch-valgus.png
  [[ -n $image ]] && output=(-o "$image")
  local line
  if [[ $who == valgus ]]; then
    line=$("$VALGUS" render "$scene" "${output[@]}" --repeat "$REPEAT" --stats-json --threads "$threads" "$@" 2>> "$log") || line=""
  else
    line=$(LP_NUM_THREADS=$threads "$GL_REFERENCE" "$scene" "${output[@]}" --repeat "$REPEAT" --stats-json "$@" 2>> "$log") || line=""
  fi
  line=$(grep '^{' <<< "$line" | tail -n 1 || true)
  [[ -n $line ]] || echo "run.sh: $who failed on $(basename "$scene") with $threads threads (see $log)" >&2
  echo "$line"
}

# measure THREADS SCENE TAG [size args]: alternates valgus and llvmpipe for
# ROUNDS rounds; sets v_ms l_ms v_cpu v_rss l_rss triangles mesh_mb texture_mb renderer
# psnr off (v_cpu: valgus's CPU time per frame, all threads, user + system)
# and probe_ms, the machine speed probe's median over the rounds (run before
# each valgus run; all_probes collects every probe of the run).
all_probes=""
measure() {
  local threads=$1 scene=$2 tag=$3; shift 3
  local v_list="" l_list="" v_cpu_list="" v_rss_list="" l_rss_list="" v_image="" l_image="" round line probe_list=""
  rm -f "$OUT/$tag"-*.png
  triangles="" mesh_mb="" texture_mb="" v_failed=0 l_failed=0
  for ((round = 1; round <= ROUNDS; ++round)); do
    [[ $round == 1 ]] && v_image=$OUT/$tag-valgus.png l_image=$OUT/$tag-llvmpipe.png || v_image="" l_image=""
    probe_list+=" $(json_field "$("$PROBE")" memory_ms)"
    line=$(run_one valgus "$threads" "$scene" "$v_image" "$@")
    [[ -n $line ]] || v_failed=1
    v_list+=" $(json_field "$line" median_ms)"
    v_cpu_list+=" $(json_field "$line" cpu_ms)"
    v_rss_list+=" $(json_field "$line" peak_rss_mb)"
    line=$(run_one llvmpipe "$threads" "$scene" "$l_image" "$@")
    [[ -n $line ]] || l_failed=1
    l_list+=" $(json_field "$line" median_ms)"
    l_rss_list+=" $(json_field "$line" peak_rss_mb)"
    [[ -n $line ]] && triangles=$(json_field "$line" triangles) mesh_mb=$(json_field "$line" mesh_mb) \
      texture_mb=$(json_field "$line" texture_mb) renderer=$(json_field "$line" renderer)
  done
  v_ms=$(median <<< "$v_list") l_ms=$(median <<< "$l_list") v_cpu=$(median <<< "$v_cpu_list")
  v_rss=$(median <<< "$v_rss_list") l_rss=$(median <<< "$l_rss_list")
  probe_ms=$(median <<< "$probe_list") all_probes+=" $probe_list"
  psnr="" off=""
  if [[ -f $OUT/$tag-valgus.png && -f $OUT/$tag-llvmpipe.png ]]; then
    line=$("$COMPARE" "$OUT/$tag-valgus.png" "$OUT/$tag-llvmpipe.png" --diff "$OUT/$tag-diff.png") || line=""
    psnr=$(json_field "$line" psnr_db) off=$(json_field "$line" off_percent)
  fi
  if ((v_failed || l_failed)); then failures=1; fi
  if [[ -n $psnr && $psnr != inf ]] && awk -v p="$psnr" 'BEGIN { exit !(p < 40) }'; then
    echo "run.sh: $tag: images disagree, PSNR $psnr dB < 40 (see $OUT/$tag-diff.png)" >&2
    failures=1
  fi
}

# Memory budget of issue 4: 1.5 x (mesh data + textures + framebuffers), the
# textures as valgus holds them (float texels of every mip level), the
# framebuffers as a float RGB colour image and a float depth buffer, 16 bytes
# per pixel.
budget() {  # budget MESH_MB WIDTH HEIGHT [TEXTURE_MB]
  [[ -n $1 ]] && awk -v m="$1" -v w="$2" -v h="$3" -v t="${4:-0}" \
    'BEGIN { printf "%.0f", 1.5 * (m + t + w * h * 16 / 1048576) }' || printf "n/a"
}

# --- the scene table -----------------------------------------------------------
cpu=$(grep -m 1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
date=$(date -u '+%Y-%m-%d %H:%M UTC')
commit=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
renderer=""
declare -A valgus_ms llvmpipe_ms valgus_cpu  # by "scene threads", for the thread-scaling table
table="| scene | threads | triangles | valgus ms | llvmpipe ms | ratio | PSNR dB | % off > 2/255 | valgus RSS MB | llvmpipe RSS MB | RSS budget MB | probe ms |
|---|---|---|---|---|---|---|---|---|---|---|---|"
for scene in "${SCENES[@]}"; do
  for threads in 2 1; do
    echo "run.sh: $scene, $threads thread(s)" >&2
    measure "$threads" "$ROOT/bench/scenes/$scene.json" "$scene-t$threads"
    valgus_ms["$scene $threads"]=$v_ms llvmpipe_ms["$scene $threads"]=$l_ms valgus_cpu["$scene $threads"]=$v_cpu
    row="| $scene | $threads | ${triangles:-n/a} | $(fmt "$v_ms" 2) | $(fmt "$l_ms" 2) | $(ratio "$l_ms" "$v_ms") |"
    row+=" $(db "$psnr") | $(fmt "$off" 4) | $(fmt "$v_rss") | $(fmt "$l_rss") | $(budget "$mesh_mb" 1920 1080 "$texture_mb") |"
    row+=" $(fmt "$probe_ms") |"
    table+=$'\n'"$row"
    echo "$row"
  done
done

# 4x multisampling on both sides (issue 11): valgus --msaa 4 against llvmpipe
# drawing into 4-sample targets resolved by a blit, both timed with the resolve.
msaa_table="| scene | threads | valgus 4x ms | llvmpipe 4x ms | ratio | PSNR dB | % off > 2/255 | valgus RSS MB | llvmpipe RSS MB | probe ms |
|---|---|---|---|---|---|---|---|---|---|"
for scene in "${SCENES[@]}"; do
  for threads in 2 1; do
    echo "run.sh: $scene, 4x MSAA, $threads thread(s)" >&2
    measure "$threads" "$ROOT/bench/scenes/$scene.json" "$scene-msaa4-t$threads" --msaa 4
    row="| $scene | $threads | $(fmt "$v_ms" 2) | $(fmt "$l_ms" 2) | $(ratio "$l_ms" "$v_ms") |"
    row+=" $(db "$psnr") | $(fmt "$off" 4) | $(fmt "$v_rss") | $(fmt "$l_rss") | $(fmt "$probe_ms") |"
    msaa_table+=$'\n'"$row"
    echo "$row"
  done
done

# Speed-up from 1 to 2 threads (issue 4 asks >= 1.8 on the fill-bound scenes),
# and valgus's CPU time per frame summed over its threads: the same work
# costs the same CPU time with 1 and 2 threads (docs/performance.md), so a
# 1-thread CPU time well above the 2-thread one means the core ran slower,
# and a 1-thread wall time above its CPU time means valgus waited.
threads_table="| scene | valgus 1 → 2 threads | llvmpipe 1 → 2 threads | valgus CPU ms/frame, 1 thread | valgus CPU ms/frame, 2 threads |
|---|---|---|---|---|"
for scene in "${SCENES[@]}"; do
  threads_table+=$'\n'"| $scene | $(ratio "${valgus_ms["$scene 1"]}" "${valgus_ms["$scene 2"]}") | $(ratio "${llvmpipe_ms["$scene 1"]}" "${llvmpipe_ms["$scene 2"]}") |"
  threads_table+=" $(fmt "${valgus_cpu["$scene 1"]}" 2) | $(fmt "${valgus_cpu["$scene 2"]}" 2) |"
done

# --- scaling ---------------------------------------------------------------------
scaling_tables=""
if [[ $SCALING != 0 ]]; then
  tri_data=$OUT/scaling-triangles.dat res_data=$OUT/scaling-resolution.dat
  echo "# triangles valgus_ms llvmpipe_ms valgus_rss_mb llvmpipe_rss_mb" > "$tri_data"
  echo "# pixels label valgus_ms llvmpipe_ms valgus_rss_mb llvmpipe_rss_mb" > "$res_data"
  tri_table="| triangles | valgus ms | llvmpipe ms | ratio | valgus RSS MB | llvmpipe RSS MB | RSS budget MB |
|---|---|---|---|---|---|---|"
  for n in "${TRIANGLE_STEPS[@]}"; do
    # dense-gouraud with another tessellation of the same torus, beside its mesh.
    scene=$MESHES/scale-torus-$n.json
    sed "s|generated/torus-1000000.ply|torus-$n.ply|" "$ROOT/bench/scenes/dense-gouraud.json" > "$scene"
    echo "run.sh: scaling, torus with $n triangles" >&2
    measure 2 "$scene" "scale-torus-$n"
    echo "${triangles:-$n} ${v_ms:-NaN} ${l_ms:-NaN} ${v_rss:-NaN} ${l_rss:-NaN}" >> "$tri_data"
    tri_table+=$'\n'"| ${triangles:-n/a} | $(fmt "$v_ms" 2) | $(fmt "$l_ms" 2) | $(ratio "$l_ms" "$v_ms") | $(fmt "$v_rss") | $(fmt "$l_rss") | $(budget "$mesh_mb" 1920 1080) |"
  done
  res_table="| resolution | valgus ms | llvmpipe ms | ratio | valgus RSS MB | llvmpipe RSS MB | RSS budget MB |
|---|---|---|---|---|---|---|"
  for size in "${RESOLUTIONS[@]}"; do
    w=${size%x*} h=${size#*x}
    echo "run.sh: scaling, bunny-phong at $size" >&2
    measure 2 "$ROOT/bench/scenes/bunny-phong.json" "scale-bunny-$size" --width "$w" --height "$h"
    echo "$((w * h)) $size ${v_ms:-NaN} ${l_ms:-NaN} ${v_rss:-NaN} ${l_rss:-NaN}" >> "$res_data"
    res_table+=$'\n'"| $size | $(fmt "$v_ms" 2) | $(fmt "$l_ms" 2) | $(ratio "$l_ms" "$v_ms") | $(fmt "$v_rss") | $(fmt "$l_rss") | $(budget "$mesh_mb" "$w" "$h") |"
  done
  # Plots: rendered to a temporary file, then renamed into docs/.
  plot() {  # plot OUTPUT GNUPLOT-COMMANDS
    gnuplot -e "set terminal pngcairo size 1000,600 noenhanced; set output '$1.tmp'; $2" && mv "$1.tmp" "$1"
  }
  # Frame times (solid, left axis) and peak RSS (dashed, right axis), log-log.
  common="set grid; set key top left; set logscale xy; set logscale y2; set ytics nomirror; set y2tics;
    set ylabel 'ms per frame (median)'; set y2label 'peak RSS (MiB)';"
  plot "$ROOT/docs/perf-triangles.png" "$common set title 'dense-gouraud, 1920x1080, 2 threads';
    set xlabel 'triangles'; set format x '%.0s%c';
    plot '$tri_data' using 1:2 with linespoints lc 1 title 'valgus ms', '' using 1:3 with linespoints lc 2 title 'llvmpipe ms',
      '' using 1:4 axes x1y2 with linespoints lc 1 dt 2 title 'valgus RSS', '' using 1:5 axes x1y2 with linespoints lc 2 dt 2 title 'llvmpipe RSS'"
  plot "$ROOT/docs/perf-resolution.png" "$common set title 'bunny-phong, 2 threads'; set xlabel 'resolution';
    plot '$res_data' using 1:3:xtic(2) with linespoints lc 1 title 'valgus ms', '' using 1:4 with linespoints lc 2 title 'llvmpipe ms',
      '' using 1:5 axes x1y2 with linespoints lc 1 dt 2 title 'valgus RSS', '' using 1:6 axes x1y2 with linespoints lc 2 dt 2 title 'llvmpipe RSS'"
  scaling_tables="
## Scaling (2 threads)

ms per frame against triangle count (\`dense-gouraud\` with the torus tessellated
more or less finely) and against resolution (\`bunny-phong\` with \`--width/--height\`);
plots: [docs/perf-triangles.png](../docs/perf-triangles.png),
[docs/perf-resolution.png](../docs/perf-resolution.png).

$tri_table

$res_table
"
fi

# The probe over the whole run, and a warning when the core ran slowed for
# more than a tenth of it (probes 20 % or more over the fastest).
probe_note() {
  tr ' ' '\n' <<< "$all_probes" | { grep -v '^$' || true; } | sort -g | awk '{ v[NR] = $1 } END {
    if (NR == 0) exit
    slow = 0; for (i = 1; i <= NR; ++i) if (v[i] >= 1.2 * v[1]) ++slow
    printf "Over the run: fastest %.1f, median %.1f, slowest %.1f ms; %d of %d probes 20 %% or more over the fastest.", v[1], v[int((NR + 1) / 2)], v[NR], slow, NR
    if (slow * 10 > NR) printf "\n- **The core ran slowed (another guest on it, most likely) in %d of %d rounds: the cells with a high probe ms understate valgus, whose kernels slow down more than llvmpipe in such phases.**", slow, NR
  }'
}

# --- bench/results.md --------------------------------------------------------------
results=$ROOT/bench/results.md
cat > "$results.tmp" <<EOF
# Benchmark results: valgus against llvmpipe

Written by \`bench/run.sh\` (\`make bench\`); how to read it: docs/performance.md.

- Date: $date; commit $commit
- CPU: $cpu, $(nproc) logical cores; load average before the run: $load_before, at the end: $(cut -d' ' -f1-3 /proc/loadavg)
$(busy_note)
- Reference: ${renderer:-llvmpipe (no run succeeded)}, $(gl_version=$(dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null) && echo "Mesa $gl_version" || echo "Mesa version unknown")
- Each cell: median over $ROUNDS alternating runs of each program's median of $REPEAT timed frames.
  ratio = llvmpipe ms / valgus ms (how many times faster valgus is; the goal is >= 2).
  PSNR over the 8-bit sRGB images (goal >= 40 dB); % off = pixels with a channel more than 2 codes apart.
- probe ms: \`bench/speed_probe\`'s memory loop before each valgus run, median over the cell's rounds
  (lower is faster; docs/performance.md, "Machine speed probe"). $(probe_note)

## Scenes at 1920x1080

$table

## 4x MSAA at 1920x1080

valgus \`--msaa 4\` against llvmpipe's 4-sample targets (the same standard positions), each
frame timed with its resolve (goal: ratio >= 2, PSNR >= 40 dB).

$msaa_table

Speed-up from 1 to 2 threads (ms with 1 thread / ms with 2), and valgus's CPU time per frame
(user + system, all its threads; median over the rounds):

$threads_table
$scaling_tables
EOF
mv "$results.tmp" "$results"
cat "$results"
exit "$failures"

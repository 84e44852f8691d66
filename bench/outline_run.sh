#!/usr/bin/env bash
# bench/outline_run.sh BUILD: issue 13's outline cost. bench/scenes/bunny-phong
# at 1920x1080 with 2 threads rendered without outlines, with mesh outlines
# (silhouettes, creases, boundaries from the edge list, 2 px) and with
# screen-space outlines (2 px), the three alternating OUTLINE_ROUNDS times
# (default 3); each cell is the median of the runs' median frame of
# OUTLINE_REPEAT (default 10) frames. The outline cost is (with - without) /
# with, the share of the outlined frame the outlines take; issue 13 asks at
# most 30 %. Writes bench/outline-results.md.
set -euo pipefail

[[ $# -eq 1 && -d "$1" ]] || { echo "usage: bench/outline_run.sh BUILD_FOLDER" >&2; exit 2; }
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "$1" && pwd)
VALGUS=$BUILD/valgus
ROUNDS=${OUTLINE_ROUNDS:-3}
REPEAT=${OUTLINE_REPEAT:-10}
SCENE=$ROOT/bench/scenes/bunny-phong.json
OUT=$BUILD/outline-bench-out  # the images of the last round, to look at
mkdir -p "$OUT"
[[ -x $VALGUS ]] || { echo "outline_run.sh: $VALGUS is missing: build first" >&2; exit 1; }
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

json_field() {
  local line=$1 key=$2
  if [[ $line =~ \"$key\":([^,\}]*) ]]; then echo "${BASH_REMATCH[1]}"; fi
}
median() { tr ' ' '\n' | { grep -v '^$' || true; } | sort -g | awk '{v[NR] = $1} END {
  if (NR == 0) print ""; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

NAMES=(none mesh screen)
declare -A OPTIONS=([none]="" [mesh]="--outline-width 2" [screen]="--outline-width 2 --outline-method screen")
declare -A LABELS=([none]="no outlines" [mesh]="mesh outlines (edge list), 2 px" [screen]="screen-space outlines, 2 px")
declare -A runs
failures=0
for ((round = 1; round <= ROUNDS; ++round)); do
  for name in "${NAMES[@]}"; do
    echo "outline_run.sh: round $round, $name" >&2
    # shellcheck disable=SC2086 # the options are words
    line=$("$VALGUS" render "$SCENE" -o "$OUT/$name.png" --repeat "$REPEAT" --stats-json --threads 2 \
             ${OPTIONS[$name]} 2> /dev/null | grep '^{' | tail -n 1) || line=""
    [[ -n $line ]] || { echo "outline_run.sh: $name failed" >&2; failures=1; }
    runs[$name]+=" $(json_field "$line" median_ms)"
  done
done

none=$(median <<< "${runs[none]}")
table="| bunny-phong 1920x1080, 2 threads | ms per frame | outline cost (share of the frame) | goal |
|---|---|---|---|"
for name in "${NAMES[@]}"; do
  ms=$(median <<< "${runs[$name]}")
  cost="" goal=""
  if [[ $name != none && -n $ms && -n $none ]]; then
    cost=$(awk -v a="$ms" -v b="$none" 'BEGIN { printf "%.1f %%", 100 * (a - b) / a }')
    goal=$(awk -v a="$ms" -v b="$none" 'BEGIN { print (100 * (a - b) / a <= 30) ? "met (<= 30 %)" : "**missed** (> 30 %)" }')
  fi
  [[ -n $ms ]] && ms=$(printf "%.2f" "$ms")
  table+=$'\n'"| ${LABELS[$name]} | ${ms:-n/a} | ${cost:--} | ${goal:--} |"
done

results=$ROOT/bench/outline-results.md
cat > "$results.tmp" <<EOT
# Outline cost (issue 13)

Written by \`bench/outline_run.sh\` (\`make bench\`).

- Date: $(date -u '+%Y-%m-%d %H:%M UTC'); commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
- CPU: $(grep -m 1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(nproc) logical cores; load average before: $load_before, after: $(cut -d' ' -f1-3 /proc/loadavg)
- Each cell: median over $ROUNDS alternating runs of each run's median of $REPEAT frames (8-bit PNG output).

$table
EOT
mv "$results.tmp" "$results"
cat "$results"
exit "$failures"

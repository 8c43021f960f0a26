#!/usr/bin/env bash
# SLAM accuracy and speed on the real Kümmerle et al. (2009) datasets, when they are present
# (../shared/datasets/kuemmerle2009/ beside the project, or $MBOT_DATASETS): our graph SLAM with
# the default configuration (no parameter file: the sensor-dependent values come from the
# laser) for each seed, the older tuned file (config/slam_kuemmerle2009.yaml) for seed 1, and
# the BotLab report's design (one growing map, no refinement, no graph) in the same run, against
# the published gmapping and graph-mapping errors. Prints one table; never fails on the numbers.
# Usage: bench/slam_datasets.sh [seeds, default "1 2 3"]
set -eo pipefail
here=$(cd "$(dirname "$0")" && pwd)
pkg=$(cd "$here/.." && pwd)
data=${MBOT_DATASETS:-$(cd "$pkg/../../.." && pwd)/shared/datasets}/kuemmerle2009
if [ ! -f "$data/intel.orig.bag" ]; then
  echo "slam_datasets: $data/intel.orig.bag not found: skipped (set MBOT_DATASETS to the datasets folder)"
  exit 0
fi
find_bin() { catkin_find --without-underlays mbot_localization "$1" 2>/dev/null | head -n1; }
slam=$(find_bin slam_offline)
eval_rel=$(find_bin eval_relations)
if [ -z "$slam" ] || [ -z "$eval_rel" ]; then
  echo "slam_offline / eval_relations not found: build the workspace and source devel/setup.bash" >&2
  exit 1
fi
seeds=${1:-1 2 3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A published=([intel]="0.070 / 0.031" [aces]="0.060 / 0.044")
rows=()
run() {  # dataset label seed base-params-file|"" extra-args...
  local ds=$1 label=$2 seed=$3 base=$4
  shift 4
  printf 'seed: %s\n' "$seed" | cat ${base:+"$base"} - > "$tmp/p.yaml"
  local out
  out=$("$slam" --bag "$data/$ds.orig.bag" --out-poses "$tmp/p.txt" --params "$tmp/p.yaml" "$@" 2>/dev/null)
  local rel
  rel=$("$eval_rel" --poses "$tmp/p.txt" --relations "$data/$ds.relations" 2>/dev/null | grep translational)
  local speed loops p99
  speed=$(grep -o '[0-9.]*x real time' <<<"$out" | head -n1)
  p99=$(grep -o '99th percentile [0-9.]* ms' <<<"$out" | grep -o '[0-9.]* ms' || true)
  loops=$(grep -o 'loop closures [0-9]* accepted' <<<"$out" | grep -o '[0-9]*' || true)
  rows+=("| $ds | $label | $seed | $(sed -E 's/translational: ([0-9.]+) \+- ([0-9.]+) m.*/\1 +- \2/' <<<"$rel") | $(sed -E 's/.*rotational: ([0-9.]+) \+- ([0-9.]+) deg.*/\1 +- \2/' <<<"$rel") | ${speed:-?} | ${p99:-?} | ${loops:-0} | ${published[$ds]} |")
  echo "  $ds $label seed $seed: $rel, $speed" >&2
}
for ds in intel aces; do
  for s in $seeds; do run "$ds" "graph SLAM, defaults" "$s" ""; done
  run "$ds" "graph SLAM, slam_kuemmerle2009.yaml" 1 "$pkg/config/slam_kuemmerle2009.yaml"
  run "$ds" "report design" 1 "" --report-design
done
echo
echo "SLAM on the Kümmerle datasets ($(date +%F), $(nproc) cores; translational / rotational relation error, mean +- std)"
echo
echo "| dataset | ours | seed | translational m | rotational deg | speed | 99th pct scan | loop closures | published gmapping / graph m |"
echo "|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"

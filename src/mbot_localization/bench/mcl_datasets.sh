#!/usr/bin/env bash
# MCL on the real Kümmerle et al. (2009) datasets, when they are present (../shared/datasets/
# kuemmerle2009/ beside the project, or $MBOT_DATASETS). For each building: slam_offline builds
# the map and the optimised trajectory (the reference: same map frame) with the defaults; then
# mcl_offline with the defaults (1000 particles; global starts with global_particles)
#   - tracks from the known start over the whole log, and again with a kidnapping at 300 s;
#   - starts global localization at 20 random times (seeded), 60 s each: ours (seeded by the
#     branch-and-bound scan match) and the report's start (uniform particles, global_seed false)
#     in the same run.
# Prints one table; never fails on the numbers. Usage: bench/mcl_datasets.sh [starts, default 20]
set -eo pipefail
here=$(cd "$(dirname "$0")" && pwd)
pkg=$(cd "$here/.." && pwd)
data=${MBOT_DATASETS:-$(cd "$pkg/../../.." && pwd)/shared/datasets}/kuemmerle2009
if [ ! -f "$data/intel.orig.bag" ]; then
  echo "mcl_datasets: $data/intel.orig.bag not found: skipped (set MBOT_DATASETS to the datasets folder)"
  exit 0
fi
find_bin() { catkin_find --without-underlays mbot_localization "$1" 2>/dev/null | head -n1; }
slam=$(find_bin slam_offline)
mcl=$(find_bin mcl_offline)
if [ -z "$slam" ] || [ -z "$mcl" ]; then
  echo "slam_offline / mcl_offline not found: build the workspace and source devel/setup.bash" >&2
  exit 1
fi
starts=${1:-20}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'global_seed: false\n' > "$tmp/report_start.yaml"
json() { grep '^{"localized_after"' || echo '{}'; }
rows=()
for ds in intel aces; do
  bag="$data/$ds.orig.bag"
  echo "$ds: slam_offline (map and reference trajectory)" >&2
  "$slam" --bag "$bag" --out-poses "$tmp/$ds.ref.txt" --out-map "$tmp/$ds.map.yaml" >/dev/null 2>&1
  read -r t0 x0 y0 a0 < <(head -n1 "$tmp/$ds.ref.txt")
  span=$(tail -n1 "$tmp/$ds.ref.txt" | awk -v t0="$t0" '{printf "%.1f", $1 - t0}')
  common=(--bag "$bag" --map "$tmp/$ds.map.yaml" --out-poses "$tmp/p.txt" --reference "$tmp/$ds.ref.txt")
  echo "$ds: tracking from the known start" >&2
  "$mcl" "${common[@]}" --particles 1000 --init "$x0" "$y0" "$a0" 2>/dev/null | json > "$tmp/$ds.known.json"
  "$mcl" "${common[@]}" --particles 1000 --init "$x0" "$y0" "$a0" --kidnap 300 0.6 -0.4 0.8 --status-log "$tmp/st.txt" \
    2>/dev/null > "$tmp/$ds.kidnap.out"
  /usr/bin/python3 -c "import random; r = random.Random(1); print('\n'.join('%.1f' % r.uniform(0, $span - 70) for _ in range($starts)))" \
    > "$tmp/$ds.starts"
  for k in $(cat "$tmp/$ds.starts"); do
    echo "$ds: global start at $k s" >&2
    "$mcl" "${common[@]}" --global --start "$k" --duration 60 2>/dev/null | json >> "$tmp/$ds.global.json"
    "$mcl" "${common[@]}" --global --start "$k" --duration 60 --params "$tmp/report_start.yaml" 2>/dev/null | json \
      >> "$tmp/$ds.report.json"
  done
  rows+=("$(/usr/bin/python3 - "$ds" "$tmp" <<'PY'
import json, math, sys
ds, tmp = sys.argv[1], sys.argv[2]
def load(name):
    return [json.loads(l) for l in open("%s/%s.%s.json" % (tmp, ds, name)) if l.strip()]
ref = [tuple(map(float, l.split())) for l in open("%s/%s.ref.txt" % (tmp, ds)) if l.strip()]
starts = [float(l) for l in open("%s/%s.starts" % (tmp, ds)) if l.strip()]
def moves(start):
    # The robot travels 1 m (a turn counting 0.5 m per radian, as global_confirm_travel) within
    # the first 10 s: a filter that updates on motion can converge within 10 s.
    t0 = ref[0][0] + start
    seg = [p for p in ref if t0 <= p[0] <= t0 + 10.0]
    d = sum(math.hypot(b[1] - a[1], b[2] - a[2]) + 0.5 * abs(math.remainder(b[3] - a[3], 2 * math.pi))
            for a, b in zip(seg, seg[1:]))
    return d >= 1.0
k = load("known")[0]
out = open("%s/%s.kidnap.out" % (tmp, ds)).read()
kid = [l for l in out.splitlines() if "status changes" in l]
def glob(runs):
    n = len(runs)
    conv = lambda r: 0.0 <= r.get("converged_after", -1) <= 10.0
    ok = sum(1 for r in runs if conv(r))
    moving = [r for r, s in zip(runs, starts) if moves(s)]
    okm = sum(1 for r in moving if conv(r))
    off = sum(1 for r in runs if r.get("wrong_localized", 0) > 0)
    wrong_place = sum(1 for r in runs if r.get("localized_after", -1) >= 0 and r.get("max", 0.0) > 2.0)
    p99 = max([r["p99"] for r in runs if r.get("localized_after", -1) >= 0] or [float("nan")])
    changes = sum(r.get("status_changes", 0) for r in runs)
    return "%d / %d | %d / %d | %d | %d | %.2f | %d" % (ok, n, okm, len(moving), off, wrong_place, p99, changes)
print("| %s | %.3f / %.2f / %.2f | %d | %s | %s | %s |" % (ds, k["median"], k["p95"], k["p99"], k["status_changes"],
      glob(load("global")), glob(load("report")), kid[0].split(":", 1)[1].strip() if kid else "?"))
PY
)")
done
echo
echo "MCL on the Kümmerle datasets ($(date +%F), $(nproc) cores; defaults; reference: the trajectory slam_offline optimised on the same log)"
echo
echo "Global starts: converged = localized within 0.5 m of the reference within 10 s; 'moving' = the starts where the robot travels 1 m (turns 0.5 m/rad) in those 10 s; > 0.5 m = runs with any localized pose that far off (corridor drift included); wrong place = localized more than 2 m off at some time; p99 over each run from its first localized pose."
echo
echo "| dataset | known start: median / p95 / p99 m | status changes | ours: converged | ... of moving | > 0.5 m | wrong place | max p99 m | status changes | report start (uniform): converged | ... of moving | > 0.5 m | wrong place | max p99 m | status changes | kidnapped at 300 s: status changes (s) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"

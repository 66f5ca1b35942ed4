#!/usr/bin/env bash
# Tables, plots and paired comparisons of the seeds a running (or interrupted) solver study has completed:
# the runner goes seed by seed, so seeds 1..N are complete for every task and arm while N+1 is under way.
#
# usage: scripts/study_partial.sh STUDY_OUT DEST     # DEST gets runs.csv, convergence.csv, summary.md,
#                                                    # paired.md, convergence.png, feasible-share.png
# env: JUMP_BUILD_DIR (default build/): its jump_planner writes the summary.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${JUMP_BUILD_DIR:-$root/build}"
out="${1:-}"
dest="${2:-}"
if [[ -z "$out" || -z "$dest" ]]; then
  sed -n '5,6p' "${BASH_SOURCE[0]}" >&2
  exit 2
fi
runs="$out/runs.partial.csv"
conv="$out/convergence.partial.csv"
[[ -f "$runs" ]] || runs="$out/runs.csv"
[[ -f "$conv" ]] || conv="$out/convergence.csv"
mkdir -p "$dest"
# Complete seeds: every (task, solver, mode) that ran at all has a line for each of them.
/usr/bin/python3 - "$runs" "$conv" "$dest" <<'PY'
import csv, os, sys
runs_path, conv_path, dest = sys.argv[1:4]
with open(runs_path, newline="") as f:
    reader = csv.DictReader(f)
    header, rows = reader.fieldnames, [r for r in reader]
arms = {(r["task"], r["solver"], r["mode"]) for r in rows}
done = {}
for r in rows:
    done.setdefault(int(r["seed"]), set()).add((r["task"], r["solver"], r["mode"]))
n = 0
while n + 1 in done and done[n + 1] == arms:
    n += 1
if n == 0:
    sys.exit("study_partial: no seed is complete yet")
keep = [r for r in rows if int(r["seed"]) <= n]
with open(os.path.join(dest, "runs.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
    w.writeheader()
    w.writerows(keep)
keys = {(r["task"], r["solver"], r["mode"], r["seed"]) for r in keep}
with open(conv_path, newline="") as f, open(os.path.join(dest, "convergence.csv"), "w", newline="") as g:
    reader = csv.DictReader(f)
    w = csv.DictWriter(g, fieldnames=reader.fieldnames, lineterminator="\n")
    w.writeheader()
    for r in reader:
        if (r["task"], r["solver"], r["mode"], r["seed"]) in keys:
            w.writerow(r)
print(f"study_partial: seeds 1-{n} complete: {len(keep)} of {len(rows)} runs", file=sys.stderr)
PY
"$build_dir/bin/jump_planner" compare --summarize "$dest"
/usr/bin/python3 "$root/scripts/plot_convergence.py" "$dest" --mode priority --out "$dest/convergence.png" \
  --feasible-share "$dest/feasible-share.png"
/usr/bin/python3 "$root/scripts/study_paired.py" "$dest" > "$dest/paired.md"
echo "study_partial: $dest"

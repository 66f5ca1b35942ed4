#!/usr/bin/env bash
# Keeps a long solver study across machines: saves its partial output into git-sized files and restores it
# for `scripts/solver_study.sh --resume` (docs/solver-comparison.md "Commands", across machines).
#
# usage: scripts/study_checkpoint.sh save    STUDY_OUT [DEST]   # DEST default docs/solver-study/in-progress
#        scripts/study_checkpoint.sh restore STUDY_OUT [SRC]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cmd="${1:-}"
out="${2:-}"
dir="${3:-$root/docs/solver-study/in-progress}"
if [[ -z "$cmd" || -z "$out" ]]; then
  sed -n '4,6p' "${BASH_SOURCE[0]}" >&2
  exit 2
fi
files=(runs.partial.csv convergence.partial.csv)
case "$cmd" in
  save)
    for f in "${files[@]}" study-meta.txt; do
      [[ -f "$out/$f" ]] || { echo "study_checkpoint: $out/$f missing (a finished study has runs.csv: publish it)" >&2; exit 1; }
    done
    mkdir -p "$dir"
    # Only whole lines: the runner may be writing the last one (a resume redoes a run without its line).
    for f in "${files[@]}"; do
      head -n "$(( $(wc -l < "$out/$f") ))" "$out/$f" | xz -9 -T1 > "$dir/$f.xz.tmp"
      mv "$dir/$f.xz.tmp" "$dir/$f.xz"
    done
    cp "$out/study-meta.txt" "$dir/"
    runs=$(( $(xz -dc "$dir/runs.partial.csv.xz" | wc -l) - 1 ))
    echo "study_checkpoint: $runs runs saved to $dir"
    ;;
  restore)
    mkdir -p "$out"
    if [[ -e "$out/runs.partial.csv" || -e "$out/runs.csv" ]]; then
      echo "study_checkpoint: $out already holds a study; not overwritten" >&2
      exit 1
    fi
    for f in "${files[@]}"; do xz -dc "$dir/$f.xz" > "$out/$f"; done
    cp "$dir/study-meta.txt" "$out/"
    echo "study_checkpoint: $(( $(wc -l < "$out/runs.partial.csv") - 1 )) runs restored to $out; now: scripts/solver_study.sh --resume"
    ;;
  *)
    echo "study_checkpoint: unknown command $cmd (save | restore)" >&2
    exit 2
    ;;
esac

#!/usr/bin/env bash
# The library of the online-planning tests: the small library's two feasible front jumps, front_jump_000
# (0.30 m) and front_jump_001 (0.425 m), with config/library/small.yaml's ids, seed and budget (so the same
# plans). Resumable: a rerun on the same directory plans nothing.
#   build_library.sh BIN_DIR OUT_DIR
set -euo pipefail
bin="$1"; out="$2"
mkdir -p "$out"
spec="$out.spec.yaml"
cat > "$spec" <<'SPEC'
format: jump_library_spec
version: 1
name: online_test
solver: lshade
budget: 30000
seed: 20220725
groups:
  - {name: front_jump, family: front_jump, count: 2, distance: [0.3, 0.425], budget_factor: 2}
SPEC
"$bin/jump_planner" library --spec "$spec" --out "$out" --threads 2
grep -q "feasible: true" "$out/index.yaml" || { echo "FAIL: no feasible entry in $out/index.yaml" >&2; exit 1; }

#!/usr/bin/env bash
# docs/library.md's Slurm job array on a real single-node Slurm: starts munged, slurmctld and slurmd (Debian's
# packages) configured in a temporary directory (own slurm.conf, state and spool, ports on 127.0.0.1, munge with
# its own key and socket), submits scripts/slurm/library_array.sh for a small spec in 3 shards and
# scripts/slurm/library_merge.sh after it (afterok), as the docs do, waits (bounded), and checks that the merged
# index equals a single-process build of the same spec: same entries, designs, energies, trajectory bytes (the
# builder is deterministic from the seed). Also checks that docs/library.md shows both scripts verbatim. Every
# daemon it started is stopped on exit, failure included.
#
#   tests/slurm/test_slurm_library.sh --build-dir DIR [--timeout S] [--keep]
#
# DIR holds bin/jump_planner. Needs root (slurmd starts jobs as their user) and the packages of
# scripts/install_deps.sh (slurmctld, slurmd, slurm-client, munge). Exit 0 pass, 1 fail, 77 skipped (not root).
set -euo pipefail

src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build_dir=""
timeout_s=900
keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    --timeout-s) echo "test_slurm_library: --timeout-s was renamed --timeout" >&2; exit 2 ;;
    --keep) keep=1; shift ;;
    *) echo "test_slurm_library: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -n "$build_dir" ] || { echo "test_slurm_library: --build-dir DIR is required" >&2; exit 2; }
[[ "$timeout_s" =~ ^[0-9]+$ ]] || { echo "test_slurm_library: --timeout needs whole seconds" >&2; exit 2; }
build_dir="$(cd "$build_dir" && pwd)"
planner="$build_dir/bin/jump_planner"
[ -x "$planner" ] || { echo "test_slurm_library: $planner not built" >&2; exit 1; }
if [ "$(id -u)" -ne 0 ]; then
  echo "test_slurm_library: SKIP: slurmd must run as root to start jobs"
  exit 77
fi
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null ||
    { echo "test_slurm_library: $tool not found (scripts/install_deps.sh installs Slurm and munge)" >&2; exit 1; }
done

started=$(date +%s)
deadline=$((started + timeout_s))
fail() { echo "test_slurm_library: FAIL: $*" >&2; exit 1; }
# Waits until "$@" succeeds, polling every 0.5 s, at most until the deadline or $wait_s seconds.
wait_for() {
  local what="$1" wait_s="$2"; shift 2
  local until=$(( $(date +%s) + wait_s ))
  [ "$until" -le "$deadline" ] || until=$deadline
  while ! "$@" >/dev/null 2>&1; do
    [ "$(date +%s)" -lt "$until" ] || fail "timed out waiting for $what"
    sleep 0.5
  done
}

tmp="$(mktemp -d /tmp/jump_slurm.XXXXXX)"
chmod 755 "$tmp"  # munged wants every directory above its socket searchable by all
mkdir -p "$tmp/munge_key" "$tmp/munge_run" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/submit/logs" "$tmp/scratch"
chmod 700 "$tmp/munge_key"
chmod 755 "$tmp/munge_run"

stop_daemon() {  # name pid-file: TERM, then KILL after 10 s
  local name="$1" pidfile="$2" pid
  [ -s "$pidfile" ] || return 0
  pid="$(cat "$pidfile")"
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for _ in $(seq 1 40); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.25; done
  echo "test_slurm_library: $name ($pid) ignored SIGTERM, killing it" >&2
  kill -KILL "$pid" 2>/dev/null || true
}
# Processes of our jobs (their working directory is ours): what is left of them once slurmd is gone.
job_processes() {
  local p
  for p in /proc/[0-9]*; do
    case "$(readlink "$p/cwd" 2>/dev/null)" in "$tmp"/*) echo "${p#/proc/}" ;; esac
  done
}
cleanup() {
  local rc=$?
  set +e
  cd /
  if [ -n "${SLURM_CONF:-}" ] && [ -s "$tmp/slurmctld.pid" ] && kill -0 "$(cat "$tmp/slurmctld.pid")" 2>/dev/null; then
    timeout 20 scancel --quiet --user="$(id -un)" 2>/dev/null
    for _ in $(seq 1 30); do [ -z "$(timeout 10 squeue -h 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  stop_daemon slurmd "$tmp/slurmd.pid"
  stop_daemon slurmctld "$tmp/slurmctld.pid"
  stop_daemon munged "$tmp/munge_run/munged.pid"
  local left
  left="$(job_processes)"
  if [ -n "$left" ]; then
    echo "test_slurm_library: ending job processes left behind: $left" >&2
    kill -KILL $left 2>/dev/null
  fi
  if [ "$rc" -ne 0 ]; then
    for f in "$tmp"/log/*.log "$tmp"/submit/logs/*.log; do
      [ -f "$f" ] || continue
      echo "---- ${f#"$tmp"/} (last 30 lines)" >&2
      tail -n 30 "$f" >&2
    done
  fi
  if [ "$keep" = 1 ]; then
    echo "test_slurm_library: kept $tmp" >&2
  else
    rm -rf "$tmp"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Two free TCP ports on 127.0.0.1 (closed again right away; the daemons bind them next).
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host="$(hostname -s)"
cpus="$(nproc)"
# The daemons bind the address their host name resolves to (NoCtldInAddrAny, NoInAddrAny below).
host_addr="$(getent ahostsv4 "$host" | awk 'NR == 1 {print $1}')"
case "$host_addr" in
  127.*) ;;
  *) fail "host name $host resolves to '${host_addr:-nothing}', not a loopback address: the daemons would listen there" ;;
esac

# munge: a fresh key and socket of our own.
head -c 1024 /dev/urandom > "$tmp/munge_key/munge.key"
chmod 400 "$tmp/munge_key/munge.key"
socket="$tmp/munge_run/munge.socket"
munged --socket="$socket" --key-file="$tmp/munge_key/munge.key" --pid-file="$tmp/munge_run/munged.pid" \
  --seed-file="$tmp/munge_key/munged.seed" --log-file="$tmp/log/munged.log" ||
  fail "munged did not start"
munge_ok() { munge -S "$socket" -n | unmunge -S "$socket"; }
wait_for "munged" 20 munge_ok

# Slurm: one node, the controller and the node daemon on 127.0.0.1, no cgroups (proctrack/linuxproc, task/none).
cat > "$tmp/slurm.conf" <<EOF
ClusterName=jumptest
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${socket}
StateSaveLocation=${tmp}/state
SlurmdSpoolDir=${tmp}/spool
SlurmctldPidFile=${tmp}/slurmctld.pid
SlurmdPidFile=${tmp}/slurmd.pid
SlurmctldLogFile=${tmp}/log/slurmctld.log
SlurmdLogFile=${tmp}/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
DependencyParameters=kill_invalid_depend
ReturnToService=2
MinJobAge=3600
NodeName=jumpnode NodeHostname=${host} NodeAddr=127.0.0.1 CPUs=${cpus} State=UNKNOWN
PartitionName=jumptest Nodes=jumpnode Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
wait_for "slurmctld" 30 scontrol ping
slurmd -f "$SLURM_CONF" -N jumpnode || fail "slurmd did not start"
node_idle() { [ "$(sinfo -h -n jumpnode -o %T)" = idle ]; }
wait_for "the node to come up idle" 60 node_idle
# The daemons listen on 127.0.0.1 only.
if command -v ss >/dev/null; then
  for port in "$ctld_port" "$slurmd_port"; do
    listen="$(ss -Hltn "sport = :$port" | awk '{print $4}')"
    [ -n "$listen" ] || fail "nothing listens on port $port"
    grep -qv '^127\.0\.0\.1:' <<< "$listen" && fail "port $port is open beyond 127.0.0.1: $listen"
  done
fi
echo "test_slurm_library: Slurm up (controller :$ctld_port, node :$slurmd_port, $cpus CPUs) in $(( $(date +%s) - started )) s"

# The docs show the scripts that are submitted here.
python3 - "$src/docs/library.md" "$src/scripts/slurm/library_array.sh" "$src/scripts/slurm/library_merge.sh" <<'EOF' ||
import sys
doc = open(sys.argv[1]).read()
for path in sys.argv[2:]:
    if "```sh\n" + open(path).read() + "```" not in doc:
        sys.exit(f"docs/library.md does not show {path} verbatim in a ```sh block")
EOF
  fail "docs/library.md and scripts/slurm/ differ"

# A small spec: 5 cheap tasks (spins and short jumps, 12 000 evaluations each), 3 shards of 2, 2 and 1 tasks.
spec="$tmp/spec.yaml"
cat > "$spec" <<'EOF'
format: jump_library_spec
version: 1
name: slurm_small
solver: lshade
budget: 12000
seed: 11
groups:
  - {name: spin, family: yaw_spin, count: 2, rotation: [1.571, 3.142]}
  - {name: front, family: front_jump, count: 2, distance: [0.3, 0.4]}
  - {name: rear, family: rear_jump, count: 1, distance: -0.3}
EOF
shards=3
expected_tasks=5

# Submitted as docs/library.md says, from a directory that has build/bin and logs/ (the repository root's
# layout): the array with its size and shard count, one CPU per task (the node has $cpus), then the merge.
ln -s "$build_dir" "$tmp/submit/build"
cd "$tmp/submit"
array_job="$(sbatch --parsable --array=1-$shards --cpus-per-task=1 \
  --export=ALL,SCRATCH="$tmp/scratch",LIBRARY_SPEC="$spec",LIBRARY_SHARDS=$shards \
  "$src/scripts/slurm/library_array.sh")" || fail "sbatch refused the array"
merge_job="$(sbatch --parsable --dependency=afterok:"$array_job" \
  --export=ALL,SCRATCH="$tmp/scratch",LIBRARY_OUT="$tmp/merged" \
  "$src/scripts/slurm/library_merge.sh")" || fail "sbatch refused the merge"
echo "test_slurm_library: submitted array $array_job (${shards} shards) and merge $merge_job"

# The single-process build of the same spec, meanwhile.
left_s=$((deadline - $(date +%s)))
[ "$left_s" -gt 0 ] || fail "timed out before the single-process build"
timeout "$left_s" "$planner" library --spec "$spec" --out "$tmp/single" --threads 1 --quiet ||
  fail "the single-process build failed or timed out"

job_state() { scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' '; }
merge_done() {
  case "$(job_state "$merge_job")" in
    "PENDING "|"RUNNING "|"CONFIGURING "|"COMPLETING "|"") return 1 ;;
    *) return 0 ;;
  esac
}
wait_for "the merge job" "$timeout_s" merge_done
array_states="$(job_state "$array_job")"
merge_state="$(job_state "$merge_job")"
echo "test_slurm_library: array: $array_states; merge: $merge_state"
[ "$array_states" = "COMPLETED " ] || fail "array tasks ended $array_states"
[ "$merge_state" = "COMPLETED " ] || fail "the merge ended $merge_state"
for k in $(seq 1 $shards); do
  [ -s "logs/library_${array_job}_${k}.log" ] || fail "no log of array task $k (logs/library_${array_job}_${k}.log)"
  [ -f "$tmp/scratch/library/shard_$k/index.yaml" ] || fail "shard $k has no index.yaml"
done
[ -s "logs/library_merge_${merge_job}.log" ] || fail "no log of the merge job"

# Merged == single: every index field but the wall-clock seconds, and each trajectory's bytes.
python3 - "$tmp/merged" "$tmp/single" "$tmp/scratch/library" "$shards" "$expected_tasks" <<'EOF' || fail "the merged library differs from the single-process build"
import hashlib, os, sys, yaml
merged, single, shard_root, shards, expected = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
def entries(d):
    idx = yaml.safe_load(open(os.path.join(d, "index.yaml")))
    es = idx["entries"]
    for e in es:
        e.pop("seconds", None)
    return idx, es
mi, me = entries(merged)
si, se = entries(single)
bad = []
if len(se) != expected:
    bad.append(f"the single build has {len(se)} entries, the spec {expected}")
shard_ids = []
for k in range(1, shards + 1):
    _, es = entries(os.path.join(shard_root, f"shard_{k}"))
    shard_ids += [e["id"] for e in es]
if sorted(shard_ids) != sorted(e["id"] for e in se):
    bad.append(f"the shards hold {sorted(shard_ids)}, not every task once")
if [e["id"] for e in me] != [e["id"] for e in se]:
    bad.append(f"ids {[e['id'] for e in me]} != {[e['id'] for e in se]}")
for a, b in zip(me, se):
    if a != b:
        keys = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
        bad.append(f"{a.get('id')}: fields {keys} differ")
    if a.get("feasible"):
        ha = hashlib.sha256(open(os.path.join(merged, a["file"]), "rb").read()).hexdigest()
        hb = hashlib.sha256(open(os.path.join(single, b["file"]), "rb").read()).hexdigest()
        if ha != hb:
            bad.append(f"{a['id']}: trajectory files differ")
if {k: v for k, v in mi.items() if k != "entries"} != {k: v for k, v in si.items() if k != "entries"}:
    bad.append("index headers differ")
feasible = sum(1 for e in se if e.get("feasible"))
if bad:
    sys.exit("\n".join(bad))
print(f"test_slurm_library: merged index == single-process index: {len(se)} entries, {feasible} feasible, "
      f"energies {[round(e['optimal_energy_cost'], 3) for e in se if e.get('feasible')]} J")
EOF
echo "test_slurm_library: PASS in $(( $(date +%s) - started )) s"

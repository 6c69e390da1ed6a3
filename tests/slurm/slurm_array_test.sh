#!/usr/bin/env bash
# End-to-end farm test on a real scheduler: starts a one-node Slurm cluster on localhost
# (slurmctld + slurmd + munged, all private to a temp folder), submits
# tools/slurm/morphox_array.sbatch for examples/01_star_to_circle as a 4-task array, waits
# (bounded), and checks that every frame is byte-identical to a local render. The daemons are
# stopped on every exit path.
#
#   tests/slurm/slurm_array_test.sh MORPHOX_BINARY SOURCE_DIR
#
# Needs root (Debian's slurm-wlm and munge are installed with apt-get when missing; the
# daemons run as root). Without root it exits 77, which CTest reports as skipped.
set -euo pipefail

morphox=$(realpath "$1")
source_dir=$(realpath "$2")
chunks=4
submit_timeout=240  # seconds for the whole array; CI allows 5 minutes for the test

log() { echo "slurm-test: $*" >&2; }

if [[ $(id -u) -ne 0 ]]; then
  log "needs root to install and run slurmctld/slurmd/munged; skipping"
  exit 77
fi

packages=(slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  log "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

work=$(mktemp -d /tmp/morphox-slurm.XXXXXX)
chmod 755 "$work"
pids=()
stop_daemons() {
  local status=$?
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill "${pids[i]}" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    # Bounded wait: a daemon that ignores SIGTERM for 10 s gets SIGKILL.
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if ((status != 0)); then
    log "FAILED (status $status); daemon and job logs follow"
    for f in "$work"/log/*; do
      [[ -f $f ]] && { echo "--- $f"; tail -n 40 "$f"; } >&2
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap stop_daemons EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

mkdir -p "$work"/{munge,state,spool,log,run,out}

# munge: a freshly generated key, a private socket; --force because it runs as root.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
chmod 711 "$work/munge"
socket="$work/munge/munge.socket"
/usr/sbin/munged --force --foreground --key-file="$work/munge/munge.key" \
  --socket="$socket" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/munged.seed" >"$work/log/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -S $socket ]] && break; sleep 0.2; done
[[ -S $socket ]] || { log "munged did not start"; exit 1; }

# Ports away from the defaults, so a system Slurm on the machine is not disturbed.
ctld_port=$((20000 + RANDOM % 20000))
slurmd_port=$((ctld_port + 1))
host=$(hostname -s)
cpus=$(nproc)
cat >"$work/slurm.conf" <<EOF
ClusterName=morphoxtest
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=${socket}
CredType=cred/munge
StateSaveLocation=${work}/state
SlurmdSpoolDir=${work}/spool
SlurmctldPidFile=${work}/run/slurmctld.pid
SlurmdPidFile=${work}/run/slurmd.pid
SlurmctldLogFile=${work}/log/slurmctld.log
SlurmdLogFile=${work}/log/slurmd.log
PlugStackConfig=${work}/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
NodeName=${host} NodeAddr=127.0.0.1 CPUs=${cpus} State=UNKNOWN
PartitionName=test Nodes=${host} Default=YES MaxTime=INFINITE State=UP
EOF
: >"$work/plugstack.conf"
export SLURM_CONF="$work/slurm.conf"

/usr/sbin/slurmctld -D -i -f "$SLURM_CONF" >>"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
/usr/sbin/slurmd -D -f "$SLURM_CONF" -N "$host" >>"$work/log/slurmd.out" 2>&1 &
pids+=($!)

state=""
for _ in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [[ $state == idle* ]] && break
  sleep 0.5
done
[[ $state == idle* ]] || { log "node not idle after 60 s (state '$state')"; exit 1; }
log "cluster up: node $host idle, $cpus CPU(s)"

scene="$source_dir/examples/01_star_to_circle/scene.yaml"
# --wait: sbatch returns when every task has ended, non-zero if any failed.
log "submitting a $chunks-task array"
timeout "$submit_timeout" sbatch --wait --array=1-"$chunks" --cpus-per-task=1 \
  --chdir="$work" --output="$work/log/job-%A_%a.log" \
  --export=ALL,MORPHOX="$morphox" \
  "$source_dir/tools/slurm/morphox_array.sbatch" "$scene" \
  --output "$work/out/slurm/star.####.png" >"$work/log/sbatch.out" || {
  log "sbatch failed or timed out after $submit_timeout s"
  exit 1
}

"$morphox" render "$scene" --output "$work/out/local/star.####.png" --progress none -q

expected=$(ls "$work/out/local" | wc -l)
got=$(ls "$work/out/slurm" | wc -l)
((expected == 48)) || { log "local render wrote $expected frames, expected 48"; exit 1; }
((got == expected)) || { log "the array wrote $got frames, expected $expected"; exit 1; }
for f in "$work"/out/local/*; do
  cmp -s "$f" "$work/out/slurm/$(basename "$f")" || { log "$(basename "$f") differs"; exit 1; }
done
# Each task rendered its own contiguous chunk: 48 frames in 4 chunks of 12.
for task in $(seq "$chunks"); do
  n=$(grep -c '^ALF_PROGRESS' "$work"/log/job-*_"$task".log || true)
  ((n == 48 / chunks)) || { log "task $task reported $n frames, expected $((48 / chunks))"; exit 1; }
done
log "ok: $got frames from $chunks array tasks are byte-identical to the local render"

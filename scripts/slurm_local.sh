#!/usr/bin/env bash
# Runs the README's Slurm job array (scripts/slurm_sweep_array.sh) on a real single-node Slurm on
# localhost and checks that the merged shards give the single-process sweep.csv byte for byte.
#
#   scripts/slurm_local.sh [--bin HOCBF_SIM] [--sweep FILE] [--shards N] [--keep] [--debug]
#
# It starts its own munged, slurmctld and slurmd (Debian's munge and slurm-wlm, installed by
# `scripts/setup.sh --slurm`) with a generated slurm.conf, cgroup.conf and munge key in a fresh
# temporary directory (free ports, own munge socket: it does not touch /etc/slurm, /etc/munge or
# a Slurm already running), submits `sbatch --array=0-(N-1)` of the sweep, waits for the tasks,
# runs `hocbf-sim merge`, runs the same sweep in one process and compares the two sweep.csv with
# cmp. Every daemon it started is stopped on exit, failure or interrupt.
#
# Defaults: --bin ${BUILD_DIR:-build}/bin/hocbf-sim, --sweep configs/studies/slurm/smoke_40runs.yaml,
# --shards 4. --keep leaves the temporary directory (configs, logs, shards) in place; --debug
# makes the daemons log at level debug2 (their logs are printed when a step fails).
# Exit: 0 identical; 1 different, or a step failed; 2 bad usage; 77 Slurm cannot run here (not
# root, packages missing, a daemon does not start: the reason is printed; ctest reports a skip).
# shellcheck disable=SC2317 # the cleanup functions run from the EXIT trap
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/hocbf-sim"
sweep="$root/configs/studies/slurm/smoke_40runs.yaml"
shards=4
keep=0
log_level=info
job_timeout=180 # seconds for the whole array; below the ctest TIMEOUT so cleanup always runs

usage() {
  echo "usage: scripts/slurm_local.sh [--bin HOCBF_SIM] [--sweep FILE] [--shards N] [--keep] [--debug]" >&2
  exit 2
}
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) [ $# -ge 2 ] || usage; bin="$2"; shift 2 ;;
    --sweep) [ $# -ge 2 ] || usage; sweep="$2"; shift 2 ;;
    --shards) [ $# -ge 2 ] || usage; shards="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    --debug) log_level=debug2; shift ;;
    -h | --help) sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage ;;
  esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "slurm_local: --shards must be a positive integer" >&2; exit 2; }

t0_ns="$(date +%s%N)"
# Seconds since the script started, for the progress lines.
elapsed() { awk -v a="$t0_ns" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }'; }
say() { echo "slurm_local: [$(elapsed) s] $*"; }
fail() { echo "slurm_local: FAILED: $*" >&2; exit 1; }
# Exit 77 (ctest: skipped) with the reason; the install hint only where the cause is the setup.
skip() {
  echo "slurm_local: SKIPPED: $*" >&2
  exit 77
}
skip_setup() {
  echo "slurm_local: to run it: scripts/setup.sh --slurm as root, then scripts/slurm_local.sh" >&2
  skip "$@"
}

# --- can Slurm run here? ------------------------------------------------------------------------
[ "$(id -u)" -eq 0 ] || skip_setup "needs root (the daemons run with SlurmUser=root)"
missing=()
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
done
[ ${#missing[@]} -eq 0 ] || skip_setup "not installed: ${missing[*]} (Debian packages slurm-wlm, munge)"
[ -x "$bin" ] || fail "no hocbf-sim at $bin (build first, or pass --bin)"
[ -f "$sweep" ] || fail "no sweep file $sweep"
bin="$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")"
sweep="$(cd "$(dirname "$sweep")" && pwd)/$(basename "$sweep")"

# --- state directory and cleanup -----------------------------------------------------------------
state="$(mktemp -d "${TMPDIR:-/tmp}/hocbf-slurm.XXXXXX")"
# munged refuses a socket whose directory path is not executable by all.
chmod 755 "$state"
mkdir -p "$state"/{etc,key,sock,log,run,spool/ctld,spool/d,tmp,work}
chmod 700 "$state/key"
conf="$state/etc/slurm.conf"
# Every daemon and every job task carries this marker, so cleanup can find what is left of them.
marker="HOCBF_SLURM_LOCAL=$state"
jobid=""

alive() { [ -n "$1" ] && kill -0 "$1" 2>/dev/null; }
pid_of() { cat "$state/run/$1.pid" 2>/dev/null || true; }

# Sends SIGTERM, waits up to 10 s, then SIGKILL.
stop_pid() {
  local pid="$1" name="$2" i
  alive "$pid" || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for i in $(seq 50); do alive "$pid" || return 0; sleep 0.2; done
  echo "slurm_local: $name (pid $pid) ignored SIGTERM; killing it" >&2
  kill -KILL "$pid" 2>/dev/null || true
}

# Pids of live processes whose environment holds the marker (daemons, slurmstepd, job tasks).
marked_pids() {
  grep -lzxF "$marker" /proc/[0-9]*/environ 2>/dev/null | sed 's#^/proc/##; s#/environ$##' |
    grep -vx "$$" || true
}

show_logs() {
  local f
  for f in "$state"/log/*.log; do
    [ -s "$f" ] || continue
    echo "----- $(basename "$f") (last 15 lines) -----" >&2
    tail -n 15 "$f" >&2
  done
}

cleanup() {
  local rc=$? pid left i
  trap - EXIT INT TERM
  set +e
  if [ -n "$jobid" ] && alive "$(pid_of slurmctld)"; then
    scancel "$jobid" 2>/dev/null
    for i in $(seq 50); do
      [ -z "$(squeue -h -j "$jobid" -t PENDING,RUNNING,COMPLETING,CONFIGURING 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  stop_pid "$(pid_of slurmd)" slurmd
  stop_pid "$(pid_of slurmctld)" slurmctld
  stop_pid "$(pid_of munged)" munged
  left="$(marked_pids)"
  if [ -n "$left" ]; then
    for pid in $left; do
      echo "slurm_local: killing leftover pid $pid: $(tr '\0' ' ' </proc/"$pid"/cmdline 2>/dev/null)" >&2
      kill -KILL "$pid" 2>/dev/null
    done
  fi
  if [ "$keep" -eq 1 ]; then
    echo "slurm_local: kept $state" >&2
  else
    rm -rf "$state"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "slurm_local: interrupted (SIGINT)" >&2; exit 130' INT
trap 'echo "slurm_local: terminated (SIGTERM)" >&2; exit 143' TERM

# A TCP port no socket on this machine uses, local or remote end (/proc/net/tcp*, as `ss` is not
# everywhere). Not excluded: a race with a process that binds it in the next second (slurmctld's
# log then says "Address already in use" and the script exits 77).
free_port() {
  local port used
  used="$(awk 'FNR > 1 { split($2, l, ":"); split($3, r, ":"); print l[2]; print r[2] }' \
    /proc/net/tcp /proc/net/tcp6 2>/dev/null | sort -u)"
  while :; do
    port=$((20000 + RANDOM % 30000))
    grep -qx "$(printf '%04X' "$port")" <<<"$used" || { echo "$port"; return; }
  done
}

# Waits up to $1 seconds for the command $2... to succeed.
wait_for() {
  local seconds="$1" i
  shift
  for i in $(seq $((seconds * 5))); do
    "$@" >/dev/null 2>&1 && return 0
    sleep 0.2
  done
  return 1
}

# --- munge ---------------------------------------------------------------------------------------
say "state in $state"
mungekey --create --keyfile="$state/key/munge.key" >/dev/null 2>&1 ||
  skip "mungekey could not create a key in $state/key"
env "$marker" munged \
  --key-file="$state/key/munge.key" --socket="$state/sock/munge.socket" \
  --pid-file="$state/run/munged.pid" --log-file="$state/log/munged.log" \
  --seed-file="$state/key/munged.seed" >"$state/log/munged.start" 2>&1 || {
  cat "$state/log/munged.start" >&2; show_logs; skip "munged did not start (its messages above)"
}
wait_for 10 test -S "$state/sock/munge.socket" || { show_logs; skip "munged made no socket"; }

# --- slurm.conf, cgroup.conf ---------------------------------------------------------------------
node="$(hostname -s)"
ncpus="$(nproc)"
ctld_port="$(free_port)"
slurmd_port="$(free_port)"
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port="$(free_port)"; done
# The node as slurmd sees the hardware (sockets, cores, memory), so it registers without
# "reconfigured socket/core boundaries"; the CPU count alone if slurmd -C says nothing.
hw="$(slurmd -C 2>/dev/null | head -n 1 | sed -n 's/^NodeName=[^ ]* //p')"
[ -n "$hw" ] || hw="CPUs=$ncpus"
cat >"$conf" <<EOF
# Generated by scripts/slurm_local.sh: one node on localhost, nothing shared with the system.
ClusterName=hocbflocal
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$state/sock/munge.socket
CredType=cred/munge
StateSaveLocation=$state/spool/ctld
SlurmdSpoolDir=$state/spool/d
SlurmctldPidFile=$state/run/slurmctld.pid
SlurmdPidFile=$state/run/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
SlurmctldDebug=$log_level
SlurmdDebug=$log_level
TmpFS=$state/tmp
# No cgroups for jobs: processes tracked through /proc, no task binding, no accounting.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MinJobAge=3600
MailProg=/bin/true
NodeName=$node NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
cat >"$state/etc/cgroup.conf" <<'EOF'
# slurmd 22.05 loads a cgroup plugin whatever the other plugins are ("CgroupPlugin=disabled"
# exists only from 23.02 on: 22.05 says "cannot find cgroup plugin for disabled" and stops).
# Nothing here uses it to constrain jobs (task/none, proctrack/linuxproc).
CgroupPlugin=autodetect
IgnoreSystemdOnFailure=yes
EOF
export SLURM_CONF="$conf"

# --- slurmctld, slurmd ---------------------------------------------------------------------------
env "$marker" slurmctld -f "$conf" >"$state/log/slurmctld.start" 2>&1 || {
  cat "$state/log/slurmctld.start" >&2; show_logs; skip "slurmctld did not start (its messages above)"
}
wait_for 20 sh -c 'scontrol ping | grep -q "is UP"' || {
  show_logs; skip "slurmctld does not answer on port $ctld_port (its log above)"
}
env "$marker" slurmd -f "$conf" -N "$node" >"$state/log/slurmd.start" 2>&1 || {
  cat "$state/log/slurmd.start" >&2; show_logs; skip "slurmd did not start (its messages above)"
}
wait_for 30 sh -c "sinfo -h -n '$node' -o %T | grep -qx idle" || {
  sinfo -N -l >&2 || true; show_logs; skip "node $node did not become idle (logs above)"
}
say "$(slurmctld -V), $(munged -V | head -n 1); node $node ($hw), ports $ctld_port/$slurmd_port"

# --- the job array -------------------------------------------------------------------------------
# The README's script as it is; the command line sets what differs on this one-node cluster
# (the array size, 1 CPU a task). hocbf-sim reaches the tasks through PATH (sbatch exports it).
start_ns="$(date +%s%N)"
# (Not --export=ALL,VAR=...: unlike the default --export=ALL, that makes slurmd build the user's
# login environment for each task first, "_get_user_env" in slurmd.log, about 6 s a task here.)
jobid="$(env "$marker" PATH="$(dirname "$bin"):$PATH" sbatch --parsable \
  --array=0-$((shards - 1)) --cpus-per-task=1 --chdir="$state/work" \
  --output="$state/work/slurm-%A_%a.out" \
  "$root/scripts/slurm_sweep_array.sh" "$sweep" "$state/work/shards")" ||
  fail "sbatch refused the job array"
jobid="${jobid%%;*}"
say "submitted job array $jobid: sbatch --array=0-$((shards - 1)) scripts/slurm_sweep_array.sh $(basename "$sweep")"

# One line a record: a pending rest of the array is one record until the scheduler splits it.
task_states() { scontrol -o show job "$jobid" 2>/dev/null; }
terminal='JobState=(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)'
deadline=$(($(date +%s) + job_timeout))
while :; do
  records="$(task_states)"
  [ -n "$records" ] || fail "slurmctld lost job $jobid"
  for daemon in slurmctld slurmd munged; do
    alive "$(pid_of "$daemon")" || { show_logs; fail "$daemon died while job $jobid ran (logs above)"; }
  done
  if ! grep -qvE "$terminal" <<<"$records"; then break; fi
  [ "$(date +%s)" -lt "$deadline" ] || {
    grep -oE 'ArrayTaskId=[^ ]+ .*JobState=[A-Z_]+' <<<"$records" | sed 's/ JobName.*JobState/ JobState/' >&2
    show_logs; fail "job array $jobid not done after ${job_timeout} s"
  }
  sleep 0.2
done
end_ns="$(date +%s%N)"
wall="$(awk -v a="$start_ns" -v b="$end_ns" 'BEGIN { printf "%.1f", (b - a) / 1e9 }')"
ntasks="$(grep -c 'ArrayTaskId=' <<<"$records")"
nok="$(grep -E 'JobState=COMPLETED' <<<"$records" | grep -c 'ExitCode=0:0' || true)"
if [ "$ntasks" -ne "$shards" ] || [ "$nok" -ne "$shards" ]; then
  grep -oE 'ArrayTaskId=[^ ]+|JobState=[A-Z_]+|ExitCode=[0-9:]+' <<<"$records" | paste - - - >&2
  for out in "$state"/work/slurm-*.out; do echo "----- $out" >&2; cat "$out" >&2; done
  fail "$nok of $shards array tasks completed with exit code 0"
fi
say "job array $jobid: $shards tasks COMPLETED, exit 0, ${wall} s wall (submit to last task done)"

# --- merge, the single-process sweep, the comparison ---------------------------------------------
shard_dirs=()
for i in $(seq 0 $((shards - 1))); do shard_dirs+=("$state/work/shards/$i"); done
"$bin" merge "${shard_dirs[@]}" -o "$state/merged" || fail "hocbf-sim merge failed"
single_start_ns="$(date +%s%N)"
"$bin" sweep "$sweep" -j "$ncpus" -q -o "$state/single" || fail "the single-process sweep failed"
single_wall="$(awk -v a="$single_start_ns" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }')"
say "single process: hocbf-sim sweep -j $ncpus, ${single_wall} s wall"
rows=$(($(wc -l <"$state/single/sweep.csv") - 1))
if cmp "$state/merged/sweep.csv" "$state/single/sweep.csv"; then
  say "IDENTICAL: merged sweep.csv of $shards Slurm shards == single-process sweep.csv ($rows runs, $(wc -c <"$state/single/sweep.csv") bytes); Slurm wall time ${wall} s"
  exit 0
fi
echo "slurm_local: DIFFERENT: merged sweep.csv of $shards Slurm shards != single-process sweep.csv" >&2
diff "$state/merged/sweep.csv" "$state/single/sweep.csv" | head -n 20 >&2 || true
exit 1

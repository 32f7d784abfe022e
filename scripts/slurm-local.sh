#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for tests and CI (Debian, run as root).
#
#   scripts/slurm-local.sh start    install slurm-wlm + munge if missing, write a one-node
#                                   slurm.conf, start munged, slurmctld and slurmd, wait
#                                   until `sinfo` shows the node idle
#   scripts/slurm-local.sh stop     cancel every job, stop the daemons this script started
#   scripts/slurm-local.sh status   what runs; sinfo and squeue when the controller is up
#
# Every step is idempotent (start on a running cluster, stop on a stopped one) and every
# wait is bounded. State, logs and pid files live in $ABQ_SLURM_STATE (default
# /var/tmp/abq-slurm); /etc/slurm/slurm.conf is a copy of $ABQ_SLURM_STATE/slurm.conf
# (so sbatch, squeue and sinfo work without SLURM_CONF), written only if absent or ours.
# ABQ_SKIP_APT=1 skips the package install. Exit codes: 0 ok; 1 failed (the message says
# why and which log to read); status: 0 running and the node usable, 3 not running.
#
# Why this shape (what works on a container/VM without systemd or cgroup delegation):
# munged runs as the munge user with /run/munge created for it; slurmctld and slurmd run
# as root with SlurmUser=root; ProctrackType=proctrack/linuxproc and TaskPlugin=task/none
# need no cgroups; select/cons_tres with CR_Core_Memory schedules by cores and --mem.
set -euo pipefail

STATE=${ABQ_SLURM_STATE:-/var/tmp/abq-slurm}
CONF=/etc/slurm/slurm.conf
MARK="# written by abq-bench scripts/slurm-local.sh"
PACKAGES=(slurm-wlm munge)
MUNGE_SOCKET=/run/munge/munge.socket.2
WAIT_DAEMON=${ABQ_SLURM_WAIT:-60}   # seconds for a daemon to come up or go down

say() { echo "slurm-local: $*"; }
die() {
  echo "slurm-local: error: $*" >&2
  exit 1
}

# The pid in FILE if that process is alive.
alive_pid() {
  local f=$1 pid
  [ -s "$f" ] || return 1
  pid=$(tr -dc '0-9' <"$f")
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && echo "$pid"
}

# wait_until SECONDS CMD...: polls CMD every 0.5 s; fails after SECONDS.
wait_until() {
  local limit=$1
  shift
  local end=$((SECONDS + limit))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $end ] || return 1
    sleep 0.5
  done
}

need_root() {
  [ "$(id -u)" -eq 0 ] || die "must run as root (the daemons run as root and munge)"
}

install_packages() {
  local missing=() p
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  [ "${ABQ_SKIP_APT:-0}" = "1" ] && die "missing packages ${missing[*]} and ABQ_SKIP_APT=1"
  command -v apt-get >/dev/null || die "missing packages ${missing[*]} and no apt-get to install them"
  say "installing ${missing[*]} (log: $STATE/log/apt.log)"
  # Debian's postinst tries to start the services; there is no init to do it here, and
  # this script starts them itself, so a refused start is expected.
  apt-get update -qq >"$STATE/log/apt.log" 2>&1 || die "apt-get update failed; see $STATE/log/apt.log"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >>"$STATE/log/apt.log" 2>&1 || die "apt-get install ${missing[*]} failed; see $STATE/log/apt.log"
}

node_name() { hostname -s; }

# slurm.conf for one node with this machine's CPUs and memory, as slurmd itself sees them.
write_conf() {
  local node hw
  node=$(node_name)
  # `slurmd -C` prints the line slurm.conf needs: NodeName=... CPUs=... RealMemory=...
  hw=$(slurmd -C 2>/dev/null | grep '^NodeName=' | sed -E 's/^NodeName=[^ ]+ //') ||
    die "slurmd -C could not read this machine's hardware"
  [ -n "$hw" ] || die "slurmd -C printed no NodeName line"
  cat >"$STATE/slurm.conf" <<EOF
$MARK; stop removes it.
ClusterName=abq-local
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
JobRequeue=1
SlurmctldPort=6817
SlurmdPort=6818
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$STATE/run/slurmctld.pid
SlurmdPidFile=$STATE/run/slurmd.pid
SlurmctldLogFile=$STATE/log/slurmctld.log
SlurmdLogFile=$STATE/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=30
MinJobAge=300
DefMemPerCPU=1024
NodeName=$node NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  if [ -e "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
    die "$CONF exists and was not written by this script; refusing to replace it (move it away to use the local cluster)"
  fi
  mkdir -p "$(dirname "$CONF")"
  if ! cmp -s "$STATE/slurm.conf" "$CONF"; then
    cp "$STATE/slurm.conf" "$CONF"
    # Daemons already running read the new file only when told to.
    if ctld_up; then
      say "slurm.conf changed; reconfiguring the running daemons"
      scontrol reconfigure || die "scontrol reconfigure failed; see $STATE/log/slurmctld.log"
    fi
  fi
}

munge_works() { munge -n -S "$MUNGE_SOCKET" | unmunge -S "$MUNGE_SOCKET" >/dev/null; }

start_munged() {
  if munge_works 2>/dev/null; then
    alive_pid "$STATE/run/munged.pid" >/dev/null || say "munged: using the one already running"
    return 0
  fi
  [ -s /etc/munge/munge.key ] || {
    say "munged: creating /etc/munge/munge.key"
    mungekey --create --keyfile=/etc/munge/munge.key || die "cannot create the munge key"
    chown munge:munge /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
  }
  install -d -o munge -g munge -m 0755 /run/munge
  install -d -o munge -g munge -m 0700 /var/lib/munge
  touch "$STATE/log/munged.log"
  chown munge:munge "$STATE/log/munged.log"
  chmod 0640 "$STATE/log/munged.log"
  # --force: a socket left by a munged that was killed is stale, not a running daemon.
  runuser -u munge -- /usr/sbin/munged --force --socket="$MUNGE_SOCKET" \
    --pid-file=/run/munge/munged.pid --log-file="$STATE/log/munged.log" ||
    die "munged did not start; see $STATE/log/munged.log"
  wait_until "$WAIT_DAEMON" munge_works ||
    die "munged did not answer within ${WAIT_DAEMON}s; see $STATE/log/munged.log"
  cp /run/munge/munged.pid "$STATE/run/munged.pid"
  say "munged: started (pid $(cat "$STATE/run/munged.pid"))"
}

ctld_up() { scontrol ping 2>/dev/null | grep -q 'is UP'; }

start_slurmctld() {
  if alive_pid "$STATE/run/slurmctld.pid" >/dev/null; then
    say "slurmctld: already running (pid $(cat "$STATE/run/slurmctld.pid"))"
  else
    # -i: a damaged state file from a killed controller must not keep it from starting.
    slurmctld -i -f "$CONF" || die "slurmctld did not start; see $STATE/log/slurmctld.log"
    say "slurmctld: started"
  fi
  wait_until "$WAIT_DAEMON" ctld_up || {
    tail -n 20 "$STATE/log/slurmctld.log" >&2 || true
    die "slurmctld did not answer within ${WAIT_DAEMON}s; see $STATE/log/slurmctld.log"
  }
}

start_slurmd() {
  if alive_pid "$STATE/run/slurmd.pid" >/dev/null; then
    say "slurmd: already running (pid $(cat "$STATE/run/slurmd.pid"))"
    return 0
  fi
  slurmd -f "$CONF" -N "$(node_name)" || die "slurmd did not start; see $STATE/log/slurmd.log"
  say "slurmd: started"
}

node_state() { sinfo -h -n "$(node_name)" -o '%T' 2>/dev/null | head -n 1; }

node_usable() {
  case "$(node_state)" in
  idle | mixed | allocated | completing) return 0 ;;
  *) return 1 ;;
  esac
}

wait_node_idle() {
  local end=$((SECONDS + WAIT_DAEMON)) st resumed=0
  while :; do
    st=$(node_state)
    case "$st" in
    idle | mixed | allocated) break ;;
    drain* | down*)
      # A node left down or drained by an earlier run (e.g. killed slurmd) is fine again
      # once its slurmd answers; resume it once.
      if [ $resumed -eq 0 ]; then
        scontrol update NodeName="$(node_name)" State=RESUME >/dev/null 2>&1 || true
        resumed=1
      fi
      ;;
    esac
    if [ $SECONDS -ge $end ]; then
      sinfo -R >&2 || true
      tail -n 20 "$STATE/log/slurmd.log" >&2 || true
      die "node $(node_name) is '${st:-unknown}', not idle, after ${WAIT_DAEMON}s; see $STATE/log/slurmd.log"
    fi
    sleep 0.5
  done
  say "node $(node_name) is $st: $(sinfo -h -o '%P %D nodes, %c CPUs, %m MB' | head -n 1)"
}

# Slurm daemons running that this script did not start (another cluster on this machine).
foreign_daemons() {
  local d pid ours
  for d in slurmctld slurmd; do
    ours=$(alive_pid "$STATE/run/$d.pid" || true)
    for pid in $(pids_of_exe "/usr/sbin/$d"); do
      # slurmctld's helper (slurmscriptd) is its child and runs the same program.
      [ "$pid" = "$ours" ] || [ "$(awk '/^PPid:/ {print $2}' "/proc/$pid/status" 2>/dev/null)" = "$ours" ] ||
        echo "$d:$pid"
    done
  done
}

cmd_start() {
  need_root
  mkdir -p "$STATE"/{log,run,ctld,spool}
  install_packages
  local foreign
  foreign=$(foreign_daemons)
  [ -z "$foreign" ] || die "Slurm daemons not started by this script are running ($foreign); stop them first"
  write_conf
  start_munged
  start_slurmctld
  start_slurmd
  wait_node_idle
}

# PIDs of processes running the program PATH (Debian's /usr/sbin/slurm* are alternatives
# symlinks to *-wlm, so compare resolved paths); reads /proc only, signals nothing.
pids_of_exe() {
  local want p
  want=$(readlink -f "$1")
  for p in /proc/[0-9]*; do
    [ "$(readlink "$p/exe" 2>/dev/null)" = "$want" ] && echo "${p#/proc/}"
  done
  return 0
}

queue_empty() { [ -z "$(squeue -h -o %A 2>/dev/null)" ]; }
gone() { ! kill -0 "$1" 2>/dev/null; }

# stop_pid NAME PID: TERM, wait, KILL after the bound.
stop_pid() {
  local name=$1 pid=$2
  kill -TERM "$pid" 2>/dev/null || return 0
  if ! wait_until 20 gone "$pid"; then
    say "$name (pid $pid) ignored TERM for 20s; killing it"
    kill -KILL "$pid" 2>/dev/null || true
    wait_until 5 gone "$pid" || true
  fi
  say "$name: stopped (pid $pid)"
}

cmd_stop() {
  need_root
  local pid job_pids="" left
  if ctld_up; then
    if [ -n "$(squeue -h -o %A 2>/dev/null)" ]; then
      say "cancelling every job"
      local jobs
      mapfile -t jobs < <(squeue -h -o %A | sort -u)
      scancel --full --quiet "${jobs[@]}" 2>/dev/null || true
      wait_until "$WAIT_DAEMON" queue_empty ||
        say "jobs still listed after ${WAIT_DAEMON}s; stopping anyway"
    fi
  fi
  # Job processes that outlived their cancelled steps, and the step daemons; all started
  # by this cluster's slurmd (start refuses to run beside another Slurm).
  if alive_pid "$STATE/run/slurmd.pid" >/dev/null; then
    job_pids=$(scontrol listpids 2>/dev/null | awk 'NR > 1 && $1 ~ /^[0-9]+$/ {print $1}' || true)
  fi
  for d in slurmd slurmctld; do
    if pid=$(alive_pid "$STATE/run/$d.pid"); then
      stop_pid "$d" "$pid"
    fi
    rm -f "$STATE/run/$d.pid"
  done
  for pid in $job_pids $(pids_of_exe /usr/sbin/slurmstepd); do
    kill -0 "$pid" 2>/dev/null && stop_pid "job process" "$pid"
  done
  if pid=$(alive_pid "$STATE/run/munged.pid"); then
    stop_pid munged "$pid"
  fi
  rm -f "$STATE/run/munged.pid"
  if [ -e "$CONF" ] && grep -qF "$MARK" "$CONF"; then
    rm -f "$CONF"
  fi
  left=$(pids_of_exe /usr/sbin/slurmstepd)
  [ -z "$left" ] || die "slurmstepd still running: $left"
  say "stopped"
}

cmd_status() {
  local d pid
  for d in munged slurmctld slurmd; do
    if pid=$(alive_pid "$STATE/run/$d.pid"); then
      say "$d: running (pid $pid)"
    elif [ $d = munged ] && munge_works 2>/dev/null; then
      say "munged: running (not started by this script)"
    else
      say "$d: not running"
    fi
  done
  ctld_up || return 3
  sinfo
  squeue
  alive_pid "$STATE/run/slurmd.pid" >/dev/null && node_usable || return 3
}

case "${1:-}" in
start) cmd_start ;;
stop) cmd_stop ;;
status) cmd_status ;;
*)
  echo "usage: $0 start|stop|status" >&2
  exit 2
  ;;
esac

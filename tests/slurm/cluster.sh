# shellcheck shell=bash
# Throw-away one-node Slurm cluster (munged + slurmctld + slurmd) for tests.
#
#   source tests/slurm/cluster.sh
#   cluster_start "$scratch" || exit 1
#   trap cluster_stop EXIT
#   sbatch ...; cluster_wait_idle 60
#
# Everything (key, sockets, conf, state, spool, logs) lives in the scratch
# folder, all daemons listen on 127.0.0.1 only, and no cgroup, systemd unit or
# /etc, /var, /run path is used, so it runs unprivileged-ish inside containers
# and never collides with a real Slurm/munge installation on the machine.
# Needs: munged, slurmctld, slurmd and the Slurm client commands on PATH
# (Debian: apt-get install slurm-wlm munge).  Daemons run as the current user.
# Safe under set -u, set -e and pipefail.

CLUSTER_DIR=""
CLUSTER_PIDS=()     # "name:pid" of every daemon we started, in start order

_cluster_err() { echo "cluster: $*" >&2; }

# Print why a step failed, with the tail of the daemon's output (with -D/-F
# the daemons log to stderr too, and early errors such as a bad slurm.conf
# only go there, before the log file is opened).
_cluster_fail() {
  local step=$1 out=$CLUSTER_DIR/$2.out
  _cluster_err "FAILED: $step"
  if [[ -s $out ]]; then
    _cluster_err "--- last lines of $out ---"
    tail -n 25 "$out" >&2
  fi
  cluster_stop
  return 1
}

# A random TCP port, other than $1, that nothing listens on.  Read from
# /proc/net/tcp* so that no helper (ss, python) is needed; the tiny race with
# another process grabbing it meanwhile is acceptable for tests.
_cluster_free_port() {
  local port hex i
  for ((i = 0; i < 200; i++)); do
    port=$((20000 + RANDOM % 40000))
    [[ $port == "${1:-}" ]] && continue
    printf -v hex ':%04X ' "$port"
    if ! grep -q "$hex" /proc/net/tcp /proc/net/tcp6 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  return 1
}

# Start a daemon in the foreground as a background child of this shell, so
# that we own its PID (no pid-file guessing, no double fork).  Wait until the
# child has exec'ed (its comm is no longer ours) so that _cluster_is works.
_cluster_spawn() {
  local name=$1 pid i self; shift
  "$@" >"$CLUSTER_DIR/$name.out" 2>&1 &
  pid=$!
  CLUSTER_PIDS+=("$name:$pid")
  self=$(cat /proc/$$/comm)
  for ((i = 0; i < 200; i++)); do
    [[ $(cat "/proc/$pid/comm" 2>/dev/null) == "$self" ]] || break
    sleep 0.01
  done
}

# Is PID still our daemon NAME?  The comm check guards against the PID having
# been recycled for an unrelated process after the daemon died.
_cluster_is() {
  [[ $(cat "/proc/$1/comm" 2>/dev/null) == "$2" ]]
}

# Is the daemon NAME still alive?  Catches crashes early instead of waiting
# for the full timeout.
_cluster_alive() {
  local e
  for e in "${CLUSTER_PIDS[@]}"; do
    [[ ${e%%:*} == "$1" ]] && _cluster_is "${e#*:}" "$1" && return 0
  done
  return 1
}

cluster_start() {
  local dir=${1:?usage: cluster_start SCRATCH_DIR} b host user mem cpus
  local ctld_port slurmd_port i state
  if ((${#CLUSTER_PIDS[@]})); then
    _cluster_err "a cluster is already running (call cluster_stop first)"
    return 1
  fi
  for b in munged slurmctld slurmd sinfo squeue; do
    command -v "$b" >/dev/null || { _cluster_err "FAILED: '$b' not found on PATH"; return 1; }
  done
  mkdir -p "$dir" || return 1
  CLUSTER_DIR=$(cd "$dir" && pwd) || return 1
  # munged refuses group/world-writable directories, and warns unless
  # everyone may traverse to its socket.
  chmod 0711 "$CLUSTER_DIR"
  mkdir -p "$CLUSTER_DIR"/{state,spool} || return 1

  host=$(hostname -s)
  user=$(id -un)
  cpus=$(nproc)
  # RealMemory must not exceed what slurmd measures, else the node is
  # drained with "Low RealMemory"; MemTotal is exactly what it measures.
  mem=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo)
  if ! ctld_port=$(_cluster_free_port) || ! slurmd_port=$(_cluster_free_port "$ctld_port"); then
    _cluster_err "FAILED: no free TCP port found"
    return 1
  fi

  # --- munge: private key and socket, so a system munged is irrelevant.
  local key=$CLUSTER_DIR/munge.key sock=$CLUSTER_DIR/munge.socket
  rm -f "$key"
  if ! head -c 1024 /dev/urandom >"$key" || ! chmod 0400 "$key"; then
    _cluster_err "FAILED: cannot create munge key $key"
    return 1
  fi
  _cluster_spawn munged "$(command -v munged)" -F \
    --key-file="$key" --socket="$sock" --pid-file="$CLUSTER_DIR/munged.pid" \
    --log-file="$CLUSTER_DIR/munged.log" --seed-file="$CLUSTER_DIR/munged.seed"
  for ((i = 0; i < 50; i++)); do
    [[ -S $sock ]] && break
    _cluster_alive munged || break
    sleep 0.1
  done
  [[ -S $sock ]] || { _cluster_fail "munged did not create $sock" munged; return 1; }

  # --- slurm.conf.  Sibling config files (cgroup.conf, plugstack.conf,
  # gres.conf...) are looked up next to it, i.e. in the scratch folder.
  cat >"$CLUSTER_DIR/slurm.conf" <<EOF
ClusterName=groundhogtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
# Bind to 127.0.0.1 (SlurmctldHost / NodeAddr) instead of INADDR_ANY.
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$CLUSTER_DIR/state
SlurmdSpoolDir=$CLUSTER_DIR/spool
SlurmctldPidFile=$CLUSTER_DIR/slurmctld.pid
SlurmdPidFile=$CLUSTER_DIR/slurmd.pid
SlurmctldLogFile=$CLUSTER_DIR/slurmctld.log
SlurmdLogFile=$CLUSTER_DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
TmpFS=$CLUSTER_DIR
# No cgroup anywhere: plain /proc process tracking, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobContainerType=job_container/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
KillWait=30
MaxArraySize=1001
MailProg=$(type -P true)
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$CLUSTER_DIR/slurm.conf
  # -c: clear saved state, so a reused folder cannot resurrect old jobs.
  _cluster_spawn slurmctld "$(command -v slurmctld)" -D -c -f "$SLURM_CONF"
  _cluster_spawn slurmd "$(command -v slurmd)" -D -f "$SLURM_CONF"

  local end=$((SECONDS + 30))
  while ((SECONDS < end)); do
    _cluster_alive slurmctld || { _cluster_fail "slurmctld exited" slurmctld; return 1; }
    _cluster_alive slurmd || { _cluster_fail "slurmd exited" slurmd; return 1; }
    state=$(timeout 5 sinfo -h -N -n "$host" -o %T 2>/dev/null) || true
    [[ $state == idle ]] && return 0
    sleep 0.1
  done
  _cluster_err "sinfo: $(timeout 5 sinfo -N -l 2>&1)"
  _cluster_err "--- last lines of $CLUSTER_DIR/slurmctld.out ---"
  tail -n 25 "$CLUSTER_DIR/slurmctld.out" >&2
  _cluster_fail "node $host not idle after 30 s (state '${state:-?}')" slurmd
  return 1
}

# Stop our daemons (and only them), newest first so that slurmd does not lose
# its controller/munge mid-shutdown.  Idempotent, EXIT-trap safe.
cluster_stop() {
  local i name pid n
  # slurmd leaves running jobs' slurmstepd (reparented to init) alive when
  # it stops, so cancel our cluster's jobs first, while slurmctld can.  Even
  # --signal=KILL goes through TERM + KillWait (30 s) before the SIGKILL, so
  # a job that ignores TERM makes this wait that long.
  if ((${#CLUSTER_PIDS[@]})) && _cluster_alive slurmctld &&
    [[ -n $(timeout 5 squeue -h -o %i 2>/dev/null) ]]; then
    timeout 5 scancel --user="$(id -un)" 2>/dev/null || true
    for ((n = 0; n < 80; n++)); do
      [[ -z $(timeout 5 squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.5
    done
    if [[ -n $(timeout 5 squeue -h -o %i 2>/dev/null) ]]; then
      _cluster_err "jobs still not gone 40 s after scancel; their slurmstepd may linger:"
      squeue >&2
    fi
  fi
  for ((i = ${#CLUSTER_PIDS[@]} - 1; i >= 0; i--)); do
    name=${CLUSTER_PIDS[i]%%:*} pid=${CLUSTER_PIDS[i]#*:}
    if _cluster_is "$pid" "$name"; then kill -TERM "$pid" 2>/dev/null || true; fi
    for ((n = 0; n < 50; n++)); do
      _cluster_is "$pid" "$name" || break
      sleep 0.1
    done
    if _cluster_is "$pid" "$name"; then
      _cluster_err "$name (pid $pid) ignored SIGTERM for 5 s, sending SIGKILL"
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true   # reap; its status is of no interest
  done
  CLUSTER_PIDS=()
  return 0
}

# Wait until the queue is empty; on timeout show it and fail.
cluster_wait_idle() {
  local timeout=${1:?usage: cluster_wait_idle TIMEOUT_S} end out
  end=$((SECONDS + timeout))
  while :; do
    out=$(squeue -h 2>&1) && [[ -z $out ]] && return 0
    if ((SECONDS >= end)); then
      _cluster_err "queue not empty after $timeout s:"
      squeue >&2
      return 1
    fi
    sleep 0.5
  done
}

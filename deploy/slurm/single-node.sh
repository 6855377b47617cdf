# A single-node SLURM cluster of this machine, for the scripts beside this file: sourced after
# they set REPO and BIN. Installs Debian's slurm-wlm and munge if missing, writes a slurm.conf into
# a fresh $WORK, starts munged, slurmctld and slurmd by hand (no systemd) and stops them, by PID,
# when the sourcing script exits (keeping $WORK if KEEP_WORK is set). Defines say, fail and poll.
# Needs root.
T0=$SECONDS

say() { printf '[%5ds] %s\n' $((SECONDS - T0)) "$*"; }
fail() {
  say "FAIL: $*"
  exit 1
}
# Polls a condition every 0.2 s for up to $1 seconds.
poll() {
  local limit=$1
  shift
  local end=$((SECONDS + limit))
  until "$@"; do
    [ $SECONDS -lt $end ] || return 1
    sleep 0.2
  done
}

[ "$(id -u)" = 0 ] || fail "needs root (it installs and starts slurm)"
[ -x "$BIN" ] || cargo build --release --locked -p liquidsim
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  say "installing slurm-wlm and munge"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi
say "slurm $(slurmctld -V | awk '{print $2}'), munge $(munged -V | awk '{print $1}' | cut -d- -f2)"

WORK=$(mktemp -d /tmp/liquidsim-slurm.XXXXXX)
PIDS=()
cleanup() {
  local code=$?
  for pid in "${PIDS[@]}"; do
    kill "$pid" 2>/dev/null || true
  done
  for pid in "${PIDS[@]}"; do
    # The daemons end within a second of SIGTERM; wait for each, then make sure.
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ $code -ne 0 ]; then
    for log in "$WORK"/slurmctld.log "$WORK"/slurmd.log; do
      [ -f "$log" ] && { echo "== tail $log"; tail -n 20 "$log"; }
    done
  fi
  [ -n "${KEEP_WORK:-}" ] || rm -rf "$WORK"
  exit $code
}
trap cleanup EXIT

HOST=$(hostname -s)
CPUS=$(nproc)
mkdir -p "$WORK"/state "$WORK"/spool "$WORK"/munge
export SLURM_CONF=$WORK/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=liquidsim-test
SlurmctldHost=$HOST
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=cred_expire=10,socket=$WORK/munge/munge.socket
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# Look at pending jobs every 2 s (default 60 s and 30 s), so a requeued task starts as soon as
# its credential has expired.
SchedulerParameters=sched_interval=2,bf_interval=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$HOST CPUs=$CPUS State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

say "starting munged, slurmctld, slurmd"
# A munged of our own on its own socket, so a machine's running one is left alone.
chmod 755 "$WORK"
chown munge:munge "$WORK"/munge
chmod 755 "$WORK"/munge
runuser -u munge -- /usr/sbin/munged --foreground --socket="$WORK"/munge/munge.socket \
  --pid-file="$WORK"/munge/munged.pid --log-file="$WORK"/munge/munged.log \
  --seed-file="$WORK"/munge/munged.seed >"$WORK"/munged.console 2>&1 &
PIDS+=($!)
munge_up() { munge --socket="$WORK"/munge/munge.socket -n -o /dev/null 2>/dev/null; }
poll 10 munge_up || fail "munged did not start"
slurmctld -D -f "$SLURM_CONF" >"$WORK"/slurmctld.console 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" >"$WORK"/slurmd.console 2>&1 &
PIDS+=($!)
idle() { sinfo -h -o %T 2>/dev/null | grep -qx idle; }
poll 30 idle || fail "the node did not come up idle: $(sinfo 2>&1)"
say "cluster up: $HOST with $CPUS CPUs"

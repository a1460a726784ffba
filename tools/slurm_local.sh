#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for testing `talus sweep --slurm --submit`
# (Debian/Ubuntu: slurm-wlm and munge; no systemd needed: the daemons are started by hand).
#   tools/slurm_local.sh          install what is missing, configure, start; idempotent
#   tools/slurm_local.sh --check  exit 0 if a Slurm controller answers, 1 otherwise
# Needs root for apt-get and the daemons. The node gets every core of the machine and
# `RealMemory` from /proc/meminfo; the partition is `debug`.
set -euo pipefail

# A controller that answers and a node daemon that runs (a job array needs both).
answers() { command -v sinfo >/dev/null 2>&1 && timeout 10 sinfo -h >/dev/null 2>&1; }
if [ "${1:-}" = "--check" ]; then answers && pgrep -x slurmd >/dev/null && exit 0 || exit 1; fi
if answers && pgrep -x slurmd >/dev/null && [ "$(sinfo -h -o %T 2>/dev/null | head -1)" = "idle" ]; then
  echo "slurm_local: Slurm is up"; exit 0
fi

if [ "$(id -u)" != 0 ]; then echo "slurm_local: needs root (apt-get, daemons)" >&2; exit 1; fi
if ! command -v slurmctld >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq slurm-wlm munge >/dev/null
fi

# munge: a key, its directories, the daemon.
mkdir -p /etc/munge /var/log/munge /var/lib/munge /run/munge
if [ ! -s /etc/munge/munge.key ]; then
  dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
fi
chown -R munge:munge /etc/munge /var/log/munge /var/lib/munge /run/munge 2>/dev/null || true
chmod 0700 /etc/munge /var/log/munge /var/lib/munge
chmod 0400 /etc/munge/munge.key
chmod 0755 /run/munge
pgrep -x munged >/dev/null || su -s /bin/sh munge -c munged 2>/dev/null || munged --force

# slurm.conf for one node, this host, all cores.
host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
conf_dir=/etc/slurm
[ -d /etc/slurm-llnl ] && [ ! -d /etc/slurm ] && conf_dir=/etc/slurm-llnl
mkdir -p "$conf_dir" /var/spool/slurmctld /var/spool/slurmd /var/log/slurm
chown -R slurm:slurm /var/spool/slurmctld /var/log/slurm 2>/dev/null || true
cat > "$conf_dir/slurm.conf" <<EOF
ClusterName=talus-local
SlurmctldHost=$host
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmdSpoolDir=/var/spool/slurmd
StateSaveLocation=/var/spool/slurmctld
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
# No cgroup.conf: with proctrack/linuxproc and task/none slurmd needs no cgroups (containers
# often have none; CgroupPlugin=disabled is not known to Slurm 22.05).

pgrep -x slurmctld >/dev/null || slurmctld
pgrep -x slurmd >/dev/null || slurmd
for _ in $(seq 1 30); do
  state=$(sinfo -h -o %T 2>/dev/null | head -1 || true)
  case "$state" in
    idle|mixed|allocated) echo "slurm_local: Slurm is up ($host, $cpus CPUs, partition debug)"; exit 0 ;;
    down*|drain*) scontrol update nodename="$host" state=resume 2>/dev/null || true ;;
  esac
  sleep 1
done
echo "slurm_local: Slurm did not come up; see /var/log/slurm/" >&2
exit 1

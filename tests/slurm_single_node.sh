#!/usr/bin/env bash
# Starts (start) or stops (stop) a single-node Slurm on this Debian 12 machine for the Slurm test:
# munged, slurmctld and slurmd without systemd, no cgroups, no accounting, one node = this machine.
# Needs root; installs Debian's slurmctld, slurmd, slurm-client and munge when they are missing.
set -euo pipefail
case ${1:-} in
  start)
    export DEBIAN_FRONTEND=noninteractive
    command -v slurmctld >/dev/null ||
      apt-get install -y -q --no-install-recommends slurmctld slurmd slurm-client munge >/dev/null
    host=$(hostname -s); cpus=$(nproc); mem=$(( $(awk '/MemTotal/{print $2}' /proc/meminfo) / 1024 - 512 ))
    mkdir -p /run/munge /run/slurm /var/log/slurm /var/lib/slurm/slurmctld /var/lib/slurm/slurmd
    chown munge:munge /run/munge
    chown slurm:slurm /run/slurm /var/log/slurm /var/lib/slurm/slurmctld
    if [[ ! -s /etc/munge/munge.key ]]; then
      mungekey --create 2>/dev/null || dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=128 status=none
      chown munge:munge /etc/munge/munge.key
      chmod 600 /etc/munge/munge.key
    fi
    cat > /etc/slurm/slurm.conf <<CONF
ClusterName=local
SlurmctldHost=$host
SlurmUser=slurm
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MailProg=/bin/true
StateSaveLocation=/var/lib/slurm/slurmctld
SlurmdSpoolDir=/var/lib/slurm/slurmd
SlurmctldPidFile=/run/slurm/slurmctld.pid
SlurmdPidFile=/run/slurm/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
    runuser -u munge -- /usr/sbin/munged
    slurmctld
    slurmd
    for _ in $(seq 1 60); do sinfo -h -o %T 2>/dev/null | grep -q idle && exit 0; sleep 1; done
    echo "slurm did not come up (sinfo: $(sinfo -h -o %T 2>&1))" >&2
    exit 1
    ;;
  stop)
    for f in /run/slurm/slurmd.pid /run/slurm/slurmctld.pid /run/munge/munged.pid; do
      [[ -s $f ]] && kill "$(cat "$f")" 2>/dev/null || true
    done
    sleep 1
    ;;
  *)
    echo "usage: $0 start|stop" >&2
    exit 2
    ;;
esac

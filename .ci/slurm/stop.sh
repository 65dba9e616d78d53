#!/usr/bin/env bash
# Stop the cluster that start.sh started in the folder $1: cancel its jobs, stop
# slurmd, slurmctld and munged (by their pid files), remove the link
# /etc/slurm/slurm.conf if it points into the folder, then remove the folder (kept if
# KEEP_SLURM_STATE=1). Safe to call twice or after a failed start.
set -uo pipefail
state="${1:?usage: stop.sh STATE_DIR}"
[ -d "$state" ] || exit 0
export SLURM_CONF="$state/slurm.conf"
conf=/etc/slurm/slurm.conf
if [ -f "$SLURM_CONF" ] && [ -f "$state/slurmctld.pid" ]; then
    timeout 10 scancel --full --quiet --user "$(id -un)" 2>/dev/null || true
    for _ in $(seq 10); do
        [ -z "$(timeout 5 squeue -h -t R,CG,PD 2>/dev/null)" ] && break
        sleep 1
    done
fi
stop_pid() {   # stop_pid PIDFILE: TERM, wait up to 10 s, then KILL
    local pid
    pid="$(cat "$1" 2>/dev/null)" || return 0
    [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null || return 0
    kill -TERM "$pid" 2>/dev/null
    for _ in $(seq 20); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.5; done
    kill -KILL "$pid" 2>/dev/null || true
}
stop_pid "$state/slurmd.pid"
stop_pid "$state/slurmctld.pid"
stop_pid "$state/munge/munged.pid"
if [ "$(readlink "$conf" 2>/dev/null)" = "$SLURM_CONF" ]; then
    rm -f "$conf"
fi
if [ "${KEEP_SLURM_STATE:-0}" != 1 ]; then
    rm -rf "$state"
fi

#!/usr/bin/env bash
# Render farms: a job split into shards on a scheduler gives the files of one process, byte for
# byte. case_slurm_* starts a one-node Slurm cluster on localhost (munged, slurmctld, slurmd,
# their configuration, state and logs in the case's temporary folder, on free ports), submits a
# job array of `render --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT` and a merge job
# that depends on it, and stops the cluster again; case_gnu_parallel_* does the same with GNU
# parallel. Without the programs (Debian slurm-wlm, munge, parallel: scripts/setup.sh installs
# them) a case exits 77, which ctest reports as skipped, never as passed.
# Usage: farm_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, write_moving_scene
begin_case "$1" "$2"

# skip_without PROGRAM...: exits 77 (ctest's SKIP_RETURN_CODE for cli tests) naming the first
# program that is missing.
skip_without() {
  local program
  for program in "$@"; do
    command -v "$program" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin command -v "$program" >/dev/null 2>&1 || {
      echo "SKIP [$CASE]: $program is not installed (scripts/setup.sh installs it)"
      CASE_RAN=1
      exit 77
    }
  done
}

# the_whole_run: the job (write_moving_scene's four frames) rendered by one process into whole/.
the_whole_run() {
  write_moving_scene
  run render scene.yaml -o whole --quiet
  [ "$rc" -eq 0 ] || fail "one process: exit $rc: $(cat err.txt)"
}

# same_as_whole DIR: DIR holds the frames and the poses.json of whole/, byte for byte.
same_as_whole() {
  local f
  for f in whole/*; do cmp -s "$f" "$1/$(basename "$f")" || fail "$1/$(basename "$f") differs from the one-process render"; done
  [ "$(ls "$1" | grep -c '^frame_')" -eq 4 ] || fail "$1 holds $(ls "$1")"
}

SLURM_DIR=
# stop_cluster: shuts the test's cluster down (slurmctld and slurmd by scontrol, munged by its
# pid), keeping the exit status of the script.
stop_cluster() {
  local status=$?
  if [ -n "$SLURM_DIR" ]; then
    SLURM_CONF=$SLURM_DIR/slurm.conf scontrol shutdown >/dev/null 2>&1
    local pid_file pid
    for pid_file in "$SLURM_DIR/slurmctld.pid" "$SLURM_DIR/slurmd.pid" "$SLURM_DIR/munge/munged.pid"; do
      for _ in $(seq 50); do
        pid=$(cat "$pid_file" 2>/dev/null) || break
        kill -0 "$pid" 2>/dev/null || break
        [ "$pid_file" = "$SLURM_DIR/munge/munged.pid" ] && kill "$pid" 2>/dev/null
        sleep 0.1
      done
    done
    SLURM_DIR=
  fi
  return $status
}

# start_cluster: munged and a one-node Slurm cluster (this host as 127.0.0.1) under
# $TMP/slurm, SLURM_CONF exported; the cluster is stopped when the script exits.
start_cluster() {
  SLURM_DIR=$TMP/slurm
  eval "$(trap -p EXIT | sed "s/^trap -- '/trap -- 'stop_cluster; /")"
  mkdir -p "$SLURM_DIR/munge" "$SLURM_DIR/state" "$SLURM_DIR/spool" && chmod 700 "$SLURM_DIR/munge"
  head -c 1024 /dev/urandom >"$SLURM_DIR/munge.key" && chmod 600 "$SLURM_DIR/munge.key"
  PATH=$PATH:/usr/sbin munged --force --key-file="$SLURM_DIR/munge.key" --socket="$SLURM_DIR/munge/munge.sock" \
    --pid-file="$SLURM_DIR/munge/munged.pid" --log-file="$SLURM_DIR/munge/munged.log" \
    --seed-file="$SLURM_DIR/munge/munged.seed" || fail "munged did not start: $(cat "$SLURM_DIR/munge/munged.log")"
  local port host
  port=$((20000 + RANDOM % 20000))  # and port + 1; another cluster on them is unlikely
  host=$(hostname -s)
  cat >"$SLURM_DIR/slurm.conf" <<CONF
ClusterName=quatcamtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$SLURM_DIR/munge/munge.sock
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/slurmctld.log
SlurmdLogFile=$SLURM_DIR/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
PlugStackConfig=/dev/null
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=quatcam Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$SLURM_DIR/slurm.conf
  PATH=$PATH:/usr/sbin slurmctld -i || fail "slurmctld did not start: $(tail -5 "$SLURM_DIR/slurmctld.log")"
  PATH=$PATH:/usr/sbin slurmd -N "$host" || fail "slurmd did not start: $(tail -5 "$SLURM_DIR/slurmd.log")"
  # Until the node is idle (a hang guard, not a time limit on quatcam: 60 s).
  local _
  for _ in $(seq 600); do
    [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && return 0
    sleep 0.1
  done
  fail "the Slurm node never came up: $(sinfo 2>&1); $(tail -5 "$SLURM_DIR/slurmd.log")"
}

case_slurm_job_array_and_merge_equal_one_render() {
  skip_without munged slurmctld slurmd sbatch scontrol sinfo
  the_whole_run
  start_cluster
  # The recipe of docs/scale-out.md: an array of N shards, then a merge job after all of them.
  local n=3 array
  array=$(sbatch --parsable --array=0-$((n - 1)) --chdir="$TMP" -o "$TMP/slurm-%A_%a.out" \
    --wrap "'$QUATCAM' render scene.yaml -o out --quiet --shard \$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT") ||
    fail "sbatch of the array failed: $array"
  sbatch --wait --parsable --dependency=afterok:"$array" --chdir="$TMP" -o "$TMP/slurm-merge.out" \
    --wrap "'$QUATCAM' poses --merge out/poses.shard-*-of-$n.json -o out/poses.json" >merge_job.txt ||
    fail "the merge job failed: $(cat "$TMP"/slurm-*.out 2>/dev/null)"
  [ "$(cat "$TMP"/slurm-merge.out)" = out/poses.json ] || fail "merge job printed: $(cat "$TMP"/slurm-merge.out)"
  for k in 0 1 2; do [ -f "out/poses.shard-$k-of-$n.json" ] || fail "task $k left no poses file: $(cat "$TMP"/slurm-*.out)"; done
  same_as_whole out
}

case_gnu_parallel_shards_and_merge_equal_one_render() {
  skip_without parallel
  the_whole_run
  local n=3
  parallel --will-cite --halt now,fail=1 "'$QUATCAM'" render scene.yaml -o out --quiet --shard {}/$n ::: $(seq 0 $((n - 1))) ||
    fail "parallel: exit $?"
  run poses --merge out/poses.shard-*-of-$n.json -o out/poses.json
  [ "$rc" -eq 0 ] || fail "merge: exit $rc: $(cat err.txt)"
  same_as_whole out
}

run_case

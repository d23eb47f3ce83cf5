#!/bin/bash
# One frame on a Slurm allocation: the coordinator on the first task, a
# bdlc-worker on each other task, a journal so that a requeued job resumes.
#
#   sbatch [slurm options] deploy/slurm/render-frame.sbatch OUT.exr [bdlc render options...]
#   e.g. sbatch -N4 --ntasks-per-node=1 -c 32 deploy/slurm/render-frame.sbatch frame.exr -c configs/paper.yaml
#
# Needs a directory every node sees (the job directory, default
# $SLURM_SUBMIT_DIR/bdlc-job-$SLURM_JOB_ID; BDLC_JOB_DIR overrides): it holds
# the token (mode 600), the coordinator's address and the journal. The scene
# travels over the wire; workers need no scene files. bdlc and bdlc-worker
# are taken from BDLC_BIN_DIR, else PATH, else the build tree beside this
# script (build/release). Ahead of the time limit Slurm sends USR1: the
# coordinator stops cleanly, the job is requeued and resumes from its
# journal. Exit code: the coordinator's (0: OUT.exr written).
#SBATCH --job-name=bdlc-frame
#SBATCH --ntasks=3
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

out=${1:?usage: sbatch render-frame.sbatch OUT.exr [bdlc render options...]}
shift

# Slurm runs a copy of this script from its spool: find the original.
script=$(scontrol show job -o "$SLURM_JOB_ID" | sed -n 's/.* Command=\([^ ]*\).*/\1/p')
find_exe() {
  local name=$1 dir
  for dir in "${BDLC_BIN_DIR:-}" $(dirname "$(command -v "$name" 2>/dev/null || echo /nonexistent/x)") \
             "$(dirname "$script")/../../build/release/coordinator" \
             "$(dirname "$script")/../../build/release/worker"; do
    [[ -n $dir && -x $dir/$name ]] && { echo "$dir/$name"; return; }
  done
  echo "render-frame: $name not found (set BDLC_BIN_DIR or put it on PATH)" >&2
  exit 1
}
bdlc=$(find_exe bdlc)
worker=$(find_exe bdlc-worker)

job_dir=${BDLC_JOB_DIR:-$SLURM_SUBMIT_DIR/bdlc-job-$SLURM_JOB_ID}
mkdir -p "$job_dir"
umask 077
token=$job_dir/token
[[ -s $token ]] || head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' >"$token"
rm -f "$job_dir/address"
resume=()
[[ -s $job_dir/journal/tiles.journal ]] && resume=(--resume)

# The coordinator listens on every interface of the first node; workers
# reach it at that node's address as Slurm knows it.
first=$(scontrol show hostnames "$SLURM_JOB_NODELIST" | head -1)
host=${BDLC_COORDINATOR_HOST:-$(scontrol show node -o "$first" | sed -n 's/.* NodeAddr=\([^ ]*\).*/\1/p')}
srun --ntasks=1 --nodes=1 --relative=0 --overlap --kill-on-bad-exit=0 \
  "$bdlc" coordinator "$@" -o "$out" --listen 0.0.0.0:0 --token-file "$token" \
  --address-file "$job_dir/address" --journal "$job_dir/journal" "${resume[@]}" &
coordinator=$!

interrupted=0
on_usr1() {
  interrupted=1
  # The coordinator's step is step 0: it flushes nothing (every tile is
  # journalled already) and exits 75.
  scancel --signal=USR1 "$SLURM_JOB_ID.0" 2>/dev/null || true
}
trap on_usr1 USR1

for _ in $(seq 1200); do  # up to 10 minutes to build the frame's shared data
  [[ -s $job_dir/address ]] && break
  kill -0 "$coordinator" 2>/dev/null || break
  sleep 0.5
done
if [[ ! -s $job_dir/address ]]; then
  wait "$coordinator" || exit $?
  echo "render-frame: the coordinator exited without serving" >&2
  exit 1
fi
port=$(sed 's/.*://' "$job_dir/address")
workers=$((SLURM_NTASKS - 1))
if (( workers > 0 )); then
  srun --ntasks="$workers" --overlap --kill-on-bad-exit=0 \
    "$worker" --coordinator "$host:$port" --token-file "$token" \
    --threads "${SLURM_CPUS_PER_TASK:-0}" --cache "${BDLC_CACHE:-/tmp/bdlc-cache-$(id -u)}" &
  workers_step=$!
fi

status=0
# `wait` returns early when USR1 arrives: wait again for the coordinator.
while true; do
  wait "$coordinator" && status=0 || status=$?
  kill -0 "$coordinator" 2>/dev/null || break
done
if (( interrupted )) || (( status == 75 )); then
  echo "render-frame: stopped before the time limit; requeueing to resume from $job_dir/journal" >&2
  scontrol requeue "$SLURM_JOB_ID" || true
  exit 0
fi
[[ -n ${workers_step:-} ]] && { wait "$workers_step" || true; }
exit "$status"

#!/usr/bin/env bash
# A study over a Slurm job array: each array task evaluates one shard of the
# study into its own database, and a merge job, started only once every
# shard has ended, joins them (docs/sweep.md §Shards). Submit it from the
# checkout, with the study and the shard count as arguments:
#
#   scripts/slurm-array.sh studies/baseline-lhs.json 16 [results-dir]
#
# It submits two jobs and prints their ids. When a shard dies (node failure,
# time limit), the merge lists the cases no shard has, by shard, and exits 4;
# resubmit that task alone (sbatch --array=7 ..., or run the line printed
# below) and merge again: a shard resumes from what it committed, and merging
# a shard a second time changes nothing. The merge exits 3 when every case is
# merged and some failed (their reason codes are in the database).
#
# SSSP (default: build/sssp of this checkout) and SSSP_CPUS_PER_TASK (default
# 16, the cores of one node) set the program and each task's threads. Adapt
# the sbatch options below (partition, time, account) to your site. Other
# schedulers work the same way: PBS `qsub -J 1-N` with PBS_ARRAY_INDEX,
# HTCondor `queue N` with $(Process)+1, then a dependent merge.
set -euo pipefail

study="${1:?usage: scripts/slurm-array.sh STUDY.json SHARDS [RESULTS-DIR]}"
shards="${2:?usage: scripts/slurm-array.sh STUDY.json SHARDS [RESULTS-DIR]}"
out="${3:-results}"
sssp="${SSSP:-$(cd "$(dirname "$0")/.." && pwd)/build/sssp}"
cpus="${SSSP_CPUS_PER_TASK:-16}"
mkdir -p "$out"

# 1. The shards: array tasks 1..N, each on one node's cores. A shard's cases
#    are those whose case index i has i mod N = I - 1 (a stable partition:
#    the same cases whichever node or attempt runs it).
array_job=$(sbatch --parsable \
  --job-name=sssp-shard \
  --array="1-${shards}" \
  --nodes=1 --ntasks=1 --cpus-per-task="${cpus}" \
  --time=12:00:00 \
  --output="${out}/shard-%a.log" \
  --wrap="\"${sssp}\" study run \"${study}\" --shard \${SLURM_ARRAY_TASK_ID}/${shards} \
--threads \${SLURM_CPUS_PER_TASK} --db \"${out}/shard-\${SLURM_ARRAY_TASK_ID}.sqlite\"")

# 2. The merge, once every array task has ended however it ended (afterany,
#    not afterok: a task that exits 3 because some case failed is a complete
#    shard). It checks that every shard holds the same study and engine
#    version, copies each case once, and lists the cases of shards that died.
merge_job=$(sbatch --parsable \
  --job-name=sssp-merge \
  --dependency="afterany:${array_job}" \
  --nodes=1 --ntasks=1 --cpus-per-task=1 \
  --time=1:00:00 \
  --output="${out}/merge.log" \
  --wrap="\"${sssp}\" db merge \"${out}/results.sqlite\" \"${out}\"/shard-*.sqlite")

echo "shards: job ${array_job} (tasks 1-${shards}), merge: job ${merge_job}"
echo "a dead shard I: sbatch --array=I ... as above, then: ${sssp} db merge ${out}/results.sqlite ${out}/shard-*.sqlite"

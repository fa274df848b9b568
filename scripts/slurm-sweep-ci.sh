#!/usr/bin/env bash
# CI, after the test suite: the reduced validity sweep run as a 4-task job array on a real single-node Slurm
# cluster on localhost (scripts/slurm-cluster.sh), merged by the dependent job, and compared with the same sweep
# run unsharded: the two points.csv must be the same except the wall_s column. Runs as root.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="$PWD/target/release/helistab"
[[ -x "$bin" ]] || cargo build --release
sweep="$PWD/scenarios/sweeps/ci/quasi_static_validity.toml"
work="$(mktemp -d /tmp/helistab-slurm.XXXXXX)"
# munged runs as the munge user and keeps its socket under here.
chmod 755 "$work"
trap 'scripts/slurm-cluster.sh stop "$work/cluster" >/dev/null 2>&1 || true' EXIT

SLURM_CONF="$(scripts/slurm-cluster.sh start "$work/cluster" | tail -n 1)"
export SLURM_CONF
"$bin" sweep "$sweep" --out "$work/unsharded" --jobs 2 >/dev/null
"$bin" sweep slurm "$sweep" --tasks 4 --out "$work/array"
submitted="$(bash "$work/array/slurm/submit.sh")"
echo "$submitted"
merge_job="${submitted##* }"

# The merge job ends after every array task has; squeue forgets a job a few minutes after it ends.
deadline=$((SECONDS + 600))
while squeue -h -j "$merge_job" 2>/dev/null | grep -q .; do
    if ((SECONDS > deadline)); then
        echo "slurm-sweep-ci: the merge job $merge_job did not finish within 600 s" >&2
        squeue >&2 || true
        exit 1
    fi
    sleep 2
done
if [[ ! -f "$work/array/points.csv" ]]; then
    echo "slurm-sweep-ci: no merged points.csv; the jobs' logs:" >&2
    cat "$work/array/slurm/"*.log >&2 || true
    exit 1
fi
without_wall() {
    python3 -c 'import csv, sys
for row in csv.reader(open(sys.argv[1])):
    print(row[:-1])' "$1"
}
if ! diff <(without_wall "$work/unsharded/points.csv") <(without_wall "$work/array/points.csv"); then
    echo "slurm-sweep-ci: the job array's merged points differ from the unsharded run's" >&2
    exit 1
fi
echo "slurm-sweep-ci: 4-task array merged; points.csv equals the unsharded run's ($(($(wc -l <"$work/array/points.csv") - 1)) points)"
rm -rf "$work/unsharded" "$work/array"

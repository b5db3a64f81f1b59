#!/usr/bin/env bash
# Distributed evolution on this machine: N sim_node workers and the evolution node.
#
#   launch_scripts/distributed_evolution.sh [-n WORKERS] [-t THREADS] EXPERIMENT.toml [EVOLVE FLAGS...]
#
# Starts WORKERS (default 2) `sim_node --worker` processes of THREADS episode threads
# each (default 1), then `evolution_node evolve EXPERIMENT.toml --workers dds` with
# any further flags (e.g. --set ea.population=48); the log equals an in-process
# run's. Workers on other machines join by running `sim_node --worker` on the same
# ROS_DOMAIN_ID. On exit (normal, error, Ctrl-C) the workers are stopped.
#
# Binaries: $SIM_NODE and $EVOLUTION_NODE if set, else target/release/ then
# target/debug/ of the workspace (build first: cargo build --release).
# Set ROS_DOMAIN_ID to keep it apart from other DDS traffic on the local network.
# -h prints this text.
set -euo pipefail

usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; }
workers=2
threads=1
while getopts "n:t:h" option; do
  case $option in
    n) workers=$OPTARG ;;
    t) threads=$OPTARG ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [ $# -lt 1 ]; then
  usage >&2
  exit 2
fi
experiment=$1
shift

root=$(cd "$(dirname "$0")/.." && pwd)
find_binary() {
  for profile in release debug; do
    if [ -x "$root/target/$profile/$1" ]; then
      echo "$root/target/$profile/$1"
      return
    fi
  done
  echo "$1: not built (cargo build --release -p $1)" >&2
  exit 1
}
sim_node=${SIM_NODE:-$(find_binary sim_node)}
evolution_node=${EVOLUTION_NODE:-$(find_binary evolution_node)}

pids=()
stop_workers() {
  for pid in "${pids[@]}"; do
    kill -TERM "$pid" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    wait "$pid" 2>/dev/null || true
  done
}
trap stop_workers EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

for i in $(seq 0 $((workers - 1))); do
  "$sim_node" --worker --name "sim_worker_$$_$i" --threads "$threads" &
  pids+=($!)
done

"$evolution_node" evolve "$experiment" --workers dds "$@"

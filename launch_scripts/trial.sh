#!/usr/bin/env bash
# A post-evaluation trial as 1 + S processes over DDS, in lockstep:
# sim_node plus one controller_node per robot.
#
#   launch_scripts/trial.sh --robots S --seed N GENOME [GENOME2]
#
# One genome: a homogeneous (generalist) team. Two genomes: a specialist team,
# robots 0..S/2-1 run GENOME (the dropper), robots S/2..S-1 run GENOME2 (the
# collector). Prints the deliveries. Extra sim_node flags go after `--`
# (e.g. `-- --bag trial.mcap --ticks 100`). Binaries: $BIN_DIR (default
# target/release, built with `cargo build --release -p sim_node -p controller_node`).
# Set ROS_DOMAIN_ID to keep trials apart; on this project's machines run it inside
# ../shared/netns. Every child is stopped (SIGTERM) when the script exits.
set -euo pipefail

robots=2
seed=0
genomes=()
sim_extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --) shift; sim_extra=("$@"); break ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) genomes+=("$1"); shift ;;
  esac
done
if [ ${#genomes[@]} -lt 1 ] || [ ${#genomes[@]} -gt 2 ]; then
  echo "trial.sh: give one genome (homogeneous team) or two (dropper, collector)" >&2
  exit 2
fi
if [ ${#genomes[@]} -eq 2 ] && [ $((robots % 2)) -ne 0 ]; then
  echo "trial.sh: a specialist team needs an even number of robots" >&2
  exit 2
fi

here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BIN_DIR:-$here/target/release}"
children=()
cleanup() {
  for pid in "${children[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT INT TERM

for ((i = 0; i < robots; i++)); do
  genome="${genomes[0]}"
  if [ ${#genomes[@]} -eq 2 ] && [ "$i" -ge $((robots / 2)) ]; then
    genome="${genomes[1]}"
  fi
  "$bin/controller_node" --genome "$genome" --ros-args -r "__ns:=/footbot_$i" &
  children+=($!)
done

"$bin/sim_node" --robots "$robots" --seed "$seed" "${sim_extra[@]}"

#!/usr/bin/env bash
# A post-evaluation trial as 1 + S processes over DDS, in lockstep:
# sim_node plus one controller_node per robot.
#
#   launch_scripts/trial.sh [--episode-seed N] [--trial-id T] TEAM_DIR
#   launch_scripts/trial.sh --robots S [--episode-seed N] [--trial-id T] GENOME
#
# TEAM_DIR holds robot_<i>.genome for i = 0..S-1, as `evolution_node extract-team`
# writes it (which robots are droppers and which collectors is decided there, once);
# robot i runs robot_<i>.genome. One GENOME file: a homogeneous team of S robots.
# N is the episode seed (--seed is an alias; default 0, as for sim_node and
# foraging-episode). Prints the deliveries. Extra sim_node flags go after `--`
# (e.g. `-- --bag trial.mcap --ticks 100`). Binaries: $BIN_DIR (default
# target/release, built with `cargo build --release -p sim_node -p controller_node`).
# T is the trial id every sensors message and command carries (default: N), so
# that trials sharing a DDS domain (DDS finds its peers by multicast on the local
# network) ignore each other: two trials of one seed at once need two trial ids,
# or two ROS_DOMAIN_IDs. Every child is stopped (SIGTERM) when the script exits.
set -euo pipefail

robots=
seed=0
trial_id=
team=
sim_extra=()
usage() { echo "trial.sh: $1 (see trial.sh --help)" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --episode-seed|--seed) seed="$2"; shift 2 ;;
    --trial-id) trial_id="$2"; shift 2 ;;
    --) shift; sim_extra=("$@"); break ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
    -*) usage "unknown option $1" ;;
    *) [ -z "$team" ] || usage "give one team directory or one genome file"; team="$1"; shift ;;
  esac
done
[ -n "$team" ] || usage "give a team directory or a genome file"
genomes=()
if [ -d "$team" ]; then
  [ -z "$robots" ] || usage "--robots is the number of robot_<i>.genome files in $team"
  for file in "$team"/robot_*.genome; do
    [ -e "$file" ] || continue
    name=${file##*/}; i=${name#robot_}; i=${i%.genome}
    [[ $i =~ ^(0|[1-9][0-9]*)$ ]] \
      || usage "$team holds $name, which is not a robot's file name: robot i's is robot_<i>.genome, i without leading zeros; rename it"
  done
  n=$(find "$team" -maxdepth 1 -name 'robot_*.genome' | wc -l)
  [ "$n" -ge 1 ] || usage "$team holds no robot_<i>.genome (write it with evolution_node extract-team)"
  for ((i = 0; i < n; i++)); do
    [ -f "$team/robot_$i.genome" ] || usage "$team has $n genome files but no robot_$i.genome"
    genomes+=("$team/robot_$i.genome")
  done
  robots=$n
elif [ -f "$team" ]; then
  robots="${robots:-2}"
  [[ "$robots" =~ ^[1-9][0-9]*$ ]] || usage "--robots must be a positive number, got $robots"
  for ((i = 0; i < robots; i++)); do genomes+=("$team"); done
else
  usage "no such team directory or genome file: $team"
fi

trial_id="${trial_id:-$seed}"
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BIN_DIR:-$here/target/release}"
children=()
cleanup() {
  for pid in "${children[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT INT TERM

for ((i = 0; i < robots; i++)); do
  "$bin/controller_node" --genome "${genomes[$i]}" --trial-id "$trial_id" --ros-args -r "__ns:=/footbot_$i" &
  children+=($!)
done

"$bin/sim_node" --robots "$robots" --episode-seed "$seed" --trial-id "$trial_id" "${sim_extra[@]}"

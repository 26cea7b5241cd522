#!/bin/bash
# The convergence study of docs/collapse.md: the clustered points of the paper's 2D system
# (N = 6400, nu = 0.0578) cooled to tau = 1000 for a ladder of the collapse regulariser and
# several seeds; each run appends its state at tau = 10, 100 and 1000 to OUT/POINT.jsonl
# (tools/collapse_probe --summary). Summarise with scripts/collapse_study.py OUT.
# Usage: scripts/collapse_study.sh OUT [SEEDS] [RUNGS] [POINTS]
#   SEEDS  e.g. "1 2 3 4 5 6 7 8"; RUNGS UNITS:TC[:TC_SPEED], e.g.
#          "collision_time:1e-2:0.1 collision_time:1e-3:0.1 time:1e-2"
#   POINTS among r0.6-well r0.6-hard r0.6-shoulder r0.8-well
set -euo pipefail
out=${1:?usage: collapse_study.sh OUT [SEEDS] [RUNGS] [POINTS]}
seeds=${2:-"1 2 3 4 5 6 7 8"}
rungs=${3:-"collision_time:1e-2 collision_time:1e-3"}
points=${4:-"r0.6-well r0.6-hard r0.6-shoulder r0.8-well"}
root=$(cd "$(dirname "$0")/.." && pwd)
probe=${FREECOOL_PROBE:-$root/build/tools/collapse_probe}
mkdir -p "$out"
for point in $points; do
  case $point in
    r0.6-well) set_point="--set system.restitution=0.6 --set potential.phi=-1e-4" ;;
    r0.6-hard) set_point="--set system.restitution=0.6 --set potential.phi=0.0" ;;
    r0.6-shoulder) set_point="--set system.restitution=0.6 --set potential.phi=1e-5" ;;
    r0.8-well) set_point="--set system.restitution=0.8 --set potential.phi=-1e-3" ;;
    *) echo "unknown point $point" >&2; exit 2 ;;
  esac
  for rung in $rungs; do
    IFS=: read -r units tc speed <<< "$rung"
    speed=${speed:-0}
    for seed in $seeds; do
      # shellcheck disable=SC2086
      "$probe" "$root/cases/paper/clusters-attractive-r0.6.toml" $set_point \
        --set preparation.seed="$seed" --set run.tc_units="\"$units\"" --set run.tc="$tc" \
        --set run.tc_speed="$speed" \
        --wall-stop "${FREECOOL_STUDY_WALL:-3000}" --summary "$out/$point.jsonl" > "$out/$point-$units-$tc-$speed-$seed.log"
    done
  done
done

#!/bin/bash
# Speed of the working tree's engine against the engine of git revision REV, in one process
# (alternating segments from one prepared state; see ab_engine.cpp). This VM's host swings
# by 20-30% over minutes, so separate runs of two binaries cannot resolve a few per cent.
#   bench/particles/ab_engine.sh REV D N nu r phi width SEGMENTS POPS [WARM_UP_POPS]
# e.g. bench/particles/ab_engine.sh HEAD~1 2 6400 0.0578 0.99 -0.001 1.5 10 1000000 35000000
# (the paper's case (a) in its clustered phase). Uses build-native (FREECOOL_AB_BUILD to
# change it), which must have been configured; the old engine is compiled with the same flags.
set -euo pipefail
if [ $# -lt 9 ]; then sed -n '2,8p' "$0"; exit 2; fi
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
build=${FREECOOL_AB_BUILD:-$root/build-native}
rev=$1
shift
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/old" > /dev/null 2>&1 || true; rm -rf "$work"' EXIT
git -C "$root" worktree add --detach "$work/old" "$rev" > /dev/null 2>&1
flags="-O3 -DNDEBUG -march=native -ffp-contract=off -std=c++20 -DFMT_SHARED"
g++ $flags -I"$work/old" -c "$root/bench/particles/ab_old_engine.cpp" -o "$work/old.o"
cmake --build "$build" --target freecool_particles freecool_core > /dev/null
g++ $flags -I"$root" -I"$build/core/generated" -c "$root/bench/particles/ab_engine.cpp" \
  -o "$work/driver.o"
g++ "$work/driver.o" "$work/old.o" -o "$work/ab_engine" "$build/particles/libfreecool_particles.a" \
  "$build/core/libfreecool_core.a" -lfmt -ltomlplusplus
"$work/ab_engine" "$@"

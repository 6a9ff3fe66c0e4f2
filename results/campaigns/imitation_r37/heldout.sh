#!/bin/sh
# Round 37's held-out flights (PROTOCOL.md: flown only if the candidate is chosen), from the
# repository root:
#   sh results/campaigns/imitation_r37/heldout.sh LANE
# All 12 held-out designs, seed 0's and seed 1's 32 starts, 365 d, single-threaded, each
# behind campaigns.flights.generalist_flight's spec for the shipped generalist when they
# started (07: the polar class's cap at strategy 2's p95 peak, 37.1, plus 2; 04, 05, 08,
# 10 behind chi 45; the rest behind strategy 2's fastest stable chi). 10, the design this
# round is for, first on both lanes, then 07 and 05.
set -e
export NUMBA_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
S=results/agents/candidates/ppo-dagger37r1-seed0
OUT=results/campaigns/imitation_r37/heldout
spec() { case "$1" in 07) echo "cap:39.1:shield:45:$S" ;;
                      01) echo "equator:45:shield:40:$S" ;;
                      02|03) echo "equator:45:shield:16:$S" ;;
                      04|05|08|10) echo "equator:45:shield:45:$S" ;;
                      06) echo "equator:45:shield:25:$S" ;;
                      09|11|12) echo "equator:45:shield:12:$S" ;; esac; }
fly() { seed=$1; n=$2; name=heldout_s${seed}_d37_$n
  edt-gym evaluate "$(spec "$n")" --designs "$n" -k 32 --seed "$seed" \
      --max-days 365 --chunk-size 8 --executor inline --no-figures --quiet --resume \
      --name "$name" --out "$OUT/$name"; }
case "$1" in
1) for job in 0:10 0:07 0:05 1:04 0:01 1:02 0:03 1:09 0:11 1:12 0:06 1:08; do
     fly "${job%%:*}" "${job##*:}"; done ;;
2) for job in 1:10 1:07 1:05 0:04 1:01 0:02 1:03 0:09 1:11 0:12 1:06 0:08; do
     fly "${job%%:*}" "${job##*:}"; done ;;
*) echo "LANE = $1; valid: 1 or 2" >&2; exit 2 ;;
esac

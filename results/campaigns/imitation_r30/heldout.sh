#!/bin/sh
# Round 30's held-out flights (PROTOCOL.md: flown only if the candidate is chosen), from the
# repository root:
#   sh results/campaigns/imitation_r30/heldout.sh LANE
#   ROUND=31 STUDENT=runs/imitation/dagger31/ppo-dagger31r1-seed0 sh .../heldout.sh LANE
# All 12 held-out designs, seed 0's and seed 1's 32 starts, 365 d, single-threaded; 07
# behind chi 45 (the polar class), the shipped flight's limits elsewhere. The two lanes
# split the 24 campaigns by round 25's wall times, 07 first on both.
set -e
export NUMBA_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
R=${ROUND:-30}
S=${STUDENT:-runs/imitation/dagger30/ppo-dagger30r0-seed0}
OUT=results/campaigns/imitation_r$R/heldout
limit() { case "$1" in 01) echo 40 ;; 02|03) echo 16 ;; 04|05|07|08|10) echo 45 ;;
                       06) echo 25 ;; 09|11|12) echo 12 ;; esac; }
fly() { seed=$1; n=$2; name=heldout_s${seed}_d${R}_$n
  edt-gym evaluate "equator:45:shield:$(limit "$n"):$S" --designs "$n" -k 32 --seed "$seed" \
      --max-days 365 --chunk-size 8 --executor inline --no-figures --quiet --resume \
      --name "$name" --out "$OUT/$name"; }
case "$1" in
1) for job in 0:07 1:08 0:06 1:05 0:03 0:04 0:10 1:09 0:01 1:02 0:11 1:12; do
     fly "${job%%:*}" "${job##*:}"; done ;;
2) for job in 1:07 1:06 0:08 0:05 1:04 1:03 1:10 0:09 1:01 0:02 1:11 0:12; do
     fly "${job%%:*}" "${job##*:}"; done ;;
*) echo "LANE = $1; valid: 1 or 2" >&2; exit 2 ;;
esac

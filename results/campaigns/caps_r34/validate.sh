#!/bin/sh
# Round 34's flights (PROTOCOL.md), from the repository root:
#   sh results/campaigns/caps_r34/validate.sh LANE        # 1: caps 30 and 40; 2: 35 and 45
#   CAP=35 sh results/campaigns/caps_r34/validate.sh heldout LANE   # held-out 07 behind CAP
# Single-threaded; validation K = 8, seed 1, 200 d on the polar validation designs 10-13;
# held-out 07 K = 32, 365 d, seed 0 on lane 1 and seed 1 on lane 2.
set -e
export NUMBA_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
AGENT=results/agents/generalist31
OUT=results/campaigns/caps_r34
val() { cap=$1; edt-gym evaluate "cap:$cap:shield:45:$AGENT" --design-set validation-polar \
    --designs 10 11 12 13 -k 8 --seed 1 --max-days 200 --chunk-size 8 --executor inline \
    --no-figures --quiet --resume --name "val34_cap$cap" --out "$OUT/validation/val34_cap$cap"; }
held() { seed=$1; name=heldout_s${seed}_cap${CAP}_07
  edt-gym evaluate "cap:$CAP:shield:45:$AGENT" --designs 07 -k 32 --seed "$seed" \
      --max-days 365 --chunk-size 8 --executor inline --no-figures --quiet --resume \
      --name "$name" --out "$OUT/heldout/$name"; }
case "$1" in
1) val 30; val 40 ;;
2) val 35; val 45 ;;
heldout) [ -n "$CAP" ] || { echo "CAP is unset; the cap PROTOCOL.md's rule chose" >&2; exit 2; }
         case "$2" in 1) held 0 ;; 2) held 1 ;;
                      *) echo "LANE = $2; valid: 1 or 2" >&2; exit 2 ;; esac ;;
*) echo "LANE = $1; valid: 1, 2 or heldout" >&2; exit 2 ;;
esac

#!/bin/sh
# Round 35's flights (PROTOCOL.md), from the repository root:
#   sh results/campaigns/equator_r35/validate.sh LANE            # 1: caps 45, 50; 2: 55, 60
#   CAP=50 sh results/campaigns/equator_r35/validate.sh heldout LANE   # held-out 05, 10
# Single-threaded. Validation: 03 (validation set) and 07-09 (equatorial validation set),
# K = 8 from seed 1's and from seed 3's starts, 200 d. Held-out: 05 and 10, K = 32, 365 d,
# seed 0 on lane 1 and seed 1 on lane 2.
set -e
export NUMBA_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
AGENT=results/agents/generalist31
OUT=results/campaigns/equator_r35
run() { out=$1; name=$2; shift 2; edt-gym evaluate "$@" --executor inline --no-figures \
    --quiet --resume --name "$name" --out "$OUT/$out/$name"; }
val() { cap=$1; seed=$2
  run validation "val35_cap${cap}_s${seed}_03" "equator:$cap:shield:45:$AGENT" \
      --design-set validation --designs 03 -k 8 --seed "$seed" --max-days 200 --chunk-size 8
  run validation "val35_cap${cap}_s${seed}_eq" "equator:$cap:shield:45:$AGENT" \
      --design-set validation-equatorial --designs 07 08 09 -k 8 --seed "$seed" \
      --max-days 200 --chunk-size 8; }
held() { seed=$1
  for n in 10 05; do
    run heldout "heldout_s${seed}_cap${CAP}_$n" "equator:$CAP:shield:45:$AGENT" --designs "$n" \
        -k 32 --seed "$seed" --max-days 365 --chunk-size 8; done; }
case "$1" in
1) val 45 1; val 45 3; val 50 1; val 50 3 ;;
2) val 55 1; val 55 3; val 60 1; val 60 3 ;;
heldout) [ -n "$CAP" ] || { echo "CAP is unset; the cap PROTOCOL.md's rule chose" >&2; exit 2; }
         case "$2" in 1) held 0 ;; 2) held 1 ;;
                      *) echo "LANE = $2; valid: 1 or 2" >&2; exit 2 ;; esac ;;
*) echo "LANE = $1; valid: 1, 2 or heldout" >&2; exit 2 ;;
esac

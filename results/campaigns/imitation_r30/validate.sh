#!/bin/sh
# Round 30's validation flights (PROTOCOL.md, (a) and (b)), from the repository root:
#   sh results/campaigns/imitation_r30/validate.sh LANE
#   ROUND=31 STUDENT=runs/imitation/dagger31/ppo-dagger31r1-seed0 sh .../validate.sh LANE
# LANE 1 flies (a), the chi 12/25 cases and the exploration, LANE 2 the chi 45 cases, so
# that two lanes share the round; both single-threaded, K = 8, seed 1, 200 d.
set -e
export NUMBA_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
R=${ROUND:-30}
S=${STUDENT:-runs/imitation/dagger30/ppo-dagger30r0-seed0}
OUT=results/campaigns/imitation_r$R/sources
run() { name=$1; shift; edt-gym evaluate "$@" -k 8 --seed 1 --max-days 200 --executor inline \
    --no-figures --quiet --resume --name "$name" --out "$OUT/$name"; }
case "$1" in
1)
  run val${R}_polar equator:45:shield:45:$S --design-set validation-polar --designs 10 11 12 13 \
      --chunk-size 8
  run val${R}_chi12 equator:45:shield:12:$S --design-set validation --designs 06 --chunk-size 16
  run val${R}_chi25 equator:45:shield:25:$S --design-set validation --designs 01 04 --chunk-size 16
  # The exploration (PROTOCOL.md; chooses nothing) last, on the shorter lane.
  if [ "$R" = 30 ]; then
    python results/campaigns/imitation_r30/explorations/explore_campaign.py "$S"
  else
    python results/campaigns/imitation_r30/explorations/explore_campaign.py "$S" \
        "results/campaigns/imitation_r$R/explorations/explore"
  fi
  ;;
2)
  run val${R}_chi45 equator:45:shield:45:$S --design-set validation --designs 02 03 05 \
      --chunk-size 16
  run val${R}_chi45e equator:45:shield:45:$S --design-set validation-equatorial \
      --designs 07 08 09 --chunk-size 16
  run val${R}_paper equator:45:shield:45:$S --inclinations 44 65 --paper-validation \
      --chunk-size 16
  ;;
*) echo "LANE = $1; valid: 1 or 2" >&2; exit 2 ;;
esac

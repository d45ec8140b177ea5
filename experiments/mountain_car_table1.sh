#!/usr/bin/env bash
# Reproduces the paper's Table I and Figure 1 on Mountain Car (MC2D -> MC3D):
#   D_source: the MC2D agent trained for 100 episodes while recorded; D_target: 50 random MC3D
#   episodes; the MC3D transition networks by grid search with 5-fold CV; then GAME (pop 10,
#   p_c 0.8, p_m 0.14, fusion, tournament 4, top-1), GAME-RMHC and MASTER, 10 trials of 240 FEs.
# Writes OUT/table1.md (beside the paper's figures), OUT/figure1.png (best fitness vs FEs, mean
# over trials), and every intermediate file (datasets, models, search JSON).
# Usage: experiments/mountain_car_table1.sh [--out results/table1] [--seed 1] [--trials 10]
#        [--grid grid.json] [--threads N]        (needs a built build/game: tools/build)
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/table1; seed=1; trials=10; grid=(); threads=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --trials) trials="$2"; shift 2 ;;
    --grid) grid=(--grid "$2"); shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "mountain_car_table1: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
game=(build/game --seed "$seed" --threads "$threads")
[ -x build/game ] || { echo "mountain_car_table1: build/game is missing: run tools/build first" >&2; exit 2; }
mkdir -p "$out"
start=$(date +%s)

"${game[@]}" data collect --env mc2d --episodes 100 --train --out "$out/d_source.pt" --save-agent "$out/mc2d.agent" > "$out/d_source.json"
"${game[@]}" data collect --env mc3d --episodes 50 --random --out "$out/d_target.pt" > "$out/d_target.json"
"${game[@]}" models train --data "$out/d_target.pt" --out "$out/models.pt" "${grid[@]}" > "$out/models.json"
"${game[@]}" fitness --models "$out/models.pt" --source "$out/d_source.pt" \
  --mapping "x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right" > "$out/hand_coded.json"
for algo in game rmhc master; do
  n=$trials; [ "$algo" = master ] && n=1   # MASTER is deterministic
  "${game[@]}" evolve --algo "$algo" --models "$out/models.pt" --source "$out/d_source.pt" \
    --fes 240 --trials "$n" --out "$out/$algo.json" > "$out/$algo.txt"
done
/usr/bin/python3 experiments/table1_report.py "$out" "$(( $(date +%s) - start ))"
echo "table1: $out/table1.md and $out/figure1.png"

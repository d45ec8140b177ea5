#!/usr/bin/env bash
# The Keepaway figures of issue 6: episode seconds of the fixed policies (random, always hold,
# hand-coded) in 3v2 on 25 x 25 and 20 x 20 m and in 4v3 on 25 x 25 m; learning curves of
# Sarsa keepers in 3v2 with shared weights and with their own; the learned keepers' greedy
# episodes; a Markdown report with a PNG plot.
#   experiments/keepaway_figures.sh [OUT_DIR] [HOURS] [SEEDS]   (defaults: results/keepaway 30 3)
# About 5 minutes on one core with the defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/keepaway}
hours=${2:-30}
seeds=${3:-3}
game=build/game
[ -x "$game" ] || tools/build
mkdir -p "$out"

for env in keepaway-3v2 keepaway-3v2-20x20 keepaway-4v3; do
  for policy in random hold handcoded; do
    echo "rollout $env $policy" >&2
    "$game" env rollout --env "$env" --policy "$policy" --episodes 1000 --seed 1 > "$out/rollout_${env}_${policy}.json"
  done
done

for weights in independent shared; do
  flag=""
  [ "$weights" = independent ] && flag="--independent"
  for seed in $(seq 1 "$seeds"); do
    echo "train keepaway-3v2 $weights seed $seed ($hours sim hours)" >&2
    "$game" agent train --env keepaway-3v2 --hours "$hours" $flag --seed "$seed" \
      --out "$out/agent_${weights}_${seed}.bin" --curve "$out/curve_${weights}_${seed}.csv" > "$out/train_${weights}_${seed}.json"
    "$game" env rollout --env keepaway-3v2 --agent "$out/agent_${weights}_${seed}.bin" --episodes 1000 --seed 1 \
      > "$out/rollout_keepaway-3v2_learned_${weights}_${seed}.json"
  done
done

/usr/bin/python3 experiments/keepaway_report.py "$out"

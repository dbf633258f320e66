#!/usr/bin/env bash
# Scaling of tuning campaigns (issue 15, item 4): evaluations/s of the paper's PSO (both planes,
# 50 x ITER per plane, 12 s step, DP5) against TBB threads (1, 2) in one process and MPI ranks
# (1, 2, 3; one thread each), and the cost of one evaluation against the scenario horizon.
# Rounds are interleaved (each configuration once per round); the table gives the median and
# the best round, and the load average is printed (this machine's 2 cores are shared).
#   bench/mpi_scaling.sh [ROUNDS=3] [ITER=40]      (from the project root, after the build)
# Writes results/bench/mpi_scaling.csv and prints markdown tables.
set -euo pipefail
ROUNDS=${1:-3}
ITER=${2:-40}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
TRAS=${TRAS:-$ROOT/build/tras}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
WORK=$(mktemp -d /tmp/tras_scaling.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
OUT=$ROOT/results/bench
mkdir -p "$OUT"

# campaign NAME SCENARIO: the paper PSO (pso 50 x ITER per plane) on one scenario file.
campaign() {
  sed -e "s#\.\./paper_step_tuning.yaml#$2#" -e "s#\.\./controllers/#$ROOT/scenarios/controllers/#" \
      -e "s/iterations: 100/iterations: $ITER/" -e "s/^budget: 5000/budget: $((50 * ITER))/" \
      -e "s/^name: paper_pso/name: $1/" "$ROOT/scenarios/campaigns/paper_pso.yaml" > "$WORK/$1.yaml"
}
# wall seconds of the phases' batches (tras's own summary: no MPI start-up, no best files)
seconds() { awk '$1 ~ /^(horizontal|vertical|joint)$/ && NF == 6 {s += $5} END {printf "%.3f", s}' "$1"; }

campaign scale "$ROOT/scenarios/paper_step_tuning.yaml"
EVALS=$((2 * 50 * ITER))
declare -A T
CONFIGS=("1 rank x 1 thread" "1 rank x 2 threads" "2 ranks x 1 thread" "3 ranks x 1 thread")
run_config() {
  local log=$WORK/log
  case "$1" in
    "1 rank x 1 thread") "$TRAS" tune "$WORK/scale.yaml" --out "$WORK/r" --no-assess --no-report --threads 1 > "$log" ;;
    "1 rank x 2 threads") "$TRAS" tune "$WORK/scale.yaml" --out "$WORK/r" --no-assess --no-report --threads 2 > "$log" ;;
    "2 ranks x 1 thread") mpirun --oversubscribe -n 2 "$TRAS" tune "$WORK/scale.yaml" --out "$WORK/r" --no-assess --no-report --threads 1 > "$log" ;;
    "3 ranks x 1 thread") mpirun --oversubscribe -n 3 "$TRAS" tune "$WORK/scale.yaml" --out "$WORK/r" --no-assess --no-report --threads 1 > "$log" ;;
  esac
  rm -rf "$WORK/r"
  seconds "$log"
}
LOAD0=$(cut -d' ' -f1-3 /proc/loadavg)
for ((k = 0; k < ROUNDS; ++k)); do
  for c in "${CONFIGS[@]}"; do T[$c]+="$(run_config "$c") "; done
done

# Cost against horizon: one thread, the same campaign on the step cut to H seconds.
declare -A H
HORIZONS=(3 6 12 24 48)
for h in "${HORIZONS[@]}"; do
  sed -e "s/^duration: .*/duration: $h/" -e "s#model: models/#model: $ROOT/scenarios/models/#" \
      "$ROOT/scenarios/paper_step_tuning.yaml" > "$WORK/step_$h.yaml"
  campaign "h$h" "$WORK/step_$h.yaml"
done
for ((k = 0; k < ROUNDS; ++k)); do
  for h in "${HORIZONS[@]}"; do
    "$TRAS" tune "$WORK/h$h.yaml" --out "$WORK/r" --no-assess --no-report --threads 1 > "$WORK/log"
    rm -rf "$WORK/r"
    H[$h]+="$(seconds "$WORK/log") "
  done
done
LOAD1=$(cut -d' ' -f1-3 /proc/loadavg)

stats() { tr ' ' '\n' <<< "$1" | sed '/^$/d' | sort -g | awk '{v[NR]=$1} END {m = NR % 2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2; printf "%s %s\n", m, v[1]}'; }
echo "config,evaluations,median_s,best_s,median_eval_per_s,best_eval_per_s" > "$OUT/mpi_scaling.csv"
echo "Paper PSO, both planes, $EVALS evaluations of the 12 s step; $ROUNDS interleaved rounds;"
echo "load average before/after: $LOAD0 / $LOAD1 ($(nproc) cores)."
echo
echo "| configuration | wall [s] median (best) | evaluations/s median (best) | vs 1 rank x 2 threads |"
echo "|---|---:|---:|---:|"
read -r ref _ <<< "$(stats "${T["1 rank x 2 threads"]}")"
for c in "${CONFIGS[@]}"; do
  read -r med best <<< "$(stats "${T[$c]}")"
  awk -v c="$c" -v m="$med" -v b="$best" -v n="$EVALS" -v r="$ref" \
    'BEGIN {printf "| %s | %.2f (%.2f) | %.0f (%.0f) | %.2f |\n", c, m, b, n/m, n/b, r/m}'
  awk -v c="$c" -v m="$med" -v b="$best" -v n="$EVALS" \
    'BEGIN {printf "%s,%d,%.3f,%.3f,%.1f,%.1f\n", c, n, m, b, n/m, n/b}' >> "$OUT/mpi_scaling.csv"
done
echo
echo "Cost against horizon (1 thread, $EVALS evaluations per campaign):"
echo
echo "| horizon [s] | wall [s] median | ms per evaluation | µs per simulated second |"
echo "|---:|---:|---:|---:|"
for h in "${HORIZONS[@]}"; do
  read -r med _ <<< "$(stats "${H[$h]}")"
  awk -v h="$h" -v m="$med" -v n="$EVALS" \
    'BEGIN {printf "| %d | %.2f | %.3f | %.1f |\n", h, m, 1e3*m/n, 1e6*m/n/h}'
  awk -v h="$h" -v m="$med" -v n="$EVALS" \
    'BEGIN {printf "horizon %d s,%d,%.3f,,%.1f,\n", h, n, m, n/m}' >> "$OUT/mpi_scaling.csv"
done
echo
echo "wrote $OUT/mpi_scaling.csv"

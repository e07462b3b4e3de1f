#!/usr/bin/env bash
# Runs the policy-checker benchmark table of bench/README.md: one process per size, so that the
# peak RSS column is that size's. Usage: bench/policy_bench.sh [BUILD_DIR] (default build-bench,
# configured with -DPDBT_BUILD_BENCH=ON, e.g. `cmake --preset bench`).
set -euo pipefail
build=${1:-build-bench}
bin="$build/bench/bench_policy_check"
[[ -x $bin ]] || { echo "no $bin: cmake --preset bench && cmake --build --preset bench --target bench_policy_check" >&2; exit 2; }
echo "| policies | atoms | time | peak RSS | Z3 queries | unresolved | overrides | findings | status |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---|"
for size in "1000 200" "10000 1000" "100000 5000"; do
  # shellcheck disable=SC2086
  "$bin" $size
done

#!/usr/bin/env bash
# Runs the semantic-diff benchmark table of bench/README.md ("Semantic diff"): OLD a generated set
# (policy_generator.hpp), NEW the same set with 1% of its policies edited; one process per size so
# that peak RSS is that size's. Then the 10,000-policy pair once more through `pdbt diff` on the
# written .policy files (parsing included). Usage: bench/diff_bench.sh [BUILD_DIR] (default
# build-bench, configured with -DPDBT_BUILD_BENCH=ON, e.g. `cmake --preset bench`).
set -euo pipefail
build=${1:-build-bench}
bin="$build/bench/bench_diff_policies"
[[ -x $bin ]] || { echo "no $bin: cmake --preset bench && cmake --build --preset bench --target bench_diff_policies pdbt" >&2; exit 2; }
echo "| policies | atoms | edited | time | peak RSS | Z3 queries | differences | status |"
echo "|---:|---:|---:|---:|---:|---:|---:|---|"
for size in "1000 200" "3000 400" "10000 1000"; do
  # shellcheck disable=SC2086
  "$bin" $size 10
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" 10000 1000 10 --write "$tmp/old.policy" "$tmp/new.policy" > /dev/null
if [[ -x $build/pdbt ]]; then
  start=$(date +%s.%N)
  set +e
  "$build/pdbt" diff "$tmp/old.policy" "$tmp/new.policy" --format json > "$tmp/diff.json"
  code=$?
  set -e
  end=$(date +%s.%N)
  echo "pdbt diff (10,000 policies, 1% edited, parsing included): exit $code, $(echo "$end - $start" | bc) s"
fi

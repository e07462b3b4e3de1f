#!/usr/bin/env bash
# fuzz/run.sh SECONDS [HARNESS...]: builds the libFuzzer harnesses (if needed) and runs each for
# SECONDS on a fresh copy of its seed corpus, so fuzz/corpus/ is never written. Prints one line
# per harness: executions, coverage (cov: and ft: of libFuzzer's last status line) and the
# crash, leak or timeout files it wrote. Exits 1 when a harness found something.
#   PDBT_FUZZ_BUILD  the build folder (default: ../fuzzbuild beside the repository; never inside)
#   PDBT_FUZZ_WORK   where the corpus copies, logs and findings go (default: $PDBT_FUZZ_BUILD/run)
#   CXX              the compiler of a first configure (default: clang++)
set -euo pipefail

seconds=${1:?usage: fuzz/run.sh SECONDS [HARNESS...]}
shift
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${PDBT_FUZZ_BUILD:-$(dirname "$repo")/fuzzbuild}
work=${PDBT_FUZZ_WORK:-$build/run}

harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for source in "$repo"/fuzz/*_fuzz.cpp; do
    name=$(basename "$source" .cpp)
    harnesses+=("${name%_fuzz}")
  done
fi

# The corpus folder of a harness: its name, except the policy parser's (fuzz/corpus/policy).
corpus_of() {
  case $1 in
    policy_parser) echo policy ;;
    *) echo "$1" ;;
  esac
}

# -O1 with line tables: half the compile time of -O2 -g, the same speed per input; no NDEBUG,
# so the assertions of the code and of nlohmann::json are checked too.
if [ ! -f "$build/CMakeCache.txt" ]; then
  CXX=${CXX:-clang++} nice -n 19 cmake -S "$repo" -B "$build" -DPDBT_BUILD_FUZZ=ON \
    -DPDBT_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" >/dev/null
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("${h}_fuzz"); done
nice -n 19 cmake --build "$build" -j2 --target "${targets[@]}" >"$build/fuzz-build.log" 2>&1 ||
  { tail -n 30 "$build/fuzz-build.log"; exit 2; }

# UBSan's checks recover by default: halt on the first report, so libFuzzer keeps the input.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
found=0
printf '%-14s %12s %7s %7s  %s\n' harness executions cov ft findings
for h in "${harnesses[@]}"; do
  dir=$work/$h
  rm -rf "$dir"
  mkdir -p "$dir/corpus" "$dir/findings"
  cp "$repo/fuzz/corpus/$(corpus_of "$h")"/* "$dir/corpus/"
  # -timeout: an input slower than 10 s is a hang; -rss_limit_mb: a blow-up, not a slow box.
  nice -n 19 "$build/fuzz/${h}_fuzz" "$dir/corpus" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$dir/findings/" \
    >"$dir/log.txt" 2>&1 || true
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log.txt" | tail -n 1)
  status=$(grep -E '^#[0-9]+.*cov: ' "$dir/log.txt" | tail -n 1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$status")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$status")
  findings=$(find "$dir/findings" -type f | sort | tr '\n' ' ')
  [ -n "$findings" ] && found=1
  printf '%-14s %12s %7s %7s  %s\n' "$h" "${execs:-?}" "${cov:-?}" "${ft:-?}" "${findings:-none}"
done
echo "logs: $work/HARNESS/log.txt"
exit $found

#!/usr/bin/env bash
# Runs every fuzz target (or those named) for SECONDS each, two at a time per core pair, from the
# committed seed corpus, and prints per target the executions, coverage and crashes.
#   fuzz/run.sh SECONDS BUILD_DIR [TARGET...]
# BUILD_DIR is a tree configured with -DCMAKE_CXX_COMPILER=clang++ -DSYNOPSIS_SANITIZE=ON
# -DSYNOPSIS_FUZZ=ON. New inputs go to BUILD_DIR/fuzz-corpus/TARGET, crashes to
# BUILD_DIR/fuzz-crashes/; the committed corpus is only read. Exit 1 if any target crashed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
seconds="${1:?seconds per target}"
build="$(cd "${2:?build dir}" && pwd)"
shift 2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for t in "$here"/targets/*_fuzz.cpp; do targets+=("$(basename "$t" _fuzz.cpp)"); done
fi

dict_of() {
  case "$1" in
    bvh|asf|amc|material|obj|points) echo "$here/dict/$1.dict" ;;
    *) echo "$here/dict/json.dict" ;;
  esac
}

run_one() {
  local t="$1" work="$build/fuzz-corpus/$1" log="$build/fuzz-logs/$1.log"
  mkdir -p "$work" "$build/fuzz-crashes" "$build/fuzz-logs"
  # A unit over 10 s, or over 2 GB, is a bug too (a hang, an unbounded allocation).
  "$build/fuzz/${t}_fuzz" "$work" "$here/corpus/$t" -dict="$(dict_of "$t")" -max_total_time="$seconds" \
      -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
      -artifact_prefix="$build/fuzz-crashes/$t-" >"$log" 2>&1 || true
  local runs cov ft crashes
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  crashes=$(ls "$build/fuzz-crashes" 2>/dev/null | grep -c "^$t-" || true)
  printf '%-14s %10s runs  %6s edges  %7s features  %s crashes\n' "$t" "${runs:-0}" "${cov:-0}" "${ft:-0}" "$crashes"
}
export -f run_one dict_of
export here build seconds

printf '%s\n' "${targets[@]}" | xargs -P "$(nproc)" -I{} bash -c 'run_one {}'
if ls "$build/fuzz-crashes"/* >/dev/null 2>&1; then
  echo "crashes (logs in $build/fuzz-logs):"; ls "$build/fuzz-crashes"; exit 1
fi

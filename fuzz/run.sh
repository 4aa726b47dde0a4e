#!/usr/bin/env bash
# Runs every fuzz target (or those named), two at a time on two cores, from the committed seed
# corpus, and prints per target the executions, coverage and crashes.
#   fuzz/run.sh BUILD_DIR SECONDS [TARGET...]   each target for SECONDS, random seeds: to search
#   fuzz/run.sh BUILD_DIR ci [TARGET...]        each target a fixed number of runs from seed 1
#                                               (about 15 s each here): the same mutations on
#                                               every machine, so CI fails for a regression, not
#                                               for a new finding's luck
# BUILD_DIR is a tree configured with -DCMAKE_CXX_COMPILER=clang++ -DSYNOPSIS_SANITIZE=ON
# -DSYNOPSIS_FUZZ=ON (./build.sh fuzz makes one). New inputs go to BUILD_DIR/fuzz-corpus/TARGET,
# crashes to BUILD_DIR/fuzz-crashes/; the committed corpus is only read. Exit 1 if any crashed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:?build dir}" && pwd)"
budget="${2:?seconds per target, or ci}"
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

# Runs a target makes in about 15 s on this project's 2-core machine under ASan.
ci_runs() {
  case "$1" in
    obj) echo 6000 ;;
    amc) echo 20000 ;;
    *) echo 150000 ;;
  esac
}

run_one() {
  local t="$1" work="$build/fuzz-corpus/$1" log="$build/fuzz-logs/$1.log" budget_flags
  mkdir -p "$work" "$build/fuzz-crashes" "$build/fuzz-logs"
  if [ "$budget" = ci ]; then
    rm -rf "$work" && mkdir -p "$work"  # the same start every time
    budget_flags="-runs=$(ci_runs "$t") -seed=1"
  else
    budget_flags="-max_total_time=$budget"
  fi
  # A unit over 10 s, or over 2 GB, is a bug too (a hang, an unbounded allocation).
  # shellcheck disable=SC2086
  "$build/fuzz/${t}_fuzz" "$work" "$here/corpus/$t" -dict="$(dict_of "$t")" $budget_flags \
      -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
      -artifact_prefix="$build/fuzz-crashes/$t-" >"$log" 2>&1 || true
  local runs cov ft crashes
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  crashes=$(ls "$build/fuzz-crashes" 2>/dev/null | grep -c "^$t-" || true)
  printf '%-14s %10s runs  %6s edges  %7s features  %s crashes\n' "$t" "${runs:-0}" "${cov:-0}" "${ft:-0}" "$crashes"
}
export -f run_one dict_of ci_runs
export here build budget

printf '%s\n' "${targets[@]}" | xargs -P "$(nproc)" -I{} bash -c 'run_one {}'
if ls "$build/fuzz-crashes"/* >/dev/null 2>&1; then
  echo "crashes (logs in $build/fuzz-logs):"
  for c in "$build/fuzz-crashes"/*; do
    echo "  $c"
    grep -m1 -E "ERROR|runtime error|what\(\)" "$build/fuzz-logs/$(basename "$c" | cut -d- -f1).log" | sed 's/^/    /' || true
  done
  exit 1
fi

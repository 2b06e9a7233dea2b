#!/usr/bin/env bash
# Instructions per right-hand side (valgrind callgrind) for the benchmark spacecraft of
# bench/bench_cases.hpp. Usage: bench/rhs_callgrind.sh BUILD_DIR [COUNT]
set -euo pipefail
build=${1:?build dir}
count=${2:-200}
exe=$build/bench/rhs_callgrind
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%-8s %4s %14s\n' case dof instr/RHS
for c in shuttle sfu array47; do
  n=$count
  [ "$c" = array47 ] && n=$(( count / 10 > 0 ? count / 10 : 1 ))
  line=$(valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$out/$c.out" \
         "$exe" "$c" "$n" 2>/dev/null)
  dof=$(echo "$line" | awk '{print $3}')
  ir=$(awk '/^(summary|totals):/ {print $2; exit}' "$out/$c.out")
  printf '%-8s %4s %14d\n' "$c" "$dof" $(( ir / n ))
done

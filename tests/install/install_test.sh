#!/usr/bin/env bash
# The installed tree works for a program outside it: `cmake --install` into a scratch prefix,
# then a small consumer project built with find_package(dsdsa) (shared and static) and one
# built with pkg-config; each must load a data file and agree with dsdsa-sim on its columns.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
# DSDSA_CONSUMER_FLAGS: extra compile and link flags for the consumers (make sanitize sets
# -fsanitize=address,undefined: a sanitized library needs its runtime in the program).
set -euo pipefail
build=$1 src=$2
flags=${DSDSA_CONSUMER_FLAGS:-}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/dsdsa-install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null

for f in bin/dsdsa-sim bin/dsdsa-equilibria bin/dsdsa-butenin bin/dsdsa-compare \
         lib/libdsdsa_core.a lib/libdsdsa_core.so include/dsdsa/version.hpp \
         include/dsdsa/model/spacecraft.hpp lib/cmake/dsdsa/dsdsaConfig.cmake \
         lib/pkgconfig/dsdsa.pc share/man/man1/dsdsa-sim.1; do
  [[ -e $prefix/$f ]] || { echo "install_test: $f missing from the installed tree" >&2; exit 1; }
done
for page in "$prefix"/share/man/man1/*.1; do
  tool=$(basename "$page" .1)
  [[ -x $prefix/bin/$tool ]] || { echo "install_test: man page $page for no tool" >&2; exit 1; }
  # Every long option of --help is on the page (help2man writes --x as \-\-x).
  for opt in $("$prefix/bin/$tool" --help | grep -o -- '--[a-z][a-z-]*' | sort -u); do
    grep -qF -- "${opt//-/\\-}" "$page" ||
      { echo "install_test: $page lacks $opt of $tool --help" >&2; exit 1; }
  done
done

data=$src/data/ch6/shuttle/reference.toml
# The columns dsdsa-sim prints for the coordinates: after theta_deg, orbit, t_min.
expected=$("$prefix/bin/dsdsa-sim" "$data" --theta-end 1 -q | grep -v '^#' | head -1 |
           tr '\t' '\n' | sed -n '4,$p' | grep -v '^l[0-9]*_m$\|^jacobi_rel$' | paste -sd '\t')

cmake -S "$src/tests/install/consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
      >/dev/null
cmake --build "$scratch/consumer" >/dev/null
pkgbin=$scratch/consumer_pkgconfig
# shellcheck disable=SC2046
# shellcheck disable=SC2086
g++ -O1 $flags "$src/tests/install/consumer/main.cpp" -o "$pkgbin" \
    $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs dsdsa) \
    -Wl,-rpath,"$prefix/lib"

for bin in "$scratch/consumer/consumer" "$scratch/consumer/consumer_static" "$pkgbin"; do
  out=$("$bin" "$data")
  first=$(sed -n 1p <<<"$out")
  version=$(cut -f1 <<<"$first")
  columns=$(cut -f3- <<<"$first")
  [[ $version == $("$prefix/bin/dsdsa-sim" --version | awk '{print $NF}') ]] ||
    { echo "install_test: $bin reports version $version" >&2; exit 1; }
  [[ $columns == "$expected" ]] ||
    { echo "install_test: $bin columns '$columns', dsdsa-sim '$expected'" >&2; exit 1; }
  [[ $(sed -n 2p <<<"$out") == finite ]] || { echo "install_test: $bin accelerations" >&2; exit 1; }
done
echo "install_test: installed tree, find_package (shared, static) and pkg-config consumers ok"

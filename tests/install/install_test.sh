#!/bin/sh
# Install test: `cmake --install` into a temporary prefix, then, using only that prefix and
# pkg-config, export gains with the installed tras and build a C99 and a C++17 rig program
# against tras-runtime. Both load the exported gains (C: the .h through tras_gains_header.h;
# C++: the .json through runtime::loadInto), step the controller 20 times on the same inputs and
# must print the same commands bit for bit (%a). Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
src=$(cd "$2" && pwd)
build=$(cd "$build" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/tras_install_XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
test -x "$prefix/bin/tras"
for f in include/tras/runtime/dilqrc.hpp include/tras/runtime/gain_file.hpp \
         include/tras/runtime_c/tras_runtime.h include/tras/runtime_c/tras_gains_header.h \
         lib/libtras_runtime_c.a lib/libtras_runtime_gainfile.a lib/pkgconfig/tras-runtime.pc; do
  test -f "$prefix/$f" || { echo "missing $f"; exit 1; }
done
PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
export PKG_CONFIG_PATH
pkg-config --exists tras-runtime
cflags=$(pkg-config --cflags tras-runtime)
libs=$(pkg-config --libs tras-runtime)
cd "$work"
"$prefix/bin/tras" export "$src/scenarios/controllers/dilqrc_paper.yaml" --out "$work" \
  --name gains >export.log
"$prefix/bin/tras" verify gains.h >verify.log
cat >rig.c <<'C'
#include <stdio.h>
#include "gains.h"
#include "runtime_c/tras_gains_header.h"
int main(void) {
  tras_header_gains g;
  tras_dilqrc h, v;
  tras_dilqrc_output oh, ov;
  int k, s = tras_gains_from_header(&g, 0.01);
  if (s != TRAS_OK || g.kind != TRAS_KIND_DECOUPLED) {
    printf("refused: %s\n", tras_status_text(s));
    return 1;
  }
  tras_dilqrc_init(&h, &g.block[0]);
  tras_dilqrc_init(&v, &g.block[1]);
  for (k = 0; k < 20; ++k) {
    const double yh = 0.01 * k, yv = -0.02 * k, rh = 0.5, rv = 0.2;
    tras_dilqrc_step(&h, &yh, &rh, &oh);
    tras_dilqrc_step(&v, &yv, &rv, &ov);
    printf("%a %a %a %a\n", oh.u[0], oh.u_sat[0], ov.u[0], ov.u_sat[0]);
  }
  return 0;
}
C
cat >rig.cpp <<'CXX'
#include <cstdio>
#include "runtime/gain_file.hpp"
namespace rt = tras::runtime;
int main() {
  rt::DecoupledDilqrcGains<1, 1> g;
  rt::LoadOptions o;
  o.expected_Ts = 0.01;
  const rt::Status s = rt::loadInto("gains.json", g, o);
  if (!s.ok) {
    std::printf("refused: %s\n", s.message().c_str());
    return 1;
  }
  rt::Dilqrc<3, 1, 1> h(g.h), v(g.v);
  for (int k = 0; k < 20; ++k) {
    const auto oh = h.step({0.01 * k}, {0.5});
    const auto ov = v.step({-0.02 * k}, {0.2});
    std::printf("%a %a %a %a\n", oh.u[0], oh.u_sat[0], ov.u[0], ov.u_sat[0]);
  }
  return 0;
}
CXX
cc -std=c99 -Wall -Wextra -Werror -pedantic -ffp-contract=off -O2 $cflags -I. rig.c $libs -o rig_c
c++ -std=c++17 -Wall -Wextra -Werror -ffp-contract=off -O2 $cflags rig.cpp $libs -o rig_cxx
./rig_c >c.txt
./rig_cxx >cxx.txt
test "$(wc -l <c.txt)" -eq 20
cmp c.txt cxx.txt
echo "install test: prefix $prefix, C and C++ rig programs agree bitwise over 20 steps"

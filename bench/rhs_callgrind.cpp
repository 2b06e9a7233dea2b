// Instructions per right-hand side, counted by valgrind callgrind (load-independent,
// repeatable): `rhs_callgrind CASE [COUNT]` evaluates dynamics::accelerations COUNT times
// (default 200) after one warm-up call, collecting only inside the loop. Run it through
// bench/rhs_callgrind.sh (make bench-callgrind), which divides the count by COUNT.
// Outside valgrind the client requests do nothing.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_cases.hpp"
#include "dynamics/equations.hpp"

using namespace dsdsa;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: rhs_callgrind shuttle|sfu|array47 [count]\n");
    return 2;
  }
  const std::string name = argv[1];
  const int count = argc > 2 ? std::atoi(argv[2]) : 200;
  model::SpacecraftDescription d;
  if (name == "shuttle") {
    d = bench::shuttleReference();
  } else if (name == "sfu") {
    d = bench::sfuDeployment();
  } else if (name == "array47") {
    d = bench::array47();
  } else {
    std::fprintf(stderr, "unknown case %s\n", name.c_str());
    return 2;
  }
  const model::Spacecraft sc(d);
  model::State s = bench::someState(sc);
  double sink = dynamics::accelerations(sc, s).sum();  // warm-up: first-call allocations
  CALLGRIND_TOGGLE_COLLECT;
  for (int k = 0; k < count; ++k) {
    s.theta = 0.3 + 1e-9 * k;
    sink += dynamics::accelerations(sc, s)[0];
  }
  CALLGRIND_TOGGLE_COLLECT;
  std::printf("%s dof %d count %d sink %.17g\n", name.c_str(), sc.dof(), count, sink);
  return 0;
}

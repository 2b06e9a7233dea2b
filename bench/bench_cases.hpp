#pragma once
// The spacecraft the right-hand-side benchmarks measure (bench_rhs.cpp: Google Benchmark
// times; rhs_callgrind.cpp: instructions per RHS under valgrind callgrind):
//   shuttle   data/ch6/shuttle/reference.toml (beam, 2 modes each way, 7 DOF)
//   sfu       data/ch6/sfu/fig6-06a.toml (both paddles deploying 1 -> 10 m, 5 DOF), at a
//             state inside the deployment
//   array47   10 beams x 2 modes each way, 4 of them free to slew about x_i (47 DOF)
#include <cmath>
#include <string>

#include "../tests/support/fixtures.hpp"
#include "io/spacecraft_file.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::bench {

/// A spacecraft with `appendages` copies of the Shuttle beam around the body, each with
/// `modes_each_way` modes along x_i and y_i; every third is free to slew about x_i (not
/// about its own axis z_i, which has no inertia when undeflected: M singular).
inline model::SpacecraftDescription synthetic(int appendages, int modes_each_way) {
  model::SpacecraftDescription d = testing::shuttle(0.0, 0.0);
  const model::Appendage beam = d.appendages[0];
  d.appendages.clear();
  for (int i = 0; i < appendages; ++i) {
    model::Appendage a = beam;
    a.modes_x = a.modes_y = modes_each_way;
    const double ang = 2 * M_PI * i / appendages;
    a.hinge_body_m = {2 * std::cos(ang), 2 * std::sin(ang), 0.5 * i};
    a.nominal_orientation = testing::rotZ(ang) * testing::rotY(M_PI / 2);
    a.slew[0].mode = i % 3 == 0 ? model::AxisMode::Free : model::AxisMode::Held;
    d.appendages.push_back(a);
  }
  return d;
}

inline model::SpacecraftDescription fromFile(const std::string& relative_path) {
  return io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/" + relative_path).description;
}

inline model::SpacecraftDescription shuttleReference() {
  return fromFile("data/ch6/shuttle/reference.toml");
}
inline model::SpacecraftDescription sfuDeployment() {
  return fromFile("data/ch6/sfu/fig6-06a.toml");
}
inline model::SpacecraftDescription array47() { return synthetic(10, 2); }

/// A generic state: theta = 0.3 rad (about 4 min into the SFU's 15 min deployment),
/// coordinates and rates spread over +-0.1 and +-0.05.
inline model::State someState(const model::Spacecraft& sc) {
  model::State s;
  s.theta = 0.3;
  s.q = Eigen::VectorXd::LinSpaced(sc.dof(), -0.1, 0.1);
  s.qd = Eigen::VectorXd::LinSpaced(sc.dof(), 0.05, -0.05);
  return s;
}

}  // namespace dsdsa::bench

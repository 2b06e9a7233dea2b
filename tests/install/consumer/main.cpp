// Loads a spacecraft file with the installed dsdsa library and prints, tab-separated, the
// version, the number of degrees of freedom, the column names and the accelerations at the
// file's initial state; install_test.sh compares them with dsdsa-sim's own view of the file.
#include <iostream>

#include "dsdsa/version.hpp"
#include "dynamics/equations.hpp"
#include "io/spacecraft_file.hpp"
#include "model/spacecraft.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer FILE\n";
    return 2;
  }
  const dsdsa::io::SpacecraftFile f = dsdsa::io::loadSpacecraftFile(argv[1]);
  const dsdsa::model::Spacecraft sc(f.description);
  const dsdsa::model::State s0 = dsdsa::io::initialState(sc, f);
  const Eigen::VectorXd qdd = dsdsa::dynamics::accelerations(sc, s0);
  std::cout << dsdsa::kVersion << '\t' << sc.dof();
  for (int i = 0; i < sc.dof(); ++i) std::cout << '\t' << sc.layout().columnName(i);
  std::cout << '\n' << (qdd.allFinite() ? "finite" : "not-finite") << '\n';
  return 0;
}

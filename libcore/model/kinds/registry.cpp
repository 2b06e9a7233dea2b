// The registry of appendage kinds: one line per kind (model/appendage_kind.hpp says how to
// add one). The order is the order in which a file's `type` and a description's kind are
// matched.
#include "model/appendage_kind.hpp"

namespace dsdsa::model {

const AppendageKindModel& beamKind();          // model/kinds/beam.cpp
const AppendageKindModel& plateKind();         // model/kinds/plate.cpp
const AppendageKindModel& diamondPlateKind();  // model/kinds/diamond_plate.cpp

const std::vector<const AppendageKindModel*>& appendageKinds() {
  static const std::vector<const AppendageKindModel*> kinds = {&beamKind(), &plateKind(),
                                                               &diamondPlateKind()};
  return kinds;
}

const AppendageKindModel& kindModelOf(const Appendage& a, const std::string& path) {
  for (const AppendageKindModel* k : appendageKinds())
    if (k->describes(a)) return *k;
  throw InputError(path + ": no appendage kind describes this appendage (type and planform)");
}

}  // namespace dsdsa::model

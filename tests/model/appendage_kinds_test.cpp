// The appendage kinds (model/kinds/*.cpp) behind one interface: the registry finds the kind
// of each description, each kind declares its file keys as data, and each validates its own
// parameters (every declared key range-checked whether or not it is used).
#include <gtest/gtest.h>

#include <set>

#include "dsdsa_error.hpp"
#include "kind_descriptions.hpp"
#include "model/appendage_kind.hpp"

namespace dsdsa {
namespace {

using model::Planform;
using testing_model::beam;
using testing_model::plate;
using testing_model::withAppendage;

std::string errorOf(const model::Appendage& a) {
  try {
    const model::Spacecraft sc(withAppendage(a));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> keyNames(const model::AppendageKindModel& k) {
  std::vector<std::string> names;
  for (const model::ParameterKey& key : k.keys()) names.push_back(key.name);
  return names;
}

TEST(AppendageKinds, RegistryFindsTheKindOfEachDescription) {
  std::set<std::string> names;
  for (const model::AppendageKindModel* k : model::appendageKinds())
    EXPECT_TRUE(names.insert(std::string(k->name())).second) << k->name();
  EXPECT_EQ(model::kindModelOf(beam(), "a").name(), "beam");
  EXPECT_EQ(model::kindModelOf(plate(), "a").name(), "plate");
  EXPECT_EQ(model::kindModelOf(plate({}, Planform::Diamond), "a").name(), "diamond_plate");
  EXPECT_EQ(model::kindModelOf(plate({}, Planform::Diamond), "a").fileType(), "plate");
  for (const model::AppendageKindModel* k : model::appendageKinds())
    EXPECT_EQ(k->describes(beam()), k->name() == "beam") << k->name();
}

TEST(AppendageKinds, EachKindDeclaresItsFileKeys) {
  const auto& b = model::kindModelOf(beam(), "a");
  EXPECT_EQ(keyNames(b),
            (std::vector<std::string>{"ei_x_nm2", "ei_y_nm2", "modes_x", "modes_y", "torsion_modes",
                                      "gj_nm2", "polar_inertia_kgm"}));
  const auto& p = model::kindModelOf(plate(), "a");
  EXPECT_EQ(keyNames(p),
            (std::vector<std::string>{"width_m", "planform", "d_nm", "poisson", "plate_modes"}));
  EXPECT_EQ(keyNames(model::kindModelOf(plate({}, Planform::Diamond), "a")), keyNames(p));
  // Where each key goes: writing through the declared field changes that field only.
  model::Appendage a = beam();
  for (const model::ParameterKey& k : b.keys())
    if (const auto* f = std::get_if<double model::Appendage::*>(&k.field)) a.*(*f) = 7.0;
  EXPECT_EQ(a.ei_x_nm2, 7.0);
  EXPECT_EQ(a.ei_y_nm2, 7.0);
  EXPECT_EQ(a.d_nm, 0.0);
  for (const model::ParameterKey& k : p.keys())
    if (k.required) {
      EXPECT_EQ(k.name, "width_m");
    }
}

TEST(AppendageKinds, BeamChecksItsModesAndRigidities) {
  EXPECT_EQ(errorOf(beam()), "");
  model::Appendage a = beam(31, 0);
  EXPECT_NE(errorOf(a).find("appendage[1].modes_x: unknown mode count 31 (allowed 0..30)"),
            std::string::npos);
  a = beam(0, 1);
  a.ei_y_nm2 = 0.0;
  EXPECT_NE(errorOf(a).find("appendage[1].ei_y_nm2: 0 N m^2 is not allowed (must be > 0)"),
            std::string::npos);
  // Present but unused: still range-checked.
  a = beam(1, 0);
  a.ei_y_nm2 = -1.0;
  EXPECT_NE(errorOf(a).find("appendage[1].ei_y_nm2: -1 N m^2 is not allowed (must be >= 0)"),
            std::string::npos);
  a = beam(1, 0);
  a.ei_x_nm2 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(a).find("appendage[1].ei_x_nm2: nan N m^2 is not allowed"), std::string::npos);
  a = beam();
  a.planform = Planform::Diamond;
  EXPECT_NE(errorOf(a).find("appendage[1].planform: only a plate has a planform"),
            std::string::npos);
  EXPECT_FALSE(model::kindModelOf(beam(), "a").hasWidth(beam()));
}

TEST(AppendageKinds, PlateChecksItsModesOnceEachAndItsRigidity) {
  EXPECT_EQ(errorOf(plate({{1, 0}, {2, 1}})), "");
  EXPECT_NE(errorOf(plate({{1, 0}, {2, 1}, {1, 0}}))
                .find("appendage[1].plate_modes: [1, 0] is listed twice (each mode once)"),
            std::string::npos);
  model::Appendage a = plate({});
  a.d_nm = -1.0;  // no modes: unused, still checked
  EXPECT_NE(errorOf(a).find("appendage[1].d_nm: -1 N m is not allowed (must be >= 0)"),
            std::string::npos);
  a = plate();
  a.poisson = 0.5;
  EXPECT_NE(errorOf(a).find("appendage[1].poisson: 0.5 is not allowed (must be in (-1, 0.5))"),
            std::string::npos);
  a = plate();
  a.modes_x = 1;
  EXPECT_NE(errorOf(a).find("appendage[1].modes_x: a plate deflects only normal to its plane"),
            std::string::npos);
  EXPECT_TRUE(model::kindModelOf(plate(), "a").hasWidth(plate()));
}

TEST(AppendageKinds, DiamondPlateRejectsADeployment) {
  model::Appendage a = plate({{1, 0}}, Planform::Diamond);
  EXPECT_EQ(errorOf(a), "");
  a.length = model::Profile::constantRate(5, 10, 0, 600);
  EXPECT_NE(errorOf(a).find("appendage[1].deployment: deployment of a diamond planform is not "
                            "modelled"),
            std::string::npos);
}

}  // namespace
}  // namespace dsdsa

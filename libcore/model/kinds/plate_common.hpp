#pragma once
// What the plate kinds share (model/kinds/plate.cpp, diamond_plate.cpp): a thin plate in the
// y_i-z_i plane, hinged along y_i, deflecting along its normal x_i in the modes
// phi_j(z/l) psi_k(eta) (docs/model.md section 2); the file keys of type = "plate". A
// planform says only how the half width varies along the length and how to integrate it.
#include "model/appendage_kind.hpp"

namespace dsdsa::model {

class PlateKindBase : public AppendageKindModel {
 public:
  std::string_view fileType() const override { return "plate"; }
  AppendageKind kind() const override { return AppendageKind::Plate; }
  bool describes(const Appendage& a) const override {
    return a.kind == AppendageKind::Plate && a.planform == planform();
  }
  const std::vector<ParameterKey>& keys() const override;
  void validate(const Appendage& a, const std::string& path) const override;
  std::vector<ModeSpec> modes(const Appendage& a) const override;
  DeployedMaterial deployed(const Appendage& a, const std::vector<ModeSpec>& modes) const override;
  StowedMaterial stowed(const Appendage& a, const std::vector<ModeSpec>& modes) const override;
  modes::PlateShapeValue shape(const ModeSpec& m, double xi, double eta) const override;
  void addStrainEnergy(const Appendage& a, const std::vector<ModeSpec>& modes,
                       const MaterialPoint& p, const std::vector<modes::PlateShapeValue>& shapes,
                       AppendageTables& t) const override;
  bool hasWidth(const Appendage& a) const override { return a.width_m > 0.0; }

 protected:
  virtual Planform planform() const = 0;
  /// Half width at xi as a fraction of the widest half width.
  virtual double halfWidthFraction(double xi) const = 0;
  /// int_0^1 halfWidthFraction dxi (the area normalisation of the mass).
  virtual double areaFraction() const = 0;
  /// The quadrature nodes (xi, weight) along the length from a Gauss rule on [0, 1].
  virtual std::vector<std::pair<double, double>> alongNodes(
      const modes::QuadratureRule& r) const = 0;
};

}  // namespace dsdsa::model

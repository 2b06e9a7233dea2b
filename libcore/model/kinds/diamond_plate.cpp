// The diamond-planform plate (Section 6.5): a square hinged at a corner, its diagonal along
// z_i, full width 2d at mid-length. The half width 1 - |2 xi - 1| has a kink at mid-length,
// so each half is integrated with its own Gauss rule; its deployment is not modelled.
#include <cmath>

#include "model/checks.hpp"
#include "model/kinds/plate_common.hpp"

namespace dsdsa::model {
namespace {

class DiamondPlateKind final : public PlateKindBase {
 public:
  std::string_view name() const override { return "diamond_plate"; }

  void validate(const Appendage& a, const std::string& p) const override {
    PlateKindBase::validate(a, p);
    if (!a.length.isConstant())
      fail(p + ".deployment",
           "deployment of a diamond planform is not modelled (use a constant length)");
  }

 protected:
  Planform planform() const override { return Planform::Diamond; }
  double halfWidthFraction(double xi) const override { return 1.0 - std::abs(2.0 * xi - 1.0); }
  double areaFraction() const override { return 0.5; }
  std::vector<std::pair<double, double>> alongNodes(const modes::QuadratureRule& r) const override {
    std::vector<std::pair<double, double>> nodes;
    for (int half = 0; half < 2; ++half)
      for (size_t i = 0; i < r.nodes.size(); ++i)
        nodes.push_back({0.5 * (half + r.nodes[i]), 0.5 * r.weights[i]});
    return nodes;
  }
};

}  // namespace

const AppendageKindModel& diamondPlateKind() {
  static const DiamondPlateKind k;
  return k;
}

}  // namespace dsdsa::model

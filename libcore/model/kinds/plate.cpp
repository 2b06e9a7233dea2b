// The rectangular plate (Chapter 6's solar paddles): full width 2d along the whole length.
#include "model/kinds/plate_common.hpp"

namespace dsdsa::model {
namespace {

class RectangularPlateKind final : public PlateKindBase {
 public:
  std::string_view name() const override { return "plate"; }

 protected:
  Planform planform() const override { return Planform::Rectangle; }
  double halfWidthFraction(double) const override { return 1.0; }
  double areaFraction() const override { return 1.0; }
  std::vector<std::pair<double, double>> alongNodes(const modes::QuadratureRule& r) const override {
    std::vector<std::pair<double, double>> nodes;
    for (size_t i = 0; i < r.nodes.size(); ++i) nodes.push_back({r.nodes[i], r.weights[i]});
    return nodes;
  }
};

}  // namespace

const AppendageKindModel& plateKind() {
  static const RectangularPlateKind k;
  return k;
}

}  // namespace dsdsa::model

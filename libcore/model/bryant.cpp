#include "model/bryant.hpp"

#include <algorithm>

namespace dsdsa::model {

Eigen::Vector3d bryantAngles(const Eigen::Matrix3d& A) {
  const double sb = std::clamp(A(2, 0), -1.0, 1.0);
  return {std::atan2(-A(2, 1), A(2, 2)), std::asin(sb), std::atan2(-A(1, 0), A(0, 0))};
}

}  // namespace dsdsa::model

#include "io/initial_reader.hpp"

#include <algorithm>

#include "dsdsa_error.hpp"
#include "io/text_distance.hpp"
#include "model/units.hpp"

namespace dsdsa::io {

using model::kDeg;

std::vector<InitialKey> readInitial(const Section& s, std::map<std::string, double>& initial_q,
                                    std::map<std::string, double>& initial_qd) {
  std::vector<InitialKey> keys;
  for (const auto& [k, v] : s.raw()) {
    const std::string key(k.str());
    InitialKey ik{key, "", false, false};
    auto ends = [&](const std::string& suffix) {
      if (key.size() > suffix.size() &&
          key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
        ik.coordinate = key.substr(0, key.size() - suffix.size());
        return true;
      }
      return false;
    };
    if (ends("_rate_deg_per_deg")) {
      ik.angle = ik.rate = true;
      initial_qd[ik.coordinate] = s.number(key) * kDeg / kDeg;  // deg per deg = rad per rad
    } else if (ends("_rate_m_per_rad") || ends("_rate_rad_per_rad")) {
      ik.rate = true;
      initial_qd[ik.coordinate] = s.number(key);
    } else if (ends("_deg")) {
      ik.angle = true;
      initial_q[ik.coordinate] = s.number(key) * kDeg;
    } else if (ends("_m") || ends("_rad")) {  // a modal length or a torsion twist
      initial_q[ik.coordinate] = s.number(key);
    } else {
      ik.coordinate = key;  // no unit suffix: reported with the valid names by checkInitialNames
    }
    keys.push_back(ik);
  }
  return keys;
}

void checkInitialNames(const std::string& source, const std::vector<InitialKey>& keys,
                       const model::CoordinateLayout& layout) {
  std::vector<std::string> valid;
  for (int i = 0; i < layout.size; ++i) {
    valid.push_back(layout.columnName(i));
    valid.push_back(layout.rateName(i));
  }
  for (const InitialKey& k : keys) {
    if (std::ranges::find(valid, k.key) != valid.end()) continue;
    const int index = layout.indexOf(k.coordinate);
    const bool known = index >= 0 && k.coordinate != k.key;
    std::string msg = source + ": ";
    if (known) {
      msg += "initial." + k.key + ": '" + k.coordinate + "' is " +
             (layout.isAngle(index)   ? "an angle: use _deg (rates _rate_deg_per_deg)"
              : layout.isTwist(index) ? "a torsion twist: use _rad (rates _rate_rad_per_rad)"
                                      : "a modal coordinate: use _m (rates _rate_m_per_rad)");
    } else {
      msg += "unknown key 'initial." + k.key + "'";
      msg += k.coordinate == k.key ? std::string(
                                         " (an initial value is <coordinate>_deg or _m, rates "
                                         "_rate_deg_per_deg or _rate_m_per_rad)")
                                   : ": this spacecraft has no coordinate '" + k.coordinate + "'";
      const std::string near = nearestName(k.key, valid);
      if (!near.empty()) msg += " (did you mean 'initial." + near + "'?)";
    }
    throw InputError(msg);
  }
}

}  // namespace dsdsa::io

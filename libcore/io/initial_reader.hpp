#pragma once
// The [initial] table of the spacecraft file: initial coordinates and rates by coordinate
// name with the unit in the key (docs/spacecraft-file.md, "[initial]").
#include <map>
#include <string>
#include <vector>

#include "io/toml_section.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::io {

/// One "[initial]" key as written: the coordinate it names and its unit class.
struct InitialKey {
  std::string key, coordinate;
  bool angle = false, rate = false;
};

/// "[initial]" keys: <coordinate>_deg / _m and their rates _rate_deg_per_deg / _rate_m_per_rad,
/// into initial_q and initial_qd by coordinate name (SI: rad, m, per rad of true anomaly).
std::vector<InitialKey> readInitial(const Section& s, std::map<std::string, double>& initial_q,
                                    std::map<std::string, double>& initial_qd);

/// Every initial key must name a coordinate of the layout, with the unit of its kind.
void checkInitialNames(const std::string& source, const std::vector<InitialKey>& keys,
                       const model::CoordinateLayout& layout);

}  // namespace dsdsa::io

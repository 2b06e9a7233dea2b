#pragma once
// The '#' lines shared by dsdsa-equilibria's search and chart tables.
#include <string>
#include <vector>

#include "io/spacecraft_file.hpp"
#include "run/equilibria_table.hpp"

namespace dsdsa::run {

/// run::metadataHeader, the options line and what "frozen" means.
std::vector<std::string> equilibriaMetadata(const EquilibriaRun& r, const io::SpacecraftFile& f);

/// What the search table's columns hold.
std::vector<std::string> searchColumnNotes();

}  // namespace dsdsa::run

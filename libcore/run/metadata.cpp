#include "run/metadata.hpp"

#include "dsdsa/version.hpp"
#include "io/table.hpp"

namespace dsdsa::run {

std::string inputLine(const std::string& path, const std::string& hash) {
  return "input: " + io::escapeText(path) + " fnv1a64:" + hash;
}

std::vector<std::string> metadataHeader(std::string_view tool, const io::SpacecraftFile& f) {
  std::vector<std::string> m = {std::string(tool) + " " + dsdsa::kVersion,
                                inputLine(f.source, f.content_hash)};
  if (!f.title.empty()) m.push_back("title: " + io::escapeText(f.title));
  return m;
}

std::string setOptions(const std::vector<std::string>& sets) {
  std::string s;
  for (const std::string& o : sets) s += " --set " + io::escapeText(o);
  return s;
}

}  // namespace dsdsa::run

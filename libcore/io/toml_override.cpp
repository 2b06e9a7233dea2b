#include "io/toml_override.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "dsdsa_error.hpp"

namespace dsdsa::io {
namespace {

/// Splits "a.b[2].c" into segments {"a", "b", "[2]", "c"}-like pairs (name, index or -1).
struct PathPart {
  std::string name;
  int index = -1;  ///< 1-based array element, -1 for none
};

std::vector<PathPart> splitPath(const std::string& path, const std::string& what) {
  std::vector<PathPart> parts;
  std::istringstream in(path);
  for (std::string seg; std::getline(in, seg, '.');) {
    PathPart p;
    const auto br = seg.find('[');
    if (br != std::string::npos) {
      if (seg.back() != ']') throw InputError(what + ": bad key path '" + path + "'");
      try {
        size_t used = 0;
        const std::string idx = seg.substr(br + 1, seg.size() - br - 2);
        p.index = std::stoi(idx, &used);
        if (used != idx.size() || p.index < 1) throw std::invalid_argument("index");
      } catch (const std::exception&) {
        throw InputError(what + ": bad index in '" + seg +
                         "' (appendages count from 1, e.g. appendage[1])");
      }
      seg = seg.substr(0, br);
    }
    if (seg.empty()) throw InputError(what + ": bad key path '" + path + "'");
    p.name = seg;
    parts.push_back(p);
  }
  if (parts.empty()) throw InputError(what + ": empty key path");
  return parts;
}

}  // namespace

void applyOverride(toml::table& doc, const std::string& text) {
  const std::string what = "--set " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw InputError(what + ": expected key.path=value");
  std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  auto trim = [](std::string& s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
  };
  trim(path);
  trim(value);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, std::string_view("--set"));
  } catch (const toml::parse_error& e) {
    throw InputError(what + ": the value is not TOML (" + std::string(e.description()) +
                     "; strings need quotes, e.g. method=\"rkf78\")");
  }
  const toml::node* v = parsed.get("v");
  if (!v) throw InputError(what + ": no value");
  // "v = 1\nbogus = 2" parses as two keys: what follows a newline would be dropped unseen.
  if (parsed.size() != 1)
    throw InputError(what + ": not one TOML value (a newline ends the value; what follows it " +
                     "would be dropped)");

  const auto parts = splitPath(path, what);
  toml::table* t = &doc;
  for (size_t i = 0; i < parts.size(); ++i) {
    const PathPart& p = parts[i];
    const bool last = i + 1 == parts.size();
    toml::node* n = t->get(p.name);
    if (p.index > 0) {
      toml::array* arr = n ? n->as_array() : nullptr;
      if (!arr) throw InputError(what + ": '" + p.name + "' is not an array of tables in the file");
      if (static_cast<size_t>(p.index) > arr->size())
        throw InputError(what + ": " + p.name + "[" + std::to_string(p.index) +
                         "] does not exist (the file has " + std::to_string(arr->size()) + ")");
      toml::node& e = (*arr)[static_cast<size_t>(p.index - 1)];
      if (last) {
        throw InputError(what + ": cannot replace a whole array element; set one of its keys");
      }
      t = e.as_table();
      if (!t)
        throw InputError(what + ": " + p.name + "[" + std::to_string(p.index) + "] is not a table");
      continue;
    }
    if (last) {
      t->insert_or_assign(p.name, *v);
      return;
    }
    if (!n) {
      t->insert(p.name, toml::table{});
      n = t->get(p.name);
    }
    if (n->is_array_of_tables())
      throw InputError(what + ": '" + p.name + "' is an array; name the element, e.g. " + p.name +
                       "[1]");
    t = n->as_table();
    if (!t) throw InputError(what + ": '" + p.name + "' is not a table");
  }
}

}  // namespace dsdsa::io

// dsdsa-linearize: the linear state-space model x' = A x + B u of a spacecraft file about a
// relative equilibrium, over the true anomaly (analysis/state_space.hpp), for control design.
#include <iostream>
#include <sstream>

#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"
#include "number_text.hpp"
#include "run/equilibria_table.hpp"
#include "run/linearize.hpp"
#include "run/metadata.hpp"
#include "run/tool_cli.hpp"

namespace {

using dsdsa::InputError;
namespace an = dsdsa::analysis;

struct Options {
  std::string file, format = "tsv", inputs = "body";
  double at_minute = 0;
  int equilibrium = 0, starts = 200;
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
};

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string jsonMatrix(const Eigen::MatrixXd& m) {
  std::string o = "[";
  for (int r = 0; r < m.rows(); ++r) {
    o += r ? ",\n    [" : "\n    [";
    for (int c = 0; c < m.cols(); ++c) o += (c ? ", " : "") + dsdsa::exactNumberText(m(r, c));
    o += "]";
  }
  return o + "]";
}

std::string jsonList(const std::vector<std::string>& v) {
  std::string o = "[";
  for (size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + jsonString(v[i]);
  return o + "]";
}

int run(const Options& o) {
  const dsdsa::io::SpacecraftFile f = dsdsa::io::loadSpacecraftFile(o.file, o.sets);
  dsdsa::run::LinearizeSettings settings;
  settings.at_minute = o.at_minute;
  settings.equilibrium = o.equilibrium;
  settings.starts = o.starts;
  settings.seed = o.seed;
  settings.inputs = o.inputs == "hinge" ? an::ControlInputs::BodyAndHingeTorques
                                        : an::ControlInputs::BodyTorques;
  const dsdsa::run::LinearModel lm = dsdsa::run::linearizeFile(f, settings);
  const an::StateSpace& ss = lm.model;
  const std::string& about = lm.about;
  std::ostringstream out;
  if (o.format == "json") {
    out << "{\n  \"version\": " << jsonString(dsdsa::kVersion)
        << ",\n  \"input\": " << jsonString(f.source) << ",\n  \"set\": " << jsonList(o.sets)
        << ",\n  \"fnv1a64\": " << jsonString(f.content_hash)
        << ",\n  \"about\": " << jsonString(about)
        << ",\n  \"at_minute\": " << dsdsa::exactNumberText(o.at_minute)
        << ",\n  \"states\": " << jsonList(ss.states) << ",\n  \"inputs\": " << jsonList(ss.inputs)
        << ",\n  \"A\": " << jsonMatrix(ss.A) << ",\n  \"B\": " << jsonMatrix(ss.B)
        << ",\n  \"units\": {\"independent_variable\": \"rad of true anomaly\", \"states\": "
           "\"rad or m (names end _rad, _m); rates per rad of true anomaly\", \"inputs\": \"N m\", "
           "\"A\": \"per rad of true anomaly\", \"B\": \"state units per rad^2 of true anomaly per "
           "N m\"}\n}\n";
  } else {
    for (const std::string& m : dsdsa::run::metadataHeader("dsdsa-linearize", f))
      out << "# " << m << '\n';
    out << "# options: --at-minute " << dsdsa::io::formatNumber(o.at_minute) << " --equilibrium "
        << o.equilibrium << " --inputs " << o.inputs << dsdsa::run::setOptions(o.sets) << '\n';
    out << "# about: " << about << ", frozen at t = "
        << dsdsa::io::formatCell(o.at_minute) << " min\n"
        << "# x' = A x + B u, primes d/dtheta (rad of true anomaly); rows: x' of each state; "
           "columns: the "
        << ss.A.cols() << " states (A), then the " << ss.B.cols() << " inputs (B) [N m]\n";
    out << "# states:";
    for (const auto& s : ss.states) out << ' ' << s;
    out << "\n# inputs:";
    for (const auto& s : ss.inputs) out << ' ' << s;
    out << "\n# numpy: M = numpy.loadtxt(f); A, B = M[:, :" << ss.A.cols() << "], M[:, "
        << ss.A.cols() << ":]   Octave: M = load(f); A = M(:, 1:" << ss.A.cols()
        << "); B = M(:, " << ss.A.cols() + 1 << ":end)\n";
    for (int r = 0; r < ss.A.rows(); ++r) {
      for (int c = 0; c < ss.A.cols(); ++c)
        out << (c ? "\t" : "") << dsdsa::exactNumberText(ss.A(r, c));
      for (int c = 0; c < ss.B.cols(); ++c) out << '\t' << dsdsa::exactNumberText(ss.B(r, c));
      out << '\n';
    }
  }
  std::cout << out.str();
  return dsdsa::run::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "The linear state-space model x' = A x + B u of a spacecraft about a relative equilibrium\n"
      "(circular orbit, every maneuver frozen at --at-minute), over the true anomaly: states are\n"
      "the coordinates (rad, m) and their rates per rad, inputs the torques on the central body\n"
      "about x0, y0, z0 [N m] (and with --inputs hinge, at the free hinges)."};
  app.add_option("FILE", o.file, "spacecraft file, or - for standard input")->required();
  app.add_option("--at-minute", o.at_minute,
                 "freeze every prescribed quantity at this time [min] (default 0)");
  app.add_option("--equilibrium", o.equilibrium,
                 "linearize about equilibrium INDEX of dsdsa-equilibria (same --starts, --seed); "
                 "default 0: the one at the file's own orientation");
  app.add_option("--starts", o.starts,
                 "random starts of the search (with --equilibrium; default 200, at most " +
                     std::to_string(dsdsa::run::kMaxStarts) + ")");
  app.add_option("--seed", o.seed, "seed of the search (with --equilibrium; default 1)");
  app.add_option("--inputs", o.inputs, "body (default) or hinge (body and free-hinge torques)")
      ->check(CLI::IsMember({"body", "hinge"}));
  app.add_option("--format", o.format, "tsv (default: [A B] rows for numpy/Octave) or json")
      ->check(CLI::IsMember({"tsv", "json"}));
  app.add_option("--set", o.sets, "override a file key, TOML syntax (repeatable)");
  app.footer(
      "Examples:\n"
      "  dsdsa-linearize data/ch4/orientation-a-stable.toml --format json > lin.json\n"
      "  dsdsa-linearize data/ch6/sfu/fig6-21a.toml --at-minute 30 > ab.tsv\n"
      "  python3 -c \"import numpy; M = numpy.loadtxt('ab.tsv'); print(numpy.linalg.eigvals(M[:, "
      ":M.shape[0]]))\"\n"
      "Exit status (docs/dsdsa-tools.md): 0 ok, 2 bad input or options, 3 no equilibrium found,\n"
      "70 an internal error, 74 the output could not be written.");
  return dsdsa::run::runTool("dsdsa-linearize", app, argc, argv, [&]() -> int {
    dsdsa::run::checkInputPath(o.file);
    return run(o);
  });
}

// The Python module `dsdsa` (pybind11) over libcore, for notebooks: the same runs as the tools,
// the same numbers (the rows dsdsa-sim prints are these values formatted to 12 digits).
//   import dsdsa
//   sc = dsdsa.load("data/ch5/case1.toml", set=["orbit.period_min=100"])
//   r = dsdsa.simulate("data/ch5/case1.toml", theta_end_deg=30, step_deg=0.1)
//   r = dsdsa.simulate("data/ch5/case1.toml", minutes=2, step_min=0.1)  # a span in time
//   r["pitch_deg"], r["metadata"]["rhs_evaluations"]
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <signal.h>

#include <cmath>
#include <csignal>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dsdsa/version.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"
#include "model/spacecraft.hpp"
#include "run/equilibria_table.hpp"
#include "run/linearize.hpp"
#include "run/settings.hpp"
#include "run/sim_run.hpp"

namespace py = pybind11;

namespace {

using dsdsa::io::SpacecraftFile;

SpacecraftFile load(const std::string& path, const std::vector<std::string>& set) {
  SpacecraftFile f = dsdsa::io::loadSpacecraftFile(path, set);
  (void)dsdsa::model::Spacecraft(f.description);  // validates, as every tool does
  return f;
}

/// Run options as keyword arguments, over the file's [run] table (as dsdsa-sim's options).
struct RunOptions {
  std::optional<double> theta_end_deg, orbits, step_deg, rtol, atol, angle_limit_deg;
  std::optional<std::string> method;
  /// A span in time (dsdsa-sim --minutes, --step-min; run.minutes, run.step_min).
  std::optional<double> minutes, step_min;
};

dsdsa::io::RunSettings settings(const SpacecraftFile& f, const RunOptions& o) {
  dsdsa::io::RunSettings r = f.run;
  if (o.theta_end_deg && o.orbits) throw dsdsa::InputError("give theta_end_deg or orbits, not both");
  // As dsdsa-sim's options: a span in time excludes one in true anomaly, and each step its span's.
  if (o.minutes && (o.theta_end_deg || o.orbits))
    throw dsdsa::InputError(std::string("give minutes or ") +
                            (o.orbits ? "orbits" : "theta_end_deg") + ", not both");
  if (o.step_min && o.step_deg) throw dsdsa::InputError("give step_min or step_deg, not both");
  if (o.theta_end_deg) r.theta_end_deg = *o.theta_end_deg;
  if (o.orbits) r.theta_end_deg = 360.0 * *o.orbits;
  if (o.theta_end_deg || o.orbits) r.minutes = 0.0;  // a span in true anomaly replaces one in time
  if (o.step_deg) r.step_deg = *o.step_deg;
  if (o.step_deg) r.step_min = 0.0;
  if (o.minutes) r.minutes = *o.minutes;
  if (o.step_min) r.step_min = *o.step_min;
  if (o.rtol) r.rtol = *o.rtol;
  if (o.atol) r.atol = *o.atol;
  if (o.method) r.method = *o.method;
  if (o.angle_limit_deg) r.angle_limit_deg = *o.angle_limit_deg;
  return r;
}

/// Ctrl-C during a run: while one exists (on Python's main thread, where signals are
/// delivered), SIGINT sets the library's interrupt flag (IntegratorOptions::interrupt), which the
/// integrator checks at every evaluation, instead of Python's handler, which would only see it
/// once the call returned. The previous handler is restored on destruction; an ignored SIGINT
/// stays ignored.
class CtrlC {
 public:
  CtrlC() {
    flag_ = 0;
    const py::module_ threading = py::module_::import("threading");
    if (!threading.attr("current_thread")().is(threading.attr("main_thread")())) return;
    ::sigaction(SIGINT, nullptr, &old_);
    if (old_.sa_handler == SIG_IGN) return;
    struct sigaction sa {};
    sa.sa_handler = [](int) { flag_ = 1; };
    sigemptyset(&sa.sa_mask);
    installed_ = ::sigaction(SIGINT, &sa, nullptr) == 0;
  }
  ~CtrlC() {
    if (installed_) ::sigaction(SIGINT, &old_, nullptr);
  }
  CtrlC(const CtrlC&) = delete;
  CtrlC& operator=(const CtrlC&) = delete;
  static const volatile std::sig_atomic_t* flag() { return &flag_; }

 private:
  static inline volatile std::sig_atomic_t flag_ = 0;
  struct sigaction old_ {};
  bool installed_ = false;
};

py::dict simulate(const std::string& path, const std::vector<std::string>& set,
                  const RunOptions& o) {
  const SpacecraftFile f = load(path, set);
  const dsdsa::io::RunSettings r = settings(f, o);
  dsdsa::run::checkRunSettings(r);  // as dsdsa-sim: bad settings are a ValueError
  dsdsa::run::SimResult res;
  {
    const CtrlC ctrl_c;
    py::gil_scoped_release release;  // the run touches no Python object
    res = dsdsa::run::simulate(f, r, {}, CtrlC::flag());
  }
  if (res.interrupted) {  // KeyboardInterrupt, as Python's own handler would raise it
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  py::dict out;
  for (std::size_t c = 0; c < res.columns.size(); ++c) {
    py::array_t<double> a(static_cast<py::ssize_t>(res.rows.size()));
    auto v = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < res.rows.size(); ++i)
      v(static_cast<py::ssize_t>(i)) = res.rows[i][c];
    out[py::str(res.columns[c])] = a;
  }
  py::dict meta;
  meta["version"] = std::string(dsdsa::kVersion);
  meta["input"] = f.source;
  meta["fnv1a64"] = f.content_hash;
  meta["title"] = f.title;
  meta["set"] = set;
  meta["theta_end_deg"] = r.theta_end_deg;
  meta["step_deg"] = r.step_deg;
  meta["minutes"] = r.minutes;  // 0: the span is in true anomaly
  meta["step_min"] = r.step_min;
  meta["rtol"] = r.rtol;
  meta["atol"] = r.atol;
  meta["method"] = r.method;
  meta["angle_limit_deg"] = r.angle_limit_deg;
  meta["columns"] = res.columns;
  meta["stopped"] = res.stopped;
  meta["stop_reason"] = res.stop_reason;
  meta["rhs_evaluations"] = res.rhs_evaluations;
  meta["jacobi_conserved"] = res.jacobi_conserved;
  out["metadata"] = meta;
  return out;
}

/// A tool's table text as a dict: numeric columns as numpy arrays (empty cells NaN), text
/// columns (orientations, verdicts) as lists of str, the '#' lines under 'metadata'.
py::dict tableDict(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> meta, columns;
  std::vector<std::vector<std::string>> cells;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) == 0) {
      meta.push_back(line.substr(2));
      continue;
    }
    std::vector<std::string> row;
    std::istringstream ls(line);
    for (std::string c; std::getline(ls, c, '\t');) row.push_back(c);
    if (line.back() == '\t') row.emplace_back();
    if (columns.empty())
      columns = row;
    else
      cells.push_back(row);
  }
  py::dict out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::vector<double> v;
    bool numeric = true;
    for (const auto& row : cells) {
      const std::string& t = c < row.size() ? row[c] : std::string();
      char* end = nullptr;
      const double x = t.empty() ? std::nan("") : std::strtod(t.c_str(), &end);
      if (!t.empty() && *end != '\0') numeric = false;
      v.push_back(x);
    }
    if (numeric) {
      out[py::str(columns[c])] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
    } else {
      py::list l;
      for (const auto& row : cells) l.append(c < row.size() ? row[c] : std::string());
      out[py::str(columns[c])] = l;
    }
  }
  out["metadata"] = meta;
  return out;
}

}  // namespace

PYBIND11_MODULE(dsdsa, m) {
  m.doc() = "dsdsa: dynamics of spacecraft with deployable and slewing appendages (docs/model.md)";
  m.attr("__version__") = std::string(dsdsa::kVersion);
  // Bad input is a ValueError with the tools' message; a run that stops is not an error
  // (metadata["stopped"], as dsdsa-sim's exit status 3 with the rows so far).
  py::register_exception<dsdsa::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<dsdsa::EvaluationError>(m, "EvaluationError", PyExc_RuntimeError);

  py::class_<SpacecraftFile>(m, "SpacecraftFile", "A spacecraft file as read, with its overrides")
      .def_readonly("source", &SpacecraftFile::source)
      .def_readonly("title", &SpacecraftFile::title)
      .def_readonly("content_hash", &SpacecraftFile::content_hash)
      .def_property_readonly("coordinates",
                             [](const SpacecraftFile& f) {
                               return dsdsa::model::Spacecraft(f.description).layout().names;
                             })
      .def_property_readonly("columns",
                             [](const SpacecraftFile& f) {
                               return dsdsa::run::simColumns(dsdsa::model::Spacecraft(f.description));
                             })
      .def_property_readonly("appendages",
                             [](const SpacecraftFile& f) {
                               std::vector<std::string> n;
                               for (const auto& a : f.description.appendages) n.push_back(a.name);
                               return n;
                             })
      .def("__repr__", [](const SpacecraftFile& f) {
        return "<dsdsa.SpacecraftFile " + f.source + (f.title.empty() ? "" : ": " + f.title) + ">";
      });

  m.def("load", &load, py::arg("path"), py::arg("set") = std::vector<std::string>{},
        "Read and validate a spacecraft file; `set` overrides keys as dsdsa-sim --set "
        "(\"key.path=TOML value\").");
  m.def(
      "simulate",
      [](const std::string& path, const std::vector<std::string>& set,
         std::optional<double> theta_end_deg, std::optional<double> orbits,
         std::optional<double> step_deg, std::optional<double> rtol, std::optional<double> atol,
         std::optional<std::string> method, std::optional<double> angle_limit_deg,
         std::optional<double> minutes, std::optional<double> step_min) {
        return simulate(path, set,
                        {theta_end_deg, orbits, step_deg, rtol, atol, angle_limit_deg, method,
                         minutes, step_min});
      },
      py::arg("path"), py::kw_only(), py::arg("set") = std::vector<std::string>{},
      py::arg("theta_end_deg") = py::none(), py::arg("orbits") = py::none(),
      py::arg("step_deg") = py::none(), py::arg("rtol") = py::none(),
      py::arg("atol") = py::none(), py::arg("method") = py::none(),
      py::arg("angle_limit_deg") = py::none(), py::arg("minutes") = py::none(),
      py::arg("step_min") = py::none(),
      "Integrate a spacecraft file as dsdsa-sim does; a dict of numpy arrays keyed by dsdsa-sim's "
      "column names (theta_deg, pitch_deg, u1_x1_m, ...) and 'metadata'. A span in time: "
      "minutes and step_min (as --minutes, --step-min), not with theta_end_deg/orbits, step_deg.");
  m.def(
      "linearize",
      [](const std::string& path, const std::vector<std::string>& set, double at_minute,
         int equilibrium, const std::string& inputs, int starts, std::uint64_t seed) {
        if (inputs != "body" && inputs != "hinge")
          throw dsdsa::InputError("inputs: \"" + inputs + "\" is not \"body\" or \"hinge\"");
        dsdsa::run::LinearizeSettings s;
        s.at_minute = at_minute;
        s.equilibrium = equilibrium;
        s.starts = starts;
        s.seed = seed;
        s.inputs = inputs == "hinge" ? dsdsa::analysis::ControlInputs::BodyAndHingeTorques
                                     : dsdsa::analysis::ControlInputs::BodyTorques;
        const dsdsa::run::LinearModel lm = dsdsa::run::linearizeFile(load(path, set), s);
        py::dict out;
        out["states"] = lm.model.states;
        out["inputs"] = lm.model.inputs;
        out["A"] = lm.model.A;
        out["B"] = lm.model.B;
        out["about"] = lm.about;
        return out;
      },
      py::arg("path"), py::kw_only(), py::arg("set") = std::vector<std::string>{},
      py::arg("at_minute") = 0.0, py::arg("equilibrium") = 0, py::arg("inputs") = "body",
      py::arg("starts") = 200, py::arg("seed") = 1,
      "x' = A x + B u about a relative equilibrium, as dsdsa-linearize: a dict with 'states', "
      "'inputs', 'A', 'B' (numpy arrays, per rad of true anomaly) and 'about'.");
  m.def(
      "equilibria",
      [](const std::string& path, const std::vector<std::string>& set, double at_minute,
         int starts, std::uint64_t seed, bool stable_only) {
        dsdsa::run::EquilibriaRun r;
        r.file = path;
        r.sets = set;
        r.at_minute = at_minute;
        r.starts = starts;
        r.seed = seed;
        r.stable_only = stable_only;
        std::ostringstream out;
        std::vector<std::string> warnings;
        {
          py::gil_scoped_release release;
          dsdsa::run::writeEquilibriaTable(r, out, &warnings);
        }
        py::dict d = tableDict(out.str());
        d["warnings"] = warnings;
        return d;
      },
      py::arg("path"), py::kw_only(), py::arg("set") = std::vector<std::string>{},
      py::arg("at_minute") = 0.0, py::arg("starts") = 200, py::arg("seed") = 1,
      py::arg("stable_only") = false,
      "The relative equilibria as dsdsa-equilibria lists them: a dict by column name (numpy "
      "arrays, lists of str for the orientations and verdicts), 'metadata' and 'warnings'.");
  m.def("format_cell", &dsdsa::io::formatCell,
        "A number as the tools print it (12 significant digits; NaN is empty).");
}

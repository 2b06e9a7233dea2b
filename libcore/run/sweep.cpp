#include "run/sweep.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "dsdsa/version.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "number_text.hpp"
#include "run/tool_main.hpp"

namespace dsdsa::run {

namespace fs = std::filesystem;

std::size_t SweepGrid::size() const {
  std::size_t n = axes.empty() ? 0 : 1;
  for (const auto& a : axes) n *= static_cast<std::size_t>(a.count);
  return n;
}

std::vector<std::pair<std::string, double>> SweepGrid::point(std::size_t index) const {
  std::vector<std::pair<std::string, double>> p(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    const auto n = static_cast<std::size_t>(axes[k].count);
    p[k] = {axes[k].key, axes[k].values()[index % n]};
    index /= n;
  }
  return p;
}

std::vector<std::string> SweepGrid::overrides(std::size_t index) const {
  std::vector<std::string> sets;
  for (const auto& [key, value] : point(index)) sets.push_back(key + "=" + tomlNumber(value));
  return sets;
}

SweepGrid parseSweepGrid(const std::vector<std::string>& specs) {
  if (specs.empty()) throw InputError("--grid: at least one KEY=FROM:TO:N is needed");
  SweepGrid g;
  double points = 1;
  for (const std::string& s : specs) {
    analysis::ChartAxis a = analysis::parseChartAxis(s);
    for (const auto& other : g.axes)
      if (other.key == a.key) throw InputError("--grid " + s + ": the key is swept twice");
    points *= a.count;
    g.axes.push_back(std::move(a));
  }
  if (points > 1e6) throw InputError("--grid: more than 10^6 grid points");
  return g;
}

std::string shellQuote(const std::string& word) {
  const bool safe = !word.empty() && word.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=.,/:@%[]") == std::string::npos;
  if (safe) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string tomlNumber(double value) {
  // Integral values (within the doubles' exact integers) as TOML integers: an integer key
  // (appendage[1].modes_x) takes them, and a number key reads them as the same double.
  if (std::isfinite(value) && value == std::trunc(value) && std::abs(value) <= 0x1p53)
    return std::to_string(static_cast<long long>(value));
  std::string t = exactNumberText(value);
  if (t.find_first_of(".eE") == std::string::npos && std::isfinite(value)) t += ".0";
  return t;
}

std::string runTableName(std::size_t index) {
  std::string n = std::to_string(index);
  return "runs/" + std::string(n.size() < 6 ? 6 - n.size() : 0, '0') + n + ".tsv";
}

std::string runCommand(const std::string& sim, const std::string& file, const SweepGrid& grid,
                       std::size_t index, const std::vector<std::string>& sim_args,
                       const std::string& folder) {
  std::string cmd = shellQuote(sim) + " " + shellQuote(file);
  for (const std::string& set : grid.overrides(index)) cmd += " --set " + shellQuote(set);
  for (const std::string& a : sim_args) cmd += " " + shellQuote(a);
  return cmd + " -q -o " + shellQuote(folder + "/" + runTableName(index));
}

std::string slurmScript(const std::string& jobs_file, std::size_t count,
                        const std::string& folder) {
  // sbatch splits an #SBATCH line at blanks and reads '#', quotes, '\\' and '%' itself: a
  // folder with any of them is not put there; the script sends the output to the log itself.
  const bool plain = !folder.empty() && folder.find_first_not_of(
                                            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-+=.,/:@") == std::string::npos;
  const std::string logs = shellQuote(folder + "/logs");
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# dsdsa-sweep: one array task per grid point; line TASK_ID + 1 of the jobs file.\n"
    << "# Submit: sbatch " << shellQuote(folder + "/sweep.slurm")
    << "; when every task has ended: dsdsa-sweep --collect --out " << shellQuote(folder) << "\n"
    << "#SBATCH --job-name=dsdsa-sweep\n"
    << "#SBATCH --array=0-" << (count == 0 ? 0 : count - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (plain ? folder + "/logs/%a.out" : "/dev/null") << "\n"
    << "set -u\n";
  if (!plain)
    s << "# (the folder's name is not one word for sbatch: Slurm's own messages are not kept)\n"
      << "exec >>" << logs << "/\"$SLURM_ARRAY_TASK_ID\".out 2>&1\n";
  s << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << shellQuote(jobs_file) << ")\n"
    << "bash -c \"$line\"\n"
    << "echo $? > " << logs << "/\"$SLURM_ARRAY_TASK_ID\".status\n";
  return s.str();
}

std::vector<int> readJobLog(const std::string& path, std::size_t count) {
  std::vector<int> status(count, -1);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // Seq Host Starttime JobRuntime Send Receive Exitval Signal Command
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<std::string> cells;
    std::string c;
    while (std::getline(ls, c, '\t')) cells.push_back(c);
    if (cells.size() < 8) continue;
    const long seq = std::strtol(cells[0].c_str(), nullptr, 10);
    if (seq < 1 || static_cast<std::size_t>(seq) > count) continue;
    const int exitval = std::atoi(cells[6].c_str()), signal = std::atoi(cells[7].c_str());
    status[static_cast<std::size_t>(seq - 1)] = signal != 0 ? 128 + signal : exitval;
  }
  return status;
}

RunSummary summarize(const io::Table& t) {
  RunSummary s;
  auto maxAbs = [&](int col) {
    double m = 0;
    for (const auto& row : t.rows)
      if (std::isfinite(row[static_cast<std::size_t>(col)]))
        m = std::max(m, std::abs(row[static_cast<std::size_t>(col)]));
    return m;
  };
  std::map<int, double> u;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& name = t.columns[c];
    const int ci = static_cast<int>(c);
    if (name == "yaw_deg") s.max_abs_yaw_deg = maxAbs(ci);
    if (name == "roll_deg") s.max_abs_roll_deg = maxAbs(ci);
    if (name == "pitch_deg") s.max_abs_pitch_deg = maxAbs(ci);
    // Modal columns u<i>_<dir><j>_m (docs/model.md section 10).
    if (name.size() > 3 && name[0] == 'u' && name.ends_with("_m") &&
        name.find('_') != std::string::npos) {
      const int i = std::atoi(name.c_str() + 1);
      if (i > 0) u[i] = std::max(u[i], maxAbs(ci));
    }
  }
  s.max_abs_u_m.assign(u.begin(), u.end());
  s.final_jacobi_rel = std::numeric_limits<double>::quiet_NaN();
  const int j = t.column("jacobi_rel");
  if (j >= 0 && !t.rows.empty()) s.final_jacobi_rel = t.rows.back()[static_cast<std::size_t>(j)];
  return s;
}

void checkSweepWords(const SweepSpec& o, const std::string& sim) {
  auto check = [](const std::string& option, const std::string& word) {
    for (const char c : word)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        throw InputError(option + " " + io::escapeText(word) +
                         ": a control character is not allowed (a newline would end a line of "
                         "jobs.txt and start a command of its own)");
  };
  check("FILE", o.file);
  check("--out", o.folder);
  for (const std::string& g : o.grid) check("--grid", g);
  check("--sim", sim);
  for (const std::string& a : o.sim_args) check("the dsdsa-sim option after --", a);
  if (o.file == "-")
    throw InputError(
        "FILE -: every run reads the file, so standard input cannot be swept; "
        "give a file");
}

void checkSweepKeys(const SweepSpec& o, const SweepGrid& grid) {
  (void)io::loadSpacecraftFile(o.file, grid.overrides(0));  // validated by the reader
}

void makeSweepFolder(const std::string& folder) {
  std::error_code ec;
  for (const char* sub : {"runs", "logs"}) {
    fs::create_directories(fs::path(folder) / sub, ec);
    if (ec) throw InputError("--out " + folder + ": cannot make the folder: " + ec.message());
  }
}

void writeSweepFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw OutputError("cannot write " + path);
}

/// The sweep's own description in its folder; a folder holding another sweep is refused.
void writeSweepDescription(const SweepSpec& o) {
  std::string text = "file\t" + o.file + "\n";
  for (const auto& g : o.grid) text += "grid\t" + g + "\n";
  for (const auto& a : o.sim_args) text += "sim_arg\t" + a + "\n";
  const fs::path p = fs::path(o.folder) / "sweep.txt";
  if (fs::exists(p)) {
    std::ifstream in(p);
    const std::string old{std::istreambuf_iterator<char>(in), {}};
    if (old != text)
      throw InputError("--out " + o.folder +
                       ": the folder holds another sweep (its sweep.txt differs); use a new folder");
    return;
  }
  writeSweepFile(p.string(), text);
}

SweepSpec readSweepDescription(const std::string& folder) {
  std::ifstream in(fs::path(folder) / "sweep.txt");
  if (!in) throw InputError("--collect " + folder + ": no sweep.txt (not a dsdsa-sweep folder)");
  SweepSpec o;
  o.folder = folder;
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    const std::string k = line.substr(0, tab), v = line.substr(tab + 1);
    if (k == "file") o.file = v;
    if (k == "grid") o.grid.push_back(v);
    if (k == "sim_arg") o.sim_args.push_back(v);
  }
  return o;
}

/// Exit status per grid point: GNU parallel's job log, or the Slurm tasks' status files.
std::vector<int> sweepStatuses(const SweepSpec& o, std::size_t n) {
  std::vector<int> st = readJobLog(o.folder + "/joblog", n);
  for (std::size_t i = 0; i < n; ++i) {
    std::ifstream s(o.folder + "/logs/" + std::to_string(i) + ".status");
    if (st[i] < 0 && s) s >> st[i];
  }
  return st;
}

int writeSweepSummary(const SweepSpec& o, const SweepGrid& grid, std::ostream& out) {
  const std::size_t n = grid.size();
  const std::vector<int> st = sweepStatuses(o, n);
  std::vector<RunSummary> sums(n);
  int max_appendage = 0, failed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    failed += st[i] != 0;
    const fs::path t = fs::path(o.folder) / runTableName(i);
    if (!fs::exists(t)) continue;
    sums[i] = summarize(io::readTableFile(t));
    for (const auto& [app, u] : sums[i].max_abs_u_m) max_appendage = std::max(max_appendage, app);
  }
  std::vector<std::string> cols = {"run"};
  for (const auto& a : grid.axes) cols.push_back(a.key);
  cols.insert(cols.end(), {"exit_status", "max_abs_yaw_deg", "max_abs_roll_deg", "max_abs_pitch_deg"});
  for (int a = 1; a <= max_appendage; ++a) cols.push_back("max_abs_u" + std::to_string(a) + "_m");
  cols.push_back("jacobi_rel_final");
  std::vector<std::string> meta = {"dsdsa-sweep " + std::string(kVersion),
                                   "input: " + io::escapeText(o.file),
                                   "folder: " + io::escapeText(o.folder)};
  for (const auto& g : o.grid) meta.push_back("grid: " + io::escapeText(g));
  std::string args;
  for (const auto& a : o.sim_args) args += " " + shellQuote(a);
  meta.push_back("dsdsa-sim options:" + io::escapeText(args));
  meta.push_back("exit_status: dsdsa-sim's (0 ok, 2 bad input, 3 stopped; -1 not run); the summary "
                 "columns are empty for a run without a table");
  std::ofstream file(fs::path(o.folder) / "summary.tsv");
  for (std::ostream* os : {&out, static_cast<std::ostream*>(&file)}) {
    io::TableWriter w(*os, meta, cols);
    for (std::size_t i = 0; i < n; ++i) {
      const double nan = std::nan("");
      const bool have = fs::exists(fs::path(o.folder) / runTableName(i));
      std::vector<double> row = {static_cast<double>(i)};
      for (const auto& [k, v] : grid.point(i)) row.push_back(v);
      row.push_back(st[i]);
      const auto& s = sums[i];
      for (double v : {s.max_abs_yaw_deg, s.max_abs_roll_deg, s.max_abs_pitch_deg})
        row.push_back(have ? v : nan);
      for (int a = 1; a <= max_appendage; ++a) {
        double u = nan;
        for (const auto& [app, m] : s.max_abs_u_m)
          if (app == a) u = m;
        row.push_back(have ? u : nan);
      }
      row.push_back(have ? s.final_jacobi_rel : nan);
      w.row(row);
    }
  }
  return failed;
}

}  // namespace dsdsa::run

// dsdsa-compare: compare two dsdsa tables column by column over theta_deg.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dsdsa/version.hpp"
#include "dsdsa_error.hpp"
#include "io/compare.hpp"

namespace {

namespace fs = std::filesystem;
using dsdsa::InputError;

std::vector<std::string> splitColumns(const std::string& list) {
  std::vector<std::string> names;
  std::istringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (name.empty()) throw InputError("--columns '" + list + "': empty column name");
    names.push_back(name);
  }
  if (names.empty()) throw InputError("--columns: no column named");
  return names;
}

/// "pngcairo" if this gnuplot has it, else "png".
std::string pngTerminal() {
  FILE* p = popen("gnuplot -e 'set terminal' 2>&1", "r");
  if (!p) throw std::runtime_error("cannot run gnuplot");
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  if (pclose(p) != 0)
    throw std::runtime_error("gnuplot not found or failed ('gnuplot -e \"set terminal\"')");
  if (text.find("pngcairo") != std::string::npos) return "pngcairo";
  if (text.find(" png ") != std::string::npos) return "png";
  throw std::runtime_error("gnuplot has neither a pngcairo nor a png terminal");
}

int runGnuplot(const std::string& script_path) {
  const char* argv[] = {"gnuplot", script_path.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Renders the comparison to out_png via a temp script and out_png.tmp, then renames.
void plot(const dsdsa::io::Comparison& c, const dsdsa::io::Table& a, const dsdsa::io::Table& b,
          const std::string& out_png) {
  const std::string tmp_png = out_png + ".tmp";
  std::string script_path = (fs::temp_directory_path() / "dsdsa-compare-XXXXXX.gp").string();
  const int fd = mkstemps(script_path.data(), 3);
  if (fd < 0) throw std::runtime_error("cannot create a temporary gnuplot script");
  close(fd);
  {
    std::ofstream script(script_path);
    script << dsdsa::io::gnuplotScript(c, a, b, pngTerminal(), tmp_png);
  }
  const int rc = runGnuplot(script_path);
  fs::remove(script_path);
  std::error_code ec;
  if (rc != 0 || !fs::exists(tmp_png) || fs::file_size(tmp_png, ec) == 0) {
    fs::remove(tmp_png, ec);
    throw std::runtime_error("gnuplot failed to render " + out_png);
  }
  fs::rename(tmp_png, out_png);
}

int run(int argc, char** argv) {
  CLI::App app{
      "Compare two dsdsa tables column by column: B is interpolated linearly onto A's\n"
      "theta_deg samples over the common theta_deg range. Prints one row per column:\n"
      "column, max_abs_diff, rms_diff, theta_at_max_deg, max_abs_A, rel_err."};
  std::string path_a, path_b, columns, plot_path;
  double tol = 0.0;
  bool quiet = false;
  app.add_option("A", path_a, "reference table (file, or - for stdin)")->required();
  app.add_option("B", path_b, "table to compare (file, or - for stdin; at most one -)")->required();
  app.add_option("--columns", columns,
                 "comma-separated columns (default: all in both but theta_deg, orbit, t_min)");
  const auto* tol_opt = app.add_option("--tol", tol, "exit 1 if any max_abs_diff exceeds X")
                            ->check(CLI::NonNegativeNumber);
  app.add_option("--plot", plot_path, "draw A (lines) and B (points) per column into OUT.png");
  app.add_flag("-q,--quiet", quiet, "print no table and no notes; errors and --tol failures only");
  app.set_version_flag("--version", std::string(dsdsa::kVersion));
  app.footer(
      "Example:\n"
      "  dsdsa-sim data/ch5/case1.toml | dsdsa-compare - <(dsdsa-butenin data/ch5/case1.toml) \\\n"
      "      --columns pitch_deg,u1_x1_m --tol 0.05\n"
      "Exit status: 0 ok, 1 a column exceeds --tol, 2 bad input or options, 4 plot failed.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (path_a == "-" && path_b == "-") throw InputError("at most one input may be '-' (stdin)");
    const auto a = dsdsa::io::readTableFile(path_a);
    const auto b = dsdsa::io::readTableFile(path_b);
    const auto names = columns.empty() ? dsdsa::io::defaultColumns(a, b) : splitColumns(columns);
    const auto cmp = dsdsa::io::compareTables(a, b, names);
    if (!plot_path.empty()) {
      const auto dir = fs::absolute(plot_path).parent_path();
      if (!fs::is_directory(dir))
        throw InputError("--plot " + plot_path + ": no directory " + dir.string());
    }
    const std::optional<double> tolerance = tol_opt->count() ? std::optional(tol) : std::nullopt;
    if (!quiet) {
      dsdsa::io::writeComparison(std::cout, cmp, a, b, tolerance);
      std::cout.flush();
      if (cmp.outside_range > 0)
        std::cerr << "dsdsa-compare: note: " << cmp.outside_range << " samples of " << a.source
                  << " outside the theta_deg range of " << b.source << " skipped\n";
    }
    if (!plot_path.empty()) plot(cmp, a, b, plot_path);
    if (tolerance) {
      const auto failing = dsdsa::io::failingColumns(cmp, *tolerance);
      if (!failing.empty()) {
        std::cerr << "dsdsa-compare: max_abs_diff exceeds --tol " << tol << " in:";
        for (const auto& d : cmp.columns) {
          if (std::ranges::find(failing, d.column) == failing.end()) continue;
          std::cerr << ' ' << d.column
                    << (d.samples ? " (" + dsdsa::io::formatCell(d.max_abs_diff) + ")"
                                  : std::string(" (nothing compared)"));
        }
        std::cerr << '\n';
        return 1;
      }
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "dsdsa-compare: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dsdsa-compare: " << e.what() << '\n';
    return 4;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // e.g. while setting up the command line
    std::cerr << "dsdsa-compare: " << e.what() << '\n';
    return 4;
  }
}

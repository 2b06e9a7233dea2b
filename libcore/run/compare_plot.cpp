#include "run/compare_plot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "dsdsa_error.hpp"
#include "io/table.hpp"

extern char** environ;

namespace dsdsa::run {
namespace fs = std::filesystem;

namespace {

/// "pngcairo" if this gnuplot has it, else "png".
std::string pngTerminal() {
  FILE* p = popen("gnuplot -e 'set terminal' 2>&1", "r");
  if (!p) throw PlotError("cannot run gnuplot");
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  if (pclose(p) != 0)
    throw PlotError("gnuplot not found or failed ('gnuplot -e \"set terminal\"')");
  if (text.find("pngcairo") != std::string::npos) return "pngcairo";
  if (text.find(" png ") != std::string::npos) return "png";
  throw PlotError("gnuplot has neither a pngcairo nor a png terminal");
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

}  // namespace

void checkPlotTarget(const std::string& out_png) {
  for (const char ch : out_png)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      throw InputError("--plot " + io::escapeText(out_png) +
                       ": a control character in the file name is not allowed");
  const auto dir = fs::absolute(out_png).parent_path();
  if (!fs::is_directory(dir))
    throw InputError("--plot " + out_png + ": no directory " + dir.string());
  std::error_code ec;
  const fs::file_status st = fs::status(out_png, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError("--plot " + out_png + ": not a regular file (it is not replaced)");
}

void plotComparison(const io::Comparison& c, const io::Table& a, const io::Table& b,
                    const std::string& out_png) {
  checkPlotTarget(out_png);
  const std::string tmp_png = out_png + ".tmp";
  std::string script;
  try {
    script = io::gnuplotScript(c, a, b, pngTerminal(), tmp_png);
  } catch (const std::runtime_error& e) {  // nothing to plot
    throw PlotError(e.what());
  }
  std::string script_path = (fs::temp_directory_path() / "dsdsa-compare-XXXXXX.gp").string();
  const int fd = mkstemps(script_path.data(), 3);
  if (fd < 0) throw PlotError("cannot create a temporary gnuplot script");
  close(fd);
  std::error_code ec;
  {
    std::ofstream out(script_path);
    out << script;
    out.close();
    if (!out) {
      fs::remove(script_path, ec);
      throw PlotError("cannot write the temporary gnuplot script " + script_path);
    }
  }
  const int rc = runGnuplot(script_path);
  fs::remove(script_path, ec);
  if (rc != 0 || !fs::exists(tmp_png) || fs::file_size(tmp_png, ec) == 0) {
    fs::remove(tmp_png, ec);
    throw PlotError("gnuplot failed to render " + out_png);
  }
  fs::rename(tmp_png, out_png, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp_png, ec2);
    throw PlotError("cannot rename " + tmp_png + " to " + out_png + ": " + ec.message());
  }
}

}  // namespace dsdsa::run

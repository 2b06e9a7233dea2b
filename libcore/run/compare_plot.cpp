#include "run/compare_plot.hpp"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "dsdsa_error.hpp"
#include "io/table.hpp"
#include "run/interrupt.hpp"
#include "run/output_file.hpp"
#include "run/tool_main.hpp"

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
  const std::string terminal = pngTerminal();
  // gnuplot writes into a file made here, new (O_EXCL): never through a link planted at its
  // name. The script goes to a private temporary file too.
  TemporaryFile png;
  TemporaryFile script;
  auto cleanup = [&] {
    for (TemporaryFile* f : {&png, &script})
      if (!f->path.empty()) {
        if (f->fd >= 0) ::close(f->fd);
        ::unlink(f->path.c_str());
      }
  };
  try {
    png = createTemporaryBeside(out_png);
    const TemporaryFileGuard guard(png.path);  // SIGINT, SIGTERM: removed (run/interrupt.hpp)
    script.path = (fs::temp_directory_path() / "dsdsa-compare-XXXXXX.gp").string();
    script.fd = ::mkstemps(script.path.data(), 3);
    if (script.fd < 0) {
      script.path.clear();
      throw PlotError("cannot create a temporary gnuplot script");
    }
    std::string text;
    try {
      text = io::gnuplotScript(c, a, b, terminal, png.path);
    } catch (const std::runtime_error& e) {  // nothing to plot
      throw PlotError(e.what());
    }
    if (writeFully(script.fd, text.data(), text.size()) != 0 || ::close(script.fd) != 0) {
      script.fd = -1;
      throw PlotError("cannot write the temporary gnuplot script " + script.path);
    }
    script.fd = -1;
    const int rc = runGnuplot(script.path);
    struct stat st {};
    if (rc != 0 || ::fstat(png.fd, &st) != 0 || st.st_size == 0)
      throw PlotError("gnuplot failed to render " + out_png);
    if (::fchmod(png.fd, replacementMode(out_png)) != 0 || ::close(png.fd) != 0) {
      png.fd = -1;
      throw PlotError("cannot write " + png.path);
    }
    png.fd = -1;
    if (::rename(png.path.c_str(), out_png.c_str()) != 0)
      throw PlotError("cannot rename " + png.path + " to " + out_png + ": " + std::strerror(errno));
    png.path.clear();  // renamed: nothing to remove
    cleanup();
  } catch (const OutputError& e) {
    cleanup();
    throw PlotError(e.what());
  } catch (...) {
    cleanup();
    throw;
  }
}

}  // namespace dsdsa::run

#include "run/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "dsdsa_error.hpp"
#include "run/interrupt.hpp"
#include "run/tool_main.hpp"

namespace dsdsa::run {
namespace fs = std::filesystem;

namespace {

/// The file the table lands in: the target of a symlink (one level after another).
fs::path resolvedTarget(const std::string& path) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path t = fs::weakly_canonical(fs::absolute(path), ec);
    if (!ec) return t;
  }
  return fs::path(path);
}

}  // namespace

void checkOutputTarget(const std::string& path) {
  const fs::path target = resolvedTarget(path);
  const auto dir = fs::absolute(target).parent_path();
  if (!fs::is_directory(dir)) throw InputError("-o " + path + ": no directory " + dir.string());
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError("-o " + path + ": not a regular file (a directory, FIFO or device is not " +
                     "replaced)");
}

void writeOutputFile(const std::string& path, const std::function<void(std::ostream&)>& write) {
  checkOutputTarget(path);
  const fs::path target = resolvedTarget(path);
  const std::string tmp = target.string() + ".tmp" + std::to_string(::getpid());
  const TemporaryFileGuard guard(tmp);  // SIGINT, SIGTERM: removed (run/interrupt.hpp)
  auto cleanup = [&] {
    std::error_code ec;
    fs::remove(tmp, ec);
  };
  try {
    {
      std::ofstream os(tmp, std::ios::binary);
      if (!os) throw OutputError("cannot write " + tmp + ": " + std::strerror(errno));
      write(os);
      os.flush();
      if (!os) throw OutputError("cannot write " + tmp);
      os.close();
      if (!os) throw OutputError("cannot write " + tmp + " (close)");
    }
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0) ::chmod(tmp.c_str(), st.st_mode & 07777);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec)
      throw OutputError("cannot rename " + tmp + " to " + target.string() + ": " + ec.message());
  } catch (...) {
    cleanup();
    throw;
  }
}

}  // namespace dsdsa::run

#include "run/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <streambuf>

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

/// An output stream buffer over a descriptor; a failed write fails the stream, its errno kept.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    if (error_ == 0) error_ = writeFully(fd_, pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buf_, buf_ + sizeof buf_);
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  char buf_[1 << 16];
};

std::string errnoText(int e) { return e != 0 ? std::string(": ") + std::strerror(e) : ""; }

}  // namespace

int writeFully(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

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

void checkNotAnInput(const std::string& option, const std::string& out,
                     const std::vector<std::string>& inputs) {
  struct stat o {};
  if (::stat(out.c_str(), &o) != 0) return;  // a new file is nobody's input
  for (const std::string& in : inputs) {
    struct stat i {};
    if ((in == "-" ? ::fstat(STDIN_FILENO, &i) : ::stat(in.c_str(), &i)) != 0) continue;
    if (i.st_dev == o.st_dev && i.st_ino == o.st_ino)
      throw InputError(option + " " + out + ": is the input " +
                       (in == "-" ? std::string("(standard input)") : in) +
                       " (the output would replace it); write the output elsewhere");
  }
}

TemporaryFile createTemporaryBeside(const std::string& target) {
  const fs::path t(target);
  constexpr std::size_t kSuffix = std::char_traits<char>::length(".tmpXXXXXX");
  const std::string name = t.filename().string().substr(0, NAME_MAX - kSuffix);
  TemporaryFile f;
  f.path = (t.parent_path() / (name + ".tmpXXXXXX")).string();
  f.fd = ::mkostemp(f.path.data(), O_CLOEXEC);  // O_CREAT | O_EXCL, mode 0600
  if (f.fd < 0)
    throw OutputError("cannot create a temporary file beside " + target + errnoText(errno));
  return f;
}

mode_t replacementMode(const std::string& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) return st.st_mode & 07777;
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

void writeOutputFile(const std::string& path, const std::function<void(std::ostream&)>& write) {
  checkOutputTarget(path);
  const std::string target = resolvedTarget(path).string();
  TemporaryFile tmp = createTemporaryBeside(target);
  auto cleanup = [&] {
    if (tmp.fd >= 0) ::close(tmp.fd);
    ::unlink(tmp.path.c_str());
  };
  try {
    const TemporaryFileGuard guard(tmp.path);  // SIGINT, SIGTERM: removed (run/interrupt.hpp)
    {
      DescriptorBuffer buf(tmp.fd);
      std::ostream os(&buf);
      write(os);
      os.flush();
      if (!os) throw OutputError("cannot write " + tmp.path + errnoText(buf.error()));
    }
    if (::fchmod(tmp.fd, replacementMode(target)) != 0)
      throw OutputError("cannot set the mode of " + tmp.path + errnoText(errno));
    const int fd = tmp.fd;
    tmp.fd = -1;
    if (::close(fd) != 0)
      throw OutputError("cannot write " + tmp.path + " (close)" + errnoText(errno));
    if (::rename(tmp.path.c_str(), target.c_str()) != 0)
      throw OutputError("cannot rename " + tmp.path + " to " + target + errnoText(errno));
  } catch (...) {
    cleanup();
    throw;
  }
}

}  // namespace dsdsa::run

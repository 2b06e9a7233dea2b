#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <streambuf>

#include "dsdsa_error.hpp"
#include "io/table.hpp"

namespace dsdsa::io {
namespace {

std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

/// Reads the descriptor through a buffer, at most max_bytes in all.
class InputFile::Buffer : public std::streambuf {
 public:
  Buffer(int fd, bool owned, std::string name, std::size_t max_bytes, std::string_view kind)
      : fd_(fd),
        owned_(owned),
        name_(std::move(name)),
        left_(max_bytes),
        max_(max_bytes),
        kind_(kind) {}
  ~Buffer() override {
    if (owned_) ::close(fd_);
  }

  /// Up to `size` bytes into `to`, 0 at the end; InputError past max_bytes or on an error.
  std::size_t readSome(char* to, std::size_t size) {
    if (left_ == 0) {
      char extra;
      if (readFd(&extra, 1) > 0)
        throw InputError(name_ + ": more than " + mebibytes(max_) + ", the most " + kind_ +
                         " may hold");
      return 0;
    }
    const std::size_t n = readFd(to, std::min(size, left_));
    left_ -= n;
    return n;
  }

 protected:
  int_type underflow() override {
    const std::size_t n = readSome(buf_, sizeof buf_);
    if (n == 0) return traits_type::eof();
    setg(buf_, buf_, buf_ + n);
    return traits_type::to_int_type(buf_[0]);
  }

 private:
  std::size_t readFd(char* to, std::size_t size) {
    for (;;) {
      const ssize_t n = ::read(fd_, to, size);
      if (n >= 0) return static_cast<std::size_t>(n);
      if (errno != EINTR) throw InputError(name_ + ": cannot read: " + std::strerror(errno));
    }
  }

  int fd_;
  bool owned_;
  std::string name_;
  std::size_t left_, max_;
  std::string kind_;
  char buf_[1 << 16];
};

InputFile::InputFile(const std::string& path, std::size_t max_bytes, std::string_view kind)
    : stream_(nullptr) {
  const std::string name = escapeText(path);
  if (path.find('\0') != std::string::npos)
    throw InputError(name + ": a NUL byte in the file name");
  int fd = STDIN_FILENO;
  if (path != "-") {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) throw InputError(name + ": cannot open: " + std::strerror(errno));
    struct stat st {};
    std::string refused;
    if (::fstat(fd, &st) != 0)
      refused = std::string("cannot read: ") + std::strerror(errno);
    else if (S_ISDIR(st.st_mode))
      refused = "is a directory, not " + std::string(kind);
    else if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
      refused = "is a device or a socket, not " + std::string(kind) + " (a file, a pipe, or -)";
    else if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes)
      refused = "holds more than " + mebibytes(max_bytes) + ", the most " + std::string(kind) +
                " may hold";
    if (!refused.empty()) {
      ::close(fd);
      throw InputError(name + ": " + refused);
    }
  }
  buffer_ =
      std::make_unique<Buffer>(fd, path != "-", path == "-" ? "<stdin>" : name, max_bytes, kind);
  stream_.rdbuf(buffer_.get());
  stream_.exceptions(std::ios::badbit);
}

InputFile::~InputFile() = default;

std::istream& InputFile::stream() { return stream_; }

std::string InputFile::readAll() {
  std::string text;
  char chunk[1 << 16];
  for (std::size_t n; (n = buffer_->readSome(chunk, sizeof chunk)) > 0;) text.append(chunk, n);
  return text;
}

}  // namespace dsdsa::io

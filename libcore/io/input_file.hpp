#pragma once
// What the tools read (a spacecraft file, a table): a regular file, a FIFO (what <(...) gives)
// or "-" (standard input), never a directory, a device or a socket, and never more than a
// stated size: an endless or a huge input is bad input, not a read until memory runs out
// (docs/dsdsa-tools.md, "Inputs").
#include <cstddef>
#include <istream>
#include <memory>
#include <string>
#include <string_view>

namespace dsdsa::io {

/// The most a spacecraft file may hold: 16 MiB (the data files hold a few KB).
inline constexpr std::size_t kMaxSpacecraftFileBytes = std::size_t{16} << 20;
/// The most a table may hold: 256 MiB (some 2 million rows of a dsdsa-sim run).
inline constexpr std::size_t kMaxTableBytes = std::size_t{256} << 20;

/// An input open for reading. The constructor throws InputError naming the path for a NUL in
/// it, a file that cannot be opened, a directory, a device, a socket, or a regular file over
/// `max_bytes`; reading throws InputError for a read error or more than `max_bytes` (a pipe).
class InputFile {
 public:
  /// `kind` names what the input is in the messages, e.g. "a spacecraft file".
  InputFile(const std::string& path, std::size_t max_bytes, std::string_view kind);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  /// The input as a stream (its buffer throws the InputError; exceptions(badbit) is set, so
  /// that std::getline passes it on).
  std::istream& stream();
  /// The whole input.
  std::string readAll();

 private:
  class Buffer;
  std::unique_ptr<Buffer> buffer_;
  std::istream stream_;
};

}  // namespace dsdsa::io

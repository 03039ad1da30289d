// pitch::learning input files: the rule of input_file.h (POSIX open with O_NONBLOCK, fstat).
#include "learning/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace pitch::learning {
namespace {

/// What a non-regular file is, for the message.
std::string type_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISCHR(mode)) return "not a regular file (a character device)";
  if (S_ISBLK(mode)) return "not a regular file (a block device)";
  if (S_ISFIFO(mode)) return "not a regular file (a FIFO)";
  if (S_ISSOCK(mode)) return "not a regular file (a socket)";
  return "not a regular file";
}

std::string too_large(std::uint64_t size, std::uint64_t max_bytes) {
  return std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
         " a pitch file of this kind may have";
}

}  // namespace

InputFileError::InputFileError(const std::string& path, const std::string& reason)
    : std::runtime_error(path + ": " + reason), path_(path), reason_(reason) {}

std::string input_file_problem(const std::filesystem::path& path, std::uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT) return "cannot open file (it does not exist)";
    return std::string("cannot open file: ") + std::strerror(err);
  }
  if (!S_ISREG(st.st_mode)) return type_of(st.st_mode);
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    return too_large(static_cast<std::uint64_t>(st.st_size), max_bytes);
  return "";
}

std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  const std::string name = path.string();
  // Refused before the open when the name is visibly not a regular file; O_NONBLOCK so that a
  // FIFO swapped in between cannot block the open either, and fstat decides on the open file.
  if (const std::string why = input_file_problem(path, max_bytes); !why.empty())
    throw InputFileError(name, why);
  const int fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw InputFileError(name, std::string("cannot open file: ") + std::strerror(err));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputFileError(name, "cannot stat the open file");
  if (!S_ISREG(st.st_mode)) throw InputFileError(name, type_of(st.st_mode));
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes) throw InputFileError(name, too_large(size, max_bytes));
  std::string out(static_cast<std::size_t>(size), '\0');
  std::size_t at = 0;
  while (true) {
    if (at == out.size()) {
      // The file may have grown since fstat: read on, within the bound.
      if (out.size() >= max_bytes) {
        char extra = 0;
        const ssize_t r = ::read(fd, &extra, 1);
        if (r > 0) throw InputFileError(name, too_large(out.size() + 1, max_bytes));
        break;
      }
      out.resize(std::min<std::uint64_t>(max_bytes, out.size() + 65536));
    }
    const ssize_t r = ::read(fd, out.data() + at, out.size() - at);
    if (r < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      throw InputFileError(name, std::string("read failed: ") + std::strerror(err));
    }
    if (r == 0) break;
    at += static_cast<std::size_t>(r);
  }
  out.resize(at);
  return out;
}

}  // namespace pitch::learning

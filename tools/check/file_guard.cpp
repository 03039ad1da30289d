#include "tools/check/file_guard.h"

#include <fcntl.h>
#include <unistd.h>

#include <system_error>

namespace pitch::report {
namespace {

namespace fs = std::filesystem;

std::string type_problem(const fs::file_status& st) {
  switch (st.type()) {
    case fs::file_type::regular:
    case fs::file_type::not_found:
      return "";
    case fs::file_type::directory:
      return "is a directory";
    case fs::file_type::symlink:
      return "is a symbolic link (name the file itself)";
    case fs::file_type::character:
      return "is a character device";
    case fs::file_type::block:
      return "is a block device";
    case fs::file_type::fifo:
      return "is a FIFO";
    case fs::file_type::socket:
      return "is a socket";
    default:
      return "is not a regular file";
  }
}

/// The first `n` bytes of a regular file (opened without blocking, not following a link).
std::string head(const fs::path& path, std::size_t n) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return "";
  std::string out(n, '\0');
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, out.data() + got, n - got);
    if (r <= 0) break;
    got += static_cast<std::size_t>(r);
  }
  ::close(fd);
  out.resize(got);
  return out;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

std::string replace_problem(const fs::path& path, const std::vector<std::string>& markers,
                            const std::string& what, const std::vector<fs::path>& protected_files) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec && st.type() != fs::file_type::not_found) return "cannot be examined: " + ec.message();
  if (std::string p = type_problem(st); !p.empty()) return p + ": refusing to replace it";
  if (st.type() == fs::file_type::not_found) return "";
  for (const fs::path& f : protected_files)
    if (same_file(path, f)) return "is the check file " + f.string() + ": refusing to replace it";
  const std::string start = head(path, 4096);
  bool proven = false;
  for (const std::string& m : markers) proven = proven || start.find(m) != std::string::npos;
  if (!proven)
    return "exists and is not " + what +
           ": refusing to replace it (remove it or name another file)";
  return "";
}

std::string golden_write_problem(const fs::path& golden, const fs::path& check_file) {
  std::error_code ec;
  const fs::path folder = fs::weakly_canonical(fs::absolute(check_file).parent_path(), ec);
  const fs::path target = fs::weakly_canonical(fs::absolute(golden), ec);
  if (ec) return "cannot be resolved: " + ec.message();
  const fs::path rel = target.lexically_relative(folder);
  if (rel.empty() || *rel.begin() == "..")
    return "lies outside the check file's folder " + folder.string() +
           ": --update-golden writes goldens only beside their check file";
  return replace_problem(golden, {"format: pitch-golden "}, "a pitch golden file", {check_file});
}

std::string input_file_problem(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "does not exist";
  if (st.type() != fs::file_type::regular) {
    const std::string p = type_problem(st);
    return p.empty() ? "is not a regular file" : p;
  }
  return "";
}

}  // namespace pitch::report

#include "tools/check/file_guard.h"

#include "learning/input_file.h"
#include "tools/runs/output_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <system_error>

namespace pitch::check {
namespace {

namespace fs = std::filesystem;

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
  // The one writing rule of pitch (tools/runs/output_files.h) decides the file types: no
  // device, FIFO, socket, directory or symlink, a parent that is a directory.
  if (std::string p = runs::output_file_problem(path); !p.empty())
    return (p.rfind("it ", 0) == 0 ? p.substr(3) : p) + ": refusing to replace it";
  std::error_code ec;
  if (fs::symlink_status(path, ec).type() == fs::file_type::not_found) return "";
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
  // The one reader rule (learning/input_file.h); size bounds are the reader's own.
  return learning::input_file_problem(path, UINT64_MAX);
}

}  // namespace pitch::check

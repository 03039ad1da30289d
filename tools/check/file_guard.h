// pitch::check files `pitch check` may replace: a JUnit file or a golden is rewritten only when
// it is absent or a regular file that pitch can prove it wrote (its own marker in its first
// bytes), never a device, a FIFO, a symbolic link, a directory or the check file itself; a
// golden only inside its check file's folder. The file types are the run engine's one writing
// rule (runs::output_file_problem); this adds what only checks know (markers found anywhere in
// the first 4 KB, the check file itself, the check's folder).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pitch::check {

/// Why `path` is not a file pitch may create or replace ("" when it may): it must be absent or
/// a regular file (not followed through a symbolic link) whose first 4 KB hold one of
/// `markers`, and not one of `protected_files` (the same file by another name too). `what`
/// names it in the reason ("a pitch JUnit file").
std::string replace_problem(const std::filesystem::path& path,
                            const std::vector<std::string>& markers, const std::string& what,
                            const std::vector<std::filesystem::path>& protected_files);

/// Why a golden at `golden` may not be written for the check file `check_file` ("" when it
/// may): it must lie inside the check file's folder (no `..` out of it, no symbolic link
/// leading out), and replace_problem must hold for a pitch golden.
std::string golden_write_problem(const std::filesystem::path& golden,
                                 const std::filesystem::path& check_file);

/// Why `path` may not be read as an input file ("" when it may): it must be a regular file
/// (a FIFO or a device would block or never end).
std::string input_file_problem(const std::filesystem::path& path);

}  // namespace pitch::check

#include "tools/runs/output_files.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include "learning/input_file.h"
#include "tools/runs/errors.h"

namespace pitch::runs {
namespace fs = std::filesystem;
namespace {

/// The directory as given, for messages ("." for an empty path).
std::string shown(const fs::path& dir) {
  return dir.empty() ? std::string(".") : dir.string();
}

}  // namespace

std::string read_file(const fs::path& path, std::uint64_t max_bytes) {
  try {
    return learning::read_input_file(path, max_bytes);
  } catch (const learning::InputFileError& e) {
    throw InputError(e.what());
  }
}

std::string output_file_problem(const fs::path& path, std::string_view signature) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    // Absent: the parent must be a directory (or absent, to be created by the caller).
    struct stat ps {};
    const fs::path parent = path.parent_path();
    if (!parent.empty() && ::stat(parent.c_str(), &ps) == 0 && !S_ISDIR(ps.st_mode))
      return parent.string() + " is not a directory";
    return "";
  }
  if (S_ISLNK(st.st_mode)) {
    struct stat target {};
    if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode))
      return "it is a symlink to something that is not a regular file";
    return "it is a symlink (pitch writes none; it would replace the link)";
  }
  if (S_ISDIR(st.st_mode)) return "it is a directory";
  if (S_ISCHR(st.st_mode)) return "it is a character device";
  if (S_ISBLK(st.st_mode)) return "it is a block device";
  if (S_ISFIFO(st.st_mode)) return "it is a FIFO";
  if (S_ISSOCK(st.st_mode)) return "it is a socket";
  if (!S_ISREG(st.st_mode)) return "it is not a regular file";
  if (signature.empty()) return "";
  // The proof: the first bytes of the existing file are the signature of pitch's file type.
  std::string head;
  try {
    head = learning::read_input_file(path, UINT64_MAX).substr(0, signature.size());
  } catch (const learning::InputFileError& e) {
    return "it exists and cannot be read (" + e.reason() + ")";
  }
  if (head != signature)
    return "it exists and is not a file pitch wrote (it does not begin with the pitch "
           "signature of its kind); remove it or choose another path";
  return "";
}

void check_output_file(const fs::path& path, std::string_view signature) {
  if (const std::string why = output_file_problem(path, signature); !why.empty())
    throw InputError(path.string() + ": will not write: " + why);
}

void write_output_file(const fs::path& path, std::string_view content, std::string_view signature) {
  if (content.substr(0, signature.size()) != signature)
    throw std::logic_error(path.string() + ": content does not begin with its signature");
  check_output_file(path, signature);
  learning::write_file_atomic(path, content);
}

void write_file_atomic(const fs::path& path, std::string_view content) {
  write_output_file(path, content);
}

void write_file_atomic(const fs::path& path, std::span<const std::uint8_t> content) {
  check_output_file(path);
  learning::write_file_atomic(path, content);
}

bool is_pitch_temporary(const std::string& name) {
  return name == ".pitch-write-test" || learning::is_atomic_temporary(name);
}

nlohmann::json directory_manifest(std::string_view what) {
  return {
      {"format", kManifestFormat}, {"what", std::string(what)}, {"pitch_version", PITCH_VERSION}};
}

std::string manifest_problem(const nlohmann::json& m, std::string_view what) {
  if (!m.is_object()) return "manifest.json is not a JSON object";
  if (!m.contains("format")) {
    // Before "format" and "what": a run's manifest with its pitch version and command.
    const bool legacy = m.contains("pitch_version") && m["pitch_version"].is_string() &&
                        m.contains("command_line") && m["command_line"].is_string() &&
                        m.contains("kind") && (m["kind"] == "train" || m["kind"] == "simulate");
    if (legacy && what == "run") return "";
    return "manifest.json is not a pitch manifest (no \"format\": \"" +
           std::string(kManifestFormat) + "\")";
  }
  if (m["format"] != kManifestFormat)
    return "manifest.json is not a pitch manifest (/format is not \"" +
           std::string(kManifestFormat) + "\")";
  if (!m.contains("what") || !m["what"].is_string()) return "manifest.json has no /what string";
  if (m["what"].get<std::string>() != what)
    return "manifest.json says it is a pitch " + m["what"].get<std::string>() +
           " directory, not a " + std::string(what) + " directory";
  if (!m.contains("pitch_version") || !m["pitch_version"].is_string())
    return "manifest.json has no /pitch_version string";
  return "";
}

std::string output_dir_problem(const fs::path& dir, std::string_view what) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) {
    // Absent: every existing ancestor must be a directory.
    for (fs::path p = dir.parent_path(); !p.empty(); p = p.parent_path()) {
      const fs::file_status ps = fs::status(p, ec);
      if (fs::exists(ps)) {
        if (!fs::is_directory(ps))
          return p.string() + " exists and is not a directory, so " + shown(dir) +
                 " cannot be created";
        break;
      }
      if (p == p.parent_path()) break;
    }
    return "";
  }
  if (!fs::is_directory(st))
    return "exists and is not a directory (a " + std::string(what) +
           " directory is needed); choose another --out";
  bool has_manifest = false;
  std::string foreign;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == kManifestFile)
      has_manifest = true;
    else if (!is_pitch_temporary(name) && foreign.empty())
      foreign = name;
  }
  if (ec) return "cannot list the directory: " + ec.message();
  if (!has_manifest) {
    if (foreign.empty()) return "";  // empty, or only pitch's leftovers of a killed command
    return "directory exists, is not empty and is not a pitch " + std::string(what) +
           " directory (no manifest.json, holds " + foreign + "); choose another --out";
  }
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(read_file(dir / kManifestFile, 1 << 20));
  } catch (const std::exception&) {
    return "is not a pitch " + std::string(what) +
           " directory (manifest.json is not a pitch manifest: unreadable or not JSON); choose "
           "another --out";
  }
  const std::string why = manifest_problem(m, what);
  if (!why.empty())
    return "is not a pitch " + std::string(what) + " directory (" + why + "); choose another --out";
  return "";
}

void prepare_output_dir(const fs::path& dir, std::string_view what) {
  const std::string why = output_dir_problem(dir, what);
  if (!why.empty()) throw InputError(shown(dir) + ": " + why);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().filename() == kManifestFile) continue;
      fs::remove_all(entry.path(), ec);
      if (ec) throw std::runtime_error(entry.path().string() + ": cannot remove: " + ec.message());
    }
  } else {
    fs::create_directories(dir, ec);
    if (ec) {
      // No permission, a read-only or full file system: the machine refuses, not the input.
      const auto e = static_cast<std::errc>(ec.value());
      const std::string what = shown(dir) + ": cannot create directory: " + ec.message();
      if (e == std::errc::permission_denied || e == std::errc::operation_not_permitted ||
          e == std::errc::read_only_file_system || e == std::errc::no_space_on_device)
        throw std::runtime_error(what);
      throw InputError(what);
    }
  }
  // The mark first (it replaces an old manifest atomically): from here on the directory is
  // pitch's whatever happens. It also proves that the directory is writable.
  nlohmann::json mark = directory_manifest(what);
  mark["complete"] = false;
  try {
    write_file_atomic(dir / kManifestFile, mark.dump(2) + "\n");
  } catch (const std::runtime_error& e) {
    throw InputError(shown(dir) + ": directory is not writable (" + e.what() + ")");
  }
}

void prepare_run_dir(const fs::path& dir) {
  prepare_output_dir(dir, "run");
}

void check_path_name(const std::string& name, const std::string& where) {
  auto bad = [&](const std::string& why) {
    throw InputError(where + ": '" + name + "' cannot name a directory: " + why);
  };
  if (name.empty()) bad("it is empty");
  if (name.size() > 128) bad("longer than 128 bytes");
  if (name == "." || name == "..") bad("it is . or ..");
  if (name.front() == '.') bad("it starts with a dot");
  for (unsigned char c : name) {
    if (c == '/' || c == '\\') bad("it holds a path separator");
    if (c < 0x20 || c == 0x7f) bad("it holds a control character");
  }
}

fs::path default_run_dir(const std::string& world, const std::string& what, std::uint64_t seed) {
  check_path_name(world, "name (the world's name, used for the default run directory)");
  check_path_name(what, "learning.algo (used for the default run directory)");
  const fs::path runs("runs");
  const fs::path dir = runs / (world + "-" + what + "-" + std::to_string(seed));
  // Belt and braces: the directory must stay inside runs/.
  const fs::path rel = dir.lexically_normal().lexically_relative(runs);
  if (rel.empty() || *rel.begin() == ".." || rel.has_parent_path())
    throw InputError(dir.string() + ": the default run directory would leave runs/");
  return dir;
}

std::string format_double(double x) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

std::optional<std::uint64_t> parse_hex64(std::string_view text) {
  std::uint64_t x = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, x, 16);
  if (text.size() != 16 || ec != std::errc() || ptr != end) return std::nullopt;
  return x;
}

std::string hex64(std::uint64_t x) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

}  // namespace pitch::runs

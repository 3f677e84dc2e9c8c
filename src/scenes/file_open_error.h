#pragma once
// Internal: why a scene or map file could not be opened, in words a user can act on.

#include <filesystem>
#include <string>

namespace ompl_kino_ro::scenes::detail {

/// "<path>: cannot open (no such file)" / "(a folder, not a file)" / "(permission denied)" /
/// "(unreadable)", for a path an ifstream failed to open (or a folder, which it may open).
inline std::string fileOpenError(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  std::string why = "unreadable";
  if (!fs::exists(st))
    why = "no such file";
  else if (fs::is_directory(st))
    why = "a folder, not a file";
  else if ((st.permissions() & (fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read)) ==
           fs::perms::none)
    why = "permission denied";
  return path + ": cannot open (" + why + ")";
}

/// "<path>: cannot open for writing (no such folder '<parent>')" / "(a folder, not a file)" /
/// "(permission denied)", for a path an ofstream failed to open.
inline std::string fileWriteError(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  std::string why = "permission denied or read-only";
  if (fs::is_directory(path, ec))
    why = "a folder, not a file";
  else if (!parent.empty() && !fs::is_directory(parent, ec))
    why = "no such folder '" + parent.string() + "'";
  return path + ": cannot open for writing (" + why + ")";
}

/// True if `path` names a folder (an ifstream may open one, then fail to read).
inline bool isFolder(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

}  // namespace ompl_kino_ro::scenes::detail

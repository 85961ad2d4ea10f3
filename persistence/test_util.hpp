#pragma once
// Helpers shared by the persistence tests: scratch directories and byte-exact
// snapshots of a directory, to show that a refused open changed nothing on disk.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace cog::persistence::testing {

/// A fresh, empty scratch directory named name under COG_BINARY_DIR (or the temp dir).
inline std::string scratch_dir(const std::string& name) {
  const char* bin = std::getenv("COG_BINARY_DIR");
  std::filesystem::path base = bin ? std::filesystem::path(bin) : std::filesystem::temp_directory_path();
  std::filesystem::path p = base / "persistence_scratch" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p.parent_path());
  return p.string();
}

/// The whole content of a file.
inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// File name -> bytes of every regular file in dir (not recursive).
inline std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().filename().string()] = read_bytes(e.path());
  return out;
}

/// Names of the files added, removed or changed between two snapshots ("" if none).
inline std::string changed_files(const std::map<std::string, std::string>& before,
                                 const std::map<std::string, std::string>& after) {
  std::string out;
  for (const auto& [name, bytes] : before) {
    auto it = after.find(name);
    if (it == after.end()) out += " -" + name;
    else if (it->second != bytes) out += " ~" + name;
  }
  for (const auto& [name, bytes] : after)
    if (!before.count(name)) out += " +" + name;
  return out;
}

}  // namespace cog::persistence::testing

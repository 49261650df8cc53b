#include "ajar/runtime/data_files.hpp"

#include <filesystem>

namespace ajar::runtime {
namespace fs = std::filesystem;

std::string installed_data_dir(const std::string& exe) {
  std::error_code ec;
  fs::path self = exe.empty() ? fs::read_symlink("/proc/self/exe", ec) : fs::path(exe);
  if (ec || self.empty()) return "";
  // A binary replaced while it runs is named "PATH (deleted)" by the kernel; its folder is the same.
  const fs::path share = (self.parent_path().parent_path() / "share" / "ajar").lexically_normal();
  return fs::is_directory(share, ec) ? share.string() : "";
}

std::string find_data_file(const std::string& path, const std::string& data_dir) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty() || p.is_absolute() || fs::exists(p, ec)) return path;
  const std::string dir = data_dir.empty() ? installed_data_dir() : data_dir;
  if (dir.empty()) return path;
  const fs::path installed = fs::path(dir) / p;
  return fs::exists(installed, ec) ? installed.lexically_normal().string() : path;
}

}  // namespace ajar::runtime

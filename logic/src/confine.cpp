#include "pdbt/logic/confine.hpp"

#include <algorithm>
#include <filesystem>
#include <mutex>

#include "pdbt/logic/diagnostic_codes.hpp"

namespace pdbt::logic {
namespace {

namespace fs = std::filesystem;

// Absolute, symlinks resolved as far as the path exists, `..` removed: the form two paths are
// compared in. Never throws; a path that cannot be resolved stays lexical.
fs::path canonical_form(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path.empty() ? fs::path(".") : path, error);
  if (error) return path.lexically_normal();
  fs::path resolved = fs::weakly_canonical(absolute, error);
  return error ? absolute.lexically_normal() : resolved;
}

bool contains(const fs::path& folder, const fs::path& file) {
  auto [end, _] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
  // "a/b/" ends in an empty element; it matches everything below "a/b".
  return end == folder.end() || (std::next(end) == folder.end() && end->empty());
}

std::mutex allowed_mutex;
std::vector<fs::path> allowed_folders;

bool allowed(const fs::path& file) {
  std::lock_guard lock(allowed_mutex);
  return std::any_of(allowed_folders.begin(), allowed_folders.end(),
                     [&](const fs::path& folder) { return contains(folder, file); });
}

}  // namespace

void set_allowed_outside(const std::vector<std::string>& folders) {
  std::vector<fs::path> canonical;
  for (const auto& folder : folders) canonical.push_back(canonical_form(folder));
  std::lock_guard lock(allowed_mutex);
  allowed_folders = std::move(canonical);
}

std::string confinement_root(const std::string& file) {
  return canonical_form(fs::path(file).parent_path()).string();
}

std::string resolve_named(const std::string& named, const std::string& naming_file) {
  fs::path path(named);
  if (path.is_absolute()) return path.lexically_normal().string();
  return (fs::path(naming_file).parent_path() / path).lexically_normal().string();
}

std::optional<std::string> confine_path(const std::string& what, const std::string& named,
                                        const std::string& naming_file, const std::string& root,
                                        const SourceLocation& where,
                                        std::vector<Diagnostic>& diagnostics) {
  std::string resolved = resolve_named(named, naming_file);
  fs::path file = canonical_form(resolved);
  if (contains(canonical_form(root), file) || allowed(file)) return resolved;
  diagnostics.push_back({Severity::Error,
                         where,
                         what + " '" + named + "' leaves the folder " + root +
                             "; pdbt reads only files inside it (give --allow-outside DIR to "
                             "read files in DIR too)",
                         {},
                         codes::kIoOutsideFolder});
  return std::nullopt;
}

}  // namespace pdbt::logic

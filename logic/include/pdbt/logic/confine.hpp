#pragma once
// Confinement of the files an input names. A mission names its policies, tree and world, a tree
// names its <include>s; each such name goes through confine_path, so a mission cannot make pdbt
// read /etc/passwd or follow a symlink out of its folder, whatever the working directory or the
// form of the path. Files the user names on the command line are not confined: the user chose
// them.
#include <optional>
#include <string>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::logic {

/// The folders (besides the root) that named files may lie in: the user's `--allow-outside DIR`.
/// Process-wide, because it is one decision of the user for the whole run and every loader of
/// every layer honours it; the CLI sets it once, before any input is loaded.
void set_allowed_outside(const std::vector<std::string>& folders);

/// The folder named files must stay in when `file` is the top-level input: its canonical folder
/// ("mission.json" and "./mission.json" give the working directory).
std::string confinement_root(const std::string& file);

/// `named`, as written in `naming_file`, resolved relative to that file's folder (an absolute
/// `named` stays as it is) and lexically normalised: the path to read and to show in messages.
std::string resolve_named(const std::string& named, const std::string& naming_file);

/// The resolved path of `named` if its canonical form (symlinks followed, `..` removed) lies
/// inside `root` (see confinement_root) or inside an allowed folder. Otherwise nullopt and one
/// error at `where` ("<what> '<named>' leaves the folder <root>", code io/outside-folder) that
/// suggests --allow-outside; the file is neither opened nor read. `what` names the key or
/// element that names the file ("tree", "include").
std::optional<std::string> confine_path(const std::string& what, const std::string& named,
                                        const std::string& naming_file, const std::string& root,
                                        const SourceLocation& where,
                                        std::vector<Diagnostic>& diagnostics);

}  // namespace pdbt::logic

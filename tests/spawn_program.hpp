#pragma once
// Runs a helper program (SPIN, gcc, Chromium, a SARIF validator) from an argument vector, never
// through a shell, for the tests that cross-check pdbt against other tools.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace pdbt::test {

/// The program `name` as found on PATH (or `name` itself when it holds a '/'); empty when there
/// is no executable of that name.
inline std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string candidate = dirs.substr(start, end - start) + "/" + name;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

/// Runs `argv` in folder `cwd` (empty: the test's own) with stdout appended to the file `out` and
/// stderr to `err` (empty: discarded; `err` == `out`: both into one file). Returns the exit
/// status, or -1 when it could not start or was killed.
inline int run_program(std::vector<std::string> argv, const std::filesystem::path& cwd,
                       const std::filesystem::path& out, const std::filesystem::path& err) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  auto sink = [](const std::filesystem::path& p) {
    return p.empty() ? std::string("/dev/null") : std::filesystem::absolute(p).string();
  };
  const std::string out_file = sink(out), err_file = sink(err);
  const int flags = O_WRONLY | O_CREAT | O_APPEND;
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), flags, 0644);
  if (err_file == out_file)
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  else
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), flags, 0644);
  pid_t child = 0;
  int status = -1;
  if (posix_spawnp(&child, args[0], &actions, nullptr, args.data(), environ) == 0) {
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace pdbt::test

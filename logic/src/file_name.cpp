#include "pdbt/logic/file_name.hpp"

#include <set>

namespace pdbt::logic {
namespace {

bool kept(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_' || c == '.';
}

std::string sanitised(const std::string& name) {
  std::string out;
  for (char c : name) out += kept(c) ? c : '_';
  if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
  return out;
}

}  // namespace

std::vector<std::string> file_names_for(const std::vector<std::string>& names,
                                        const std::string& extension) {
  std::vector<std::string> out;
  std::set<std::string> taken;
  for (const auto& name : names) {
    std::string stem = sanitised(name);
    std::string candidate = stem + extension;
    for (int n = 2; taken.count(candidate); ++n)
      candidate = stem + "-" + std::to_string(n) + extension;
    taken.insert(candidate);
    out.push_back(std::move(candidate));
  }
  return out;
}

}  // namespace pdbt::logic

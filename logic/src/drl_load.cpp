// Loading either a policy file or a DRL file over an ontology, for the commands that take both.
#include <algorithm>
#include <cctype>

#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"

namespace pdbt::logic::drl {

bool is_drl_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".drl";
}

Result<PolicySet> load_policies(const std::string& path, const std::string& ontology_path,
                                const ImportOptions& options) {
  if (!is_drl_path(path)) return parse_policy_file(path);
  Result<PolicySet> result;
  if (ontology_path.empty()) {
    result.diagnostics.push_back({Severity::Error,
                                  {path, 0, 0},
                                  "a DRL file needs an ontology: add --ontology FILE.policy",
                                  "",
                                  codes::kDrlNeedsOntology});
    return result;
  }
  auto ontology = parse_policy_file(ontology_path);
  if (!ontology.ok()) {
    result.diagnostics = std::move(ontology.diagnostics);
    return result;
  }
  result = import_file(path, *ontology.value, options);
  result.diagnostics.insert(result.diagnostics.begin(), ontology.diagnostics.begin(),
                            ontology.diagnostics.end());
  return result;
}

}  // namespace pdbt::logic::drl

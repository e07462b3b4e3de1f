#pragma once
// BT.CPP XML (formats 3 and 4) through tinyxml2, as lenient as BT.CPP: raw `&&` inside attribute
// values loads, BTCPP_format is inferred when missing, <include path> is resolved relative to the
// including file and must stay inside `root_dir`. Never prints; errors are located diagnostics.
#include <string>
#include <string_view>

#include "pdbt/bt/document.hpp"
#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt {

struct XmlLoadOptions {
  /// Includes may not leave this folder (empty: the folder of the top-level file).
  std::string root_dir;
  /// Maximum include depth (a cycle is reported, not followed).
  int max_include_depth = 16;
};

/// Parses XML text; `file` names it in locations and is the base of relative includes.
logic::Result<Document> load_xml_text(std::string_view text, const std::string& file,
                                      const XmlLoadOptions& options = {});
/// Reads and parses a file.
logic::Result<Document> load_xml_file(const std::string& path, const XmlLoadOptions& options = {});

/// Reads only the <TreeNodesModel> entries of a file (which may hold no tree, like Nav2's
/// nav2_tree_nodes.xml), for port directions and categories.
logic::Result<std::vector<NodeModel>> load_models_file(const std::string& path);

/// Writes the document as BT.CPP v4 XML (the trees of `document.file` plus its <include>s,
/// then the TreeNodesModel), indented by two spaces. Groot2 opens the result.
std::string write_xml(const Document& document);

}  // namespace pdbt::bt

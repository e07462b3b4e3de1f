#pragma once
// pdbt's native JSON form of a tree document (docs/bt-semantics.md, "JSON form"):
//   { "format": 4, "main_tree": "MainTree", "includes": [...],
//     "trees": [ { "id": "MainTree", "root": NODE } ],
//     "models": [ { "category": "Action", "id": "X", "ports": [ {"name", "direction", ...} ] } ] }
//   NODE = { "tag": "Sequence", "attributes": [["name","x"], ...], "children": [NODE, ...] }
// Attributes are an array of pairs so that their order survives a round trip.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "pdbt/bt/document.hpp"
#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::bt {

nlohmann::json to_json(const Document& document);
/// Reads the JSON form; `file` names the input in locations (line:col of the offending value
/// when the text does not parse, of the enclosing tree otherwise).
logic::Result<Document> load_json_text(std::string_view text, const std::string& file);
logic::Result<Document> load_json_file(const std::string& path);

/// Loads XML or JSON by the file's extension (".json" is JSON, anything else XML).
logic::Result<Document> load_tree_file(const std::string& path);

}  // namespace pdbt::bt

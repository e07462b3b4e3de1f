#include "pdbt/bt/json_form.hpp"

#include <climits>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/json_document.hpp"

namespace pdbt::bt {
namespace {

using nlohmann::json;

json element_to_json(const Element& e) {
  json attrs = json::array();
  for (const auto& [key, value] : e.attributes) attrs.push_back(json::array({key, value}));
  json children = json::array();
  for (const auto& c : e.children) children.push_back(element_to_json(c));
  json out = {{"tag", e.tag}};
  if (!attrs.empty()) out["attributes"] = attrs;
  if (!children.empty()) out["children"] = children;
  return out;
}

// The recursion of element() follows the document's nesting, which JsonDocument bounds.
struct JsonReader {
  logic::JsonContext& context;

  bool fail(const char* code, const std::string& pointer, const std::string& message) {
    context.error(code, pointer, message);
    return false;
  }
  logic::SourceLocation where(const std::string& pointer) const {
    return context.document->locate(pointer);
  }
  bool string_at(const json& j, const char* key, const std::string& pointer, std::string& out,
                 bool required) {
    auto it = j.find(key);
    if (it == j.end())
      return !required ||
             fail(codes::kTreeStructure, pointer, std::string("missing \"") + key + "\"");
    if (!it->is_string())
      return fail(codes::kTreeStructure, pointer + "/" + key,
                  std::string("\"") + key + "\" must be a string");
    out = it->get<std::string>();
    return true;
  }
  bool element(const json& j, const std::string& pointer, const std::string& file, Element& out) {
    if (!j.is_object()) return fail(codes::kTreeStructure, pointer, "a node must be an object");
    if (!string_at(j, "tag", pointer, out.tag, true)) return false;
    out.location = where(pointer);
    out.location.file = file;
    if (auto it = j.find("attributes"); it != j.end()) {
      if (!it->is_array())
        return fail(codes::kTreeStructure, pointer + "/attributes",
                    "\"attributes\" must be an array of [name, value] pairs");
      for (std::size_t i = 0; i < it->size(); ++i) {
        const json& pair = (*it)[i];
        if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
          return fail(codes::kTreeStructure, pointer + "/attributes/" + std::to_string(i),
                      "an attribute must be [\"name\", \"value\"]");
        out.attributes.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
      }
    }
    if (auto it = j.find("children"); it != j.end()) {
      if (!it->is_array())
        return fail(codes::kTreeStructure, pointer + "/children", "\"children\" must be an array");
      for (std::size_t i = 0; i < it->size(); ++i) {
        Element child;
        if (!element((*it)[i], pointer + "/children/" + std::to_string(i), file, child))
          return false;
        out.children.push_back(std::move(child));
      }
    }
    return true;
  }
  bool model(const json& j, const std::string& pointer, NodeModel& out) {
    if (!j.is_object()) return fail(codes::kTreeStructure, pointer, "a model must be an object");
    if (!string_at(j, "category", pointer, out.category, true) ||
        !string_at(j, "id", pointer, out.id, true))
      return false;
    out.location = where(pointer);
    auto it = j.find("ports");
    if (it == j.end()) return true;
    if (!it->is_array())
      return fail(codes::kTreeStructure, pointer + "/ports", "\"ports\" must be an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& p = (*it)[i];
      std::string ptr = pointer + "/ports/" + std::to_string(i), dir;
      PortModel port;
      if (!p.is_object()) return fail(codes::kTreeStructure, ptr, "a port must be an object");
      if (!string_at(p, "name", ptr, port.name, true) ||
          !string_at(p, "direction", ptr, dir, true) ||
          !string_at(p, "type", ptr, port.type, false) ||
          !string_at(p, "description", ptr, port.description, false))
        return false;
      if (p.contains("default")) {
        port.has_default = true;
        if (!string_at(p, "default", ptr, port.default_value, true)) return false;
      }
      if (dir == "input_port") {
        port.direction = PortDirection::Input;
      } else if (dir == "output_port") {
        port.direction = PortDirection::Output;
      } else if (dir == "inout_port") {
        port.direction = PortDirection::InOut;
      } else {
        return fail(codes::kTreeStructure, ptr + "/direction",
                    "direction must be input_port, output_port or inout_port");
      }
      out.ports.push_back(std::move(port));
    }
    return true;
  }
};

}  // namespace

json to_json(const Document& document) {
  json trees = json::array();
  for (const auto& tree : document.trees) {
    if (tree.origin != document.file) continue;
    json t = {{"id", tree.id}, {"root", element_to_json(tree.root)}};
    if (!tree.attributes.empty()) {
      json attrs = json::array();
      for (const auto& [k, v] : tree.attributes) attrs.push_back(json::array({k, v}));
      t["attributes"] = attrs;
    }
    trees.push_back(t);
  }
  json models = json::array();
  for (const auto& m : document.models) {
    if (!(m.location.file == document.file || m.location.file.empty())) continue;
    json ports = json::array();
    for (const auto& p : m.ports) {
      json pj = {{"name", p.name}, {"direction", to_string(p.direction)}};
      if (!p.type.empty()) pj["type"] = p.type;
      if (p.has_default) pj["default"] = p.default_value;
      if (!p.description.empty()) pj["description"] = p.description;
      ports.push_back(pj);
    }
    models.push_back({{"category", m.category}, {"id", m.id}, {"ports", ports}});
  }
  json out = {{"format", document.format}, {"trees", trees}};
  if (!document.main_tree.empty()) out["main_tree"] = document.main_tree;
  if (!document.includes.empty()) out["includes"] = document.includes;
  if (!models.empty()) out["models"] = models;
  return out;
}

namespace {

// "format": 3 or 4; absent means 4.
void read_format(JsonReader& r, const logic::JsonValue& root, Document& doc) {
  doc.format_declared = root.has("format");
  if (!doc.format_declared) return;
  auto format = root.member("format")->as_integer(INT_MIN, INT_MAX);
  if (!format) return;
  doc.format = static_cast<int>(*format);
  if (doc.format != 3 && doc.format != 4)
    r.fail(codes::kTreeFormat, "/format", "format must be 3 or 4");
}

void read_trees(JsonReader& r, const json& trees, const std::string& file, Document& doc) {
  for (std::size_t i = 0; i < trees.size(); ++i) {
    const json& t = trees[i];
    std::string ptr = "/trees/" + std::to_string(i);
    TreeDefinition tree;
    tree.origin = file;
    tree.location = r.where(ptr);
    if (!t.is_object() || !r.string_at(t, "id", ptr, tree.id, true)) {
      if (!t.is_object()) r.fail(codes::kTreeStructure, ptr, "a tree must be an object");
      continue;
    }
    if (!t.contains("root")) {
      r.fail(codes::kTreeStructure, ptr, "missing \"root\"");
      continue;
    }
    if (doc.find_tree(tree.id)) {
      r.fail(codes::kTreeDuplicate, ptr, "tree '" + tree.id + "' is defined twice");
      continue;
    }
    if (t.contains("attributes") && t["attributes"].is_array()) {
      for (const auto& pair : t["attributes"]) {
        if (pair.is_array() && pair.size() == 2 && pair[0].is_string() && pair[1].is_string())
          tree.attributes.emplace_back(pair[0], pair[1]);
      }
    }
    if (r.element(t["root"], ptr + "/root", file, tree.root)) doc.trees.push_back(std::move(tree));
  }
}

}  // namespace

logic::Result<Document> load_json_text(std::string_view text, const std::string& file) {
  logic::Result<Document> result;
  logic::JsonDocument document{std::string(text), file};
  if (!document.ok()) {
    result.diagnostics.push_back(document.error());
    return result;
  }
  logic::JsonContext context{&document, {}};
  JsonReader r{context};
  const json& j = document.root();
  Document doc;
  doc.file = file;
  if (!j.is_object()) {
    r.fail(codes::kTreeStructure, "", "a tree document must be a JSON object");
    result.diagnostics = std::move(context.diagnostics);
    return result;
  }
  read_format(r, logic::JsonValue::root_of(context), doc);
  if (j.contains("main_tree") && j["main_tree"].is_string()) doc.main_tree = j["main_tree"];
  if (j.contains("includes") && j["includes"].is_array()) {
    for (const auto& inc : j["includes"]) {
      if (inc.is_string()) doc.includes.push_back(inc);
    }
  }
  if (!j.contains("trees") || !j["trees"].is_array())
    r.fail(codes::kTreeStructure, "", "missing \"trees\" array");
  else
    read_trees(r, j["trees"], file, doc);
  if (j.contains("models") && j["models"].is_array()) {
    for (std::size_t i = 0; i < j["models"].size(); ++i) {
      NodeModel model;
      if (r.model(j["models"][i], "/models/" + std::to_string(i), model)) {
        model.location.file = file;
        doc.models.push_back(std::move(model));
      }
    }
  }
  result.diagnostics = std::move(context.diagnostics);
  if (doc.trees.empty() && !logic::has_errors(result.diagnostics))
    result.diagnostics.push_back({logic::Severity::Error,
                                  document.locate("/trees"),
                                  "no tree in the document",
                                  {},
                                  codes::kTreeNoTree});
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(doc);
  return result;
}

logic::Result<Document> load_json_file(const std::string& path) {
  logic::Result<Document> result;
  auto text = logic::read_input_file(path, result.diagnostics);
  if (!text) return result;
  return load_json_text(*text, path);
}

logic::Result<Document> load_tree_file(const std::string& path) {
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0)
    return load_json_file(path);
  return load_xml_file(path);
}

}  // namespace pdbt::bt

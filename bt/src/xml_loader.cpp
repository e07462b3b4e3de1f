// BT.CPP XML -> Document. Mirrors BT.CPP's own reading: tinyxml2, the <root> element, its
// <BehaviorTree>, <TreeNodesModel> and <include> children; nothing else is interpreted here.
#include <tinyxml2.h>

#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/confine.hpp"
#include "pdbt/logic/input_file.hpp"

namespace pdbt::bt {
namespace {

using logic::Diagnostic;
using logic::Severity;
using logic::SourceLocation;

struct Reader {
  std::string_view text;
  std::string file;
  const XmlLoadOptions& options;
  std::vector<Diagnostic>& diagnostics;

  // tinyxml2 knows lines only; the column is that of "<tag" on the line (first occurrence).
  SourceLocation locate(int line, const char* tag) const {
    SourceLocation loc{file, line, 1};
    std::size_t start = 0;
    for (int l = 1; l < line && start < text.size(); ++l) {
      start = text.find('\n', start);
      if (start == std::string_view::npos) return loc;
      ++start;
    }
    std::size_t end = text.find('\n', start);
    std::string_view row =
        text.substr(start, end == std::string_view::npos ? text.npos : end - start);
    std::size_t col = row.find(std::string("<") + tag);
    if (col != std::string_view::npos) loc.column = static_cast<int>(col) + 1;
    return loc;
  }
  SourceLocation locate(const tinyxml2::XMLElement* e) const {
    return locate(e->GetLineNum(), e->Name());
  }
  void error(const char* code, SourceLocation loc, std::string message,
             std::string suggestion = {}) {
    diagnostics.push_back(
        {Severity::Error, std::move(loc), std::move(message), std::move(suggestion), code});
  }

  Element read_element(const tinyxml2::XMLElement* e) const {
    Element out;
    out.tag = e->Name();
    out.location = locate(e);
    for (auto* a = e->FirstAttribute(); a; a = a->Next())
      out.attributes.emplace_back(a->Name(), a->Value());
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      out.children.push_back(read_element(c));
    return out;
  }

  void read_tree(const tinyxml2::XMLElement* e, Document& doc) {
    TreeDefinition tree;
    tree.location = locate(e);
    tree.origin = file;
    for (auto* a = e->FirstAttribute(); a; a = a->Next()) {
      if (std::string_view(a->Name()) == "ID") {
        tree.id = a->Value();
      } else {
        tree.attributes.emplace_back(a->Name(), a->Value());
      }
    }
    int count = 0;
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (++count == 1) tree.root = read_element(c);
    }
    if (count != 1) {
      error(codes::kTreeStructure, tree.location,
            "<BehaviorTree> must have exactly one child, found " + std::to_string(count));
      return;
    }
    if (tree.id.empty()) {
      // BT.CPP v4 accepts one anonymous tree; give it the name BT.CPP uses.
      tree.id = "MainTree";
      if (!doc.trees.empty())
        error(codes::kTreeStructure, tree.location, "several <BehaviorTree> without an ID");
    }
    if (doc.find_tree(tree.id)) {
      error(codes::kTreeDuplicate, tree.location,
            "BehaviorTree '" + tree.id + "' is defined twice");
      return;
    }
    doc.trees.push_back(std::move(tree));
  }

  void read_models(const tinyxml2::XMLElement* e, Document& doc) {
    for (auto* m = e->FirstChildElement(); m; m = m->NextSiblingElement()) {
      NodeModel model;
      model.category = m->Name();
      model.location = locate(m);
      if (const char* id = m->Attribute("ID")) model.id = id;
      if (model.id.empty()) {
        error(codes::kTreeStructure, model.location,
              "<" + model.category + "> in TreeNodesModel without an ID");
        continue;
      }
      for (auto* p = m->FirstChildElement(); p; p = p->NextSiblingElement()) {
        std::string_view tag = p->Name();
        PortModel port;
        if (tag == "input_port") {
          port.direction = PortDirection::Input;
        } else if (tag == "output_port") {
          port.direction = PortDirection::Output;
        } else if (tag == "inout_port" || tag == "bidirectional_port") {
          port.direction = PortDirection::InOut;
        } else if (tag == "MetadataFields") {
          continue;  // Groot2 metadata, not a port
        } else {
          error(codes::kTreeStructure, locate(p), "unknown port kind <" + std::string(tag) + ">",
                "input_port");
          continue;
        }
        if (const char* n = p->Attribute("name")) port.name = n;
        if (const char* t = p->Attribute("type")) port.type = t;
        if (const char* d = p->Attribute("default")) {
          port.has_default = true;
          port.default_value = d;
        }
        if (const char* text_value = p->GetText()) port.description = text_value;
        if (port.name.empty()) {
          error(codes::kTreeStructure, locate(p), "port without a name");
          continue;
        }
        model.ports.push_back(std::move(port));
      }
      if (!doc.find_model(model.id)) doc.models.push_back(std::move(model));
    }
  }
};

void load_into(std::string_view text, const std::string& file, const XmlLoadOptions& options,
               int depth, Document& doc, std::vector<Diagnostic>& diagnostics, bool top);

// tinyxml2 prefixes its error text with the error name and line ("Error=XML_ERROR_... Line
// number=3: reason"); the reason is the part a user reads.
std::string tinyxml_reason(const char* error_text) {
  if (!error_text) return "malformed XML";
  std::string_view raw = error_text;
  auto colon = raw.find(": ");
  if (colon != std::string_view::npos && raw.starts_with("Error=")) raw.remove_prefix(colon + 2);
  return std::string(raw);
}

void load_include(Reader& r, const tinyxml2::XMLElement* inc, int depth, Document& doc) {
  auto loc = r.locate(inc);
  const char* path = inc->Attribute("path");
  if (!path) return r.error(codes::kTreeInclude, loc, "<include> without a path attribute");
  if (inc->Attribute("ros_pkg"))
    return r.error(codes::kTreeInclude, loc,
                   "<include ros_pkg=...> needs ROS; give a relative path");
  if (doc.file == r.file) doc.includes.emplace_back(path);
  std::string root =
      r.options.root_dir.empty() ? logic::confinement_root(r.file) : r.options.root_dir;
  auto target = logic::confine_path("include", path, r.file, root, loc, r.diagnostics);
  if (!target) return;
  if (depth >= r.options.max_include_depth)
    return r.error(codes::kTreeInclude, loc, "includes nested too deeply (a cycle?)");
  std::vector<Diagnostic> unread;
  auto content = logic::read_input_file(*target, unread);
  if (!content)
    return r.error(codes::kTreeInclude, loc, "cannot read included file '" + *target + "'");
  XmlLoadOptions sub = r.options;
  sub.root_dir = root;
  load_into(*content, *target, sub, depth + 1, doc, r.diagnostics, false);
}

void load_into(std::string_view text, const std::string& file, const XmlLoadOptions& options,
               int depth, Document& doc, std::vector<Diagnostic>& diagnostics, bool top) {
  Reader r{text, file, options, diagnostics};
  tinyxml2::XMLDocument xml;
  if (xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    return r.error(codes::kXmlSyntax, {file, xml.ErrorLineNum(), 1},
                   "XML: " + tinyxml_reason(xml.ErrorStr()));
  }
  const auto* root = xml.RootElement();
  if (!root) return r.error(codes::kTreeNoTree, {file, 1, 1}, "empty XML document");
  if (std::string_view(root->Name()) != "root") {
    return r.error(codes::kXmlRootElement, r.locate(root),
                   "expected <root> as the top element of a BT.CPP file, found <" +
                       std::string(root->Name()) + ">");
  }
  if (top) {
    if (const char* f = root->Attribute("BTCPP_format")) {
      std::string_view v = f;
      if (v == "3" || v == "4") {
        doc.format = v[0] - '0';
        doc.format_declared = true;
      } else {
        r.error(codes::kTreeFormat, r.locate(root),
                "BTCPP_format must be 3 or 4, not '" + std::string(v) + "'");
      }
    }
    if (const char* m = root->Attribute("main_tree_to_execute")) doc.main_tree = m;
  }
  for (auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    std::string_view tag = e->Name();
    if (tag == "BehaviorTree") {
      r.read_tree(e, doc);
    } else if (tag == "TreeNodesModel") {
      r.read_models(e, doc);
    } else if (tag == "include") {
      load_include(r, e, depth, doc);
    } else {
      r.error(codes::kTreeStructure, r.locate(e),
              "unexpected <" + std::string(tag) + "> under <root>", "BehaviorTree");
    }
  }
}

// v3 files are recognised by constructs v4 removed; everything else is read as v4 (BT.CPP v4
// does the same, with a warning, when the attribute is missing).
int infer_format(const Element& e) {
  if (e.tag == "SequenceStar" || e.tag == "SubTreePlus" || e.tag == "RetryUntilSuccesful" ||
      e.attribute("__shared_blackboard"))
    return 3;
  if (e.tag == "SubTree") {
    for (const auto& [key, value] : e.attributes) {
      if (key != "ID" && key != "name" && key[0] != '_' && value.find('{') == std::string::npos &&
          !value.empty())
        return 3;  // v3 remapping: port="parent_key"
    }
  }
  for (const auto& c : e.children) {
    if (infer_format(c) == 3) return 3;
  }
  return 4;
}

}  // namespace

logic::Result<Document> load_xml_text(std::string_view text, const std::string& file,
                                      const XmlLoadOptions& options) {
  logic::Result<Document> result;
  Document doc;
  doc.file = file;
  load_into(text, file, options, 0, doc, result.diagnostics, true);
  if (!doc.format_declared) {
    for (const auto& tree : doc.trees) {
      if (infer_format(tree.root) == 3) doc.format = 3;
    }
  }
  if (!doc.main_tree.empty() && !doc.find_tree(doc.main_tree) &&
      !logic::has_errors(result.diagnostics)) {
    result.diagnostics.push_back(
        {Severity::Error,
         {file, 1, 1},
         "main_tree_to_execute names '" + doc.main_tree + "', which is not defined",
         {},
         codes::kTreeNoTree});
  }
  if (doc.trees.empty() && !logic::has_errors(result.diagnostics)) {
    result.diagnostics.push_back(
        {Severity::Error,
         {file, 1, 1},
         doc.models.empty() ? "no <BehaviorTree> in the file"
                            : "no <BehaviorTree> in the file (it only declares node models)",
         {},
         codes::kTreeNoTree});
  }
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(doc);
  return result;
}

logic::Result<std::vector<NodeModel>> load_models_file(const std::string& path) {
  logic::Result<std::vector<NodeModel>> result;
  auto content = logic::read_input_file(path, result.diagnostics);
  if (!content) return result;
  Document doc;
  doc.file = path;
  load_into(*content, path, XmlLoadOptions{}, 0, doc, result.diagnostics, true);
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(doc.models);
  return result;
}

logic::Result<Document> load_xml_file(const std::string& path, const XmlLoadOptions& options) {
  std::vector<Diagnostic> diagnostics;
  auto content = logic::read_input_file(path, diagnostics);
  if (!content) return {std::nullopt, std::move(diagnostics)};
  return load_xml_text(*content, path, options);
}

}  // namespace pdbt::bt

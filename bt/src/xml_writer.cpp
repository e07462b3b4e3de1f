// Document -> BT.CPP XML. tinyxml2's printer escapes attribute values (a raw `&&` is written
// as `&amp;&amp;`, which BT.CPP reads back as `&&`).
#include <tinyxml2.h>

#include "pdbt/bt/xml.hpp"

namespace pdbt::bt {
namespace {

void write_element(tinyxml2::XMLPrinter& out, const Element& e) {
  out.OpenElement(e.tag.c_str());
  for (const auto& [key, value] : e.attributes) out.PushAttribute(key.c_str(), value.c_str());
  for (const auto& c : e.children) write_element(out, c);
  out.CloseElement();
}

void write_model(tinyxml2::XMLPrinter& out, const NodeModel& model) {
  out.OpenElement(model.category.c_str());
  out.PushAttribute("ID", model.id.c_str());
  for (const auto& port : model.ports) {
    out.OpenElement(to_string(port.direction));
    out.PushAttribute("name", port.name.c_str());
    if (!port.type.empty()) out.PushAttribute("type", port.type.c_str());
    if (port.has_default) out.PushAttribute("default", port.default_value.c_str());
    if (!port.description.empty()) out.PushText(port.description.c_str());
    out.CloseElement();
  }
  out.CloseElement();
}

}  // namespace

std::string write_xml(const Document& document) {
  tinyxml2::XMLPrinter out;
  out.PushHeader(false, true);
  out.OpenElement("root");
  out.PushAttribute("BTCPP_format", std::to_string(document.format).c_str());
  if (!document.main_tree.empty())
    out.PushAttribute("main_tree_to_execute", document.main_tree.c_str());
  for (const auto& path : document.includes) {
    out.OpenElement("include");
    out.PushAttribute("path", path.c_str());
    out.CloseElement();
  }
  for (const auto& tree : document.trees) {
    if (tree.origin != document.file) continue;  // comes back through its <include>
    out.OpenElement("BehaviorTree");
    out.PushAttribute("ID", tree.id.c_str());
    for (const auto& [key, value] : tree.attributes) out.PushAttribute(key.c_str(), value.c_str());
    write_element(out, tree.root);
    out.CloseElement();
  }
  bool any_model = false;
  for (const auto& model : document.models)
    any_model |= model.location.file == document.file || model.location.file.empty();
  if (any_model) {
    out.OpenElement("TreeNodesModel");
    for (const auto& model : document.models) {
      if (model.location.file == document.file || model.location.file.empty())
        write_model(out, model);
    }
    out.CloseElement();
  }
  out.CloseElement();
  return out.CStr();
}

}  // namespace pdbt::bt

#include "pdbt/bt/trace_stream.hpp"

namespace pdbt::bt {
namespace {

using nlohmann::json;

// `value` as dump(2) prints it, every line after the first indented by `indent` spaces more:
// the layout of a member of a document printed with dump(2).
std::string indented(const json& value, int indent) {
  std::string text = value.dump(2, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    out += c;
    if (c == '\n') out.append(static_cast<std::size_t>(indent), ' ');
  }
  return out;
}

}  // namespace

void TraceStreamWriter::begin(const Trace& header) {
  json nodes = json::array();
  for (std::size_t i = 0; i < header.nodes.size(); ++i) {
    json n = {{"id", header.nodes[i].id}, {"path", header.nodes[i].path}};
    if (i < header.node_ids.size()) n["node"] = header.node_ids[i];
    nodes.push_back(n);
  }
  out_ << "{\n  \"format\": \"pdbt-trace\",\n  \"version\": 1,\n  \"source\": "
       << indented(header.source, 2) << ",\n  \"mission\": " << indented(header.mission, 2)
       << ",\n  \"nodes\": " << indented(nodes, 2) << ",\n  \"ticks\": [";
  begun_ = true;
}

void TraceStreamWriter::tick(const Trace& header, const TraceTick& tick) {
  if (!begun_) begin(header);
  out_ << (ticks_ ? ",\n    " : "\n    ") << indented(to_json(tick), 4);
  ++ticks_;
  last_root_ = to_string(tick.root);
}

void TraceStreamWriter::finish(const Trace& header, const json& extra) {
  if (!begun_) begin(header);
  out_ << (ticks_ ? "\n  ]" : "]")
       << ",\n  \"result\": " << indented(json{{"root", last_root_}, {"ticks", ticks_}}, 2);
  if (!extra.is_null()) out_ << ",\n  \"extra\": " << indented(extra, 2);
  out_ << "\n}\n";
}

}  // namespace pdbt::bt

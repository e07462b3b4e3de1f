#include "pdbt/mission/report_html.hpp"

#include "pdbt/mission/html.hpp"
#include "pdbt/mission/report_chart_svg.hpp"
#include "report_parts.hpp"

namespace pdbt::mission {

using nlohmann::json;

namespace {

using detail::badge;
using detail::not_run;
using detail::section;
using detail::str;

const char* kStyle = R"css(
body{font:14px/1.45 system-ui,sans-serif;margin:0;color:#1d2430;background:#f6f7f9}
header{background:#1d2430;color:#fff;padding:14px 24px}
header h1{margin:0;font-size:20px}
nav a{color:#cfe3ff;margin-right:14px;text-decoration:none}
main{padding:8px 24px 40px;max-width:1400px}
section{background:#fff;border:1px solid #dde1e7;border-radius:6px;padding:10px 18px;margin:16px 0}
h2{font-size:17px;margin:6px 0 10px}
table{border-collapse:collapse;margin:6px 0}
th,td{border-bottom:1px solid #e6e9ee;padding:4px 10px;text-align:left;vertical-align:top}
th{background:#f0f2f5}
code,pre{font-family:ui-monospace,monospace;font-size:12.5px}
pre{background:#f3f4f6;padding:8px;overflow:auto;max-height:400px}
.v{font-weight:600;padding:1px 8px;border-radius:9px;white-space:nowrap}
.v-ok{background:#d8f5df;color:#0d6b2a}.v-bad{background:#fde0de;color:#a3211a}
.v-unknown{background:#fff1c9;color:#7a5a00}.v-info{background:#e4ecfb;color:#1f4aa8}
.scroll{overflow:auto;max-height:700px;border:1px solid #eee}
.tree .edge{fill:none;stroke:#9aa4b2}
.tree rect,.tree polygon{fill:#fff;stroke:#56606e}
.tree .n-Control{fill:#eef3ff}.tree .n-Decorator{fill:#f5efff}
.tree .n-Condition{fill:#fff8e6}.tree .n-Action{fill:#effaf1}
.tree .gated{stroke:#1f7a3a;stroke-width:2}.tree .ungated{stroke:#c0392b;stroke-width:2}
.tree .unticked{fill:#d5d8dd;stroke-dasharray:3 2}
.tree .label{font-size:12px}.tree .badge{font-size:11px;fill:#1f7a3a}.tree .badge.warn{fill:#c0392b}
.chart .bar{fill:#5b8def}.chart .axis{stroke:#333}.chart text{font-size:11px}
.chart .curve{fill:none;stroke:#5b8def;stroke-width:2}.chart .band{fill:#5b8def;opacity:.2}
details{margin:6px 0}summary{cursor:pointer}
)css";

std::string summary_section(const json& r) {
  std::string body = "<p>Mission <code>" + html::escape(str(r, "mission")) +
                     "</code>: " + badge(str(r, "status", "unknown")) + "</p>";
  body += "<table><tr><th>check</th><th>verdict</th><th>time</th><th>size</th></tr>";
  for (const auto& step : r.value("steps", json::array())) {
    body += "<tr><td>" + html::escape(str(step, "name")) + "</td><td>" +
            badge(str(step, "verdict", "unknown")) + "</td><td>" +
            html::number(step.value("time_ms", 0.0), 1) + " ms</td><td>" +
            html::escape(str(step, "size")) + "</td></tr>";
  }
  return section("summary", "Summary", body + "</table>");
}

// A number's interval in a witness ({"min", "min_open", "max", "max_open", "except"}), written
// as `pdbt check` writes it: "[0, 24]", "(1.5, +inf) except 2".
std::string interval_words(const json& interval) {
  auto value = [](const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
  std::string out = interval.contains("min")
                        ? (interval.value("min_open", false) ? "(" : "[") + value(interval["min"])
                        : "(-inf";
  out += ", ";
  out += interval.contains("max")
             ? value(interval["max"]) + (interval.value("max_open", false) ? ")" : "]")
             : "+inf)";
  const json except = interval.value("except", json::array());
  for (std::size_t k = 0; k < except.size(); ++k) out += (k ? ", " : " except ") + value(except[k]);
  return out;
}

std::string witness_words(const json& witness) {
  std::string out;
  for (auto it = witness.begin(); it != witness.end(); ++it) {
    if (!out.empty()) out += " and ";
    if (it.value().is_object()) {
      out += it.key() + " in " + interval_words(it.value());
    } else {
      out += (it.value().is_boolean() && it.value().get<bool>() ? "" : "not ") + it.key();
    }
  }
  return out.empty() ? "in every situation" : "when " + out;
}

std::string conflicts_table(const json& check) {
  const json conflicts = check.value("conflicts", json::array());
  if (conflicts.empty()) return "<p>No conflicts and no overrides.</p>";
  std::string body =
      "<table><tr><th>resolution</th><th>kind</th><th>actions</th><th>policies</th>"
      "<th>witness</th><th>depends on</th></tr>";
  for (const auto& c : conflicts) {
    std::string resolution = str(c, "resolution");
    std::string core;
    for (const auto& item : c.value("core", json::array())) {
      core += html::escape(str(item, "what") + " " + str(item, "name") + " (line " +
                           str(item, "line") + ")") +
              "<br/>";
    }
    std::string policies;
    for (const auto& p : c.value("policies", json::array())) policies += p.get<std::string>() + " ";
    std::string actions;
    for (const auto& a : c.value("actions", json::array())) actions += a.get<std::string>() + " ";
    std::string winner = str(c, "winner");
    body += "<tr><td>" + badge(resolution == "overridden" ? "overridden" : "unresolved") +
            (winner.empty() ? "" : " winner " + html::escape(winner)) + "</td><td>" +
            html::escape(str(c, "kind")) + "</td><td>" + html::escape(actions) + "</td><td>" +
            html::escape(policies) + "</td><td>" +
            html::escape(witness_words(c.value("witness", json::object()))) + "</td><td>" + core +
            "</td></tr>";
  }
  return body + "</table>";
}

std::string policies_section(const json& r) {
  if (!r.contains("policies")) return section("policies", "Policies", not_run());
  const json& p = r["policies"];
  std::string body = "<table><tr><th>policy</th><th>level</th><th>formula</th><th>line</th></tr>";
  for (const auto& item : p.value("items", json::array())) {
    body += "<tr><td>" + html::escape(str(item, "name")) + "</td><td>" +
            html::escape(str(item, "level")) + "</td><td><code>" +
            html::escape(thesis_notation(str(item, "text"))) + "</code></td><td>" +
            html::escape(str(item, "line")) + "</td></tr>";
  }
  body += "</table>";
  const json check = p.value("check", json::object());
  body += "<h3>Conflicts and overrides</h3>" + conflicts_table(check);
  body += "<h3>Findings</h3>";
  const json findings = check.value("findings", json::array());
  if (findings.empty()) body += "<p>No findings.</p>";
  for (const auto& f : findings) {
    body += "<p>" + badge(str(f, "kind")) + " " + html::escape(str(f, "policy")) + " (line " +
            html::escape(str(f, "line")) + "): " + html::escape(str(f, "message")) + "</p>";
  }
  return section("policies", "Policies", body);
}

std::string class_tree(const json& classes) {
  std::string out = "<ul>";
  for (const auto& c : classes) {
    out += "<li><b>" + html::escape(str(c, "name")) + "</b>";
    for (const auto& a : c.value("attributes", json::array())) {
      out += " <code>." + html::escape(a.get<std::string>()) + "</code>";
    }
    if (!c.value("children", json::array()).empty()) out += class_tree(c["children"]);
    out += "</li>";
  }
  return out + "</ul>";
}

std::string ontology_section(const json& r) {
  if (!r.contains("ontology")) return section("ontology", "Ontology", not_run());
  return section("ontology", "Ontology", class_tree(r["ontology"]));
}

std::string tree_section(const json& r) {
  if (!r.contains("tree")) return section("tree", "Behavior tree", not_run());
  const json& t = r["tree"];
  std::string body = "<p>" + html::escape(str(t, "nodes")) + " nodes, " +
                     html::escape(str(t, "gated")) +
                     " gated action nodes (green outline: gated, with their policy action; red: "
                     "performs a policy action without consulting the policies; grey: never "
                     "ticked in any simulated run).</p>";
  body += "<div class=\"scroll\">" + str(t, "svg") + "</div>";
  const json never = t.value("never_ticked", json::array());
  if (!never.empty()) {
    body +=
        "<details><summary>" + std::to_string(never.size()) + " nodes never ticked</summary><ul>";
    for (const auto& path : never)
      body += "<li><code>" + html::escape(path.get<std::string>()) + "</code></li>";
    body += "</ul></details>";
  }
  if (r.contains("lint")) {
    const json diags = r["lint"].value("diagnostics", json::array());
    body += "<h3>Lint</h3>";
    if (diags.empty()) body += "<p>No lint diagnostics.</p>";
    for (const auto& d : diags) {
      body += "<p>" + badge(str(d, "severity", "warning")) + " <code>" +
              html::escape(str(d, "location")) + "</code> " + html::escape(str(d, "message")) +
              "</p>";
    }
  }
  return section("tree", "Behavior tree", body);
}

std::string join_true(const json& object) {
  std::string out;
  if (object.is_object()) {
    for (auto it = object.begin(); it != object.end(); ++it) {
      if (it.value().is_boolean() && it.value().get<bool>())
        out += (out.empty() ? "" : ", ") + it.key();
      if (it.value().is_string() || it.value().is_number())
        out += (out.empty() ? "" : ", ") + it.key() + "=" +
               (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
    }
  } else if (object.is_array()) {
    for (const auto& v : object)
      out += (out.empty() ? "" : ", ") + (v.is_string() ? v.get<std::string>() : v.dump());
  }
  return out;
}

std::string nodes_cell(const json& nodes) {
  std::string out;
  for (const auto& n : nodes) {
    std::string name = n.contains("path") ? str(n, "path") : str(n, "id");
    out += html::escape(name + " \u2192 " + str(n, "status")) + "<br/>";
  }
  return out;
}

std::string trace_table(const json& trace) {
  const json ticks = trace.is_object() ? trace.value("ticks", json::array()) : json::array();
  if (ticks.empty()) return "<p>No trace.</p>";
  std::string out =
      "<div class=\"scroll\"><table><tr><th>tick</th><th>facts</th><th>orders</th>"
      "<th>policies fired</th><th>effective statuses</th><th>nodes ticked</th>"
      "<th>executed</th></tr>";
  for (const auto& t : ticks) {
    out += "<tr><td>" + html::escape(str(t, "tick")) + "</td><td>" +
           html::escape(join_true(t.value("facts", json::object()))) + "</td><td>" +
           html::escape(join_true(t.value("orders", json::object()))) + "</td><td>" +
           html::escape(join_true(t.value("fired", json::array()))) + "</td><td>" +
           html::escape(join_true(t.value("statuses", json::object()))) + "</td><td>" +
           nodes_cell(t.value("nodes", json::array())) + "</td><td>" +
           html::escape(join_true(t.value("executed", json::array()))) + "</td></tr>";
  }
  return out + "</table></div>";
}

std::string properties_section(const json& r) {
  if (!r.contains("properties")) return section("properties", "Properties", not_run());
  std::string body =
      "<table><tr><th>property</th><th>verdict</th><th>engine</th><th>states</th>"
      "<th>depth</th><th>time</th></tr>";
  std::string details;
  for (const auto& p : r["properties"]) {
    std::string verdict = str(p, "verdict", "unknown");
    std::string bound = str(p, "bound");
    body += "<tr><td>" + html::escape(str(p, "name")) + "</td><td>" + badge(verdict) +
            (bound.empty() ? "" : " up to depth " + html::escape(bound)) + "</td><td>" +
            html::escape(str(p, "engine")) + "</td><td>" + html::escape(str(p, "states")) +
            "</td><td>" + html::escape(str(p, "depth")) + "</td><td>" +
            html::number(p.value("time_ms", 0.0), 1) + " ms</td></tr>";
    if (p.contains("trace") && !p["trace"].is_null()) {
      std::string replay =
          p.contains("replay") ? str(p["replay"], "verdict", "not run") : "not run";
      details += "<details><summary>" + html::escape(str(p, "name")) + ": " +
                 (verdict == "holds" ? "witness" : "counterexample") + ", replay in simulation " +
                 badge(replay) + "</summary>";
      if (p.contains("replay"))
        details += "<p>" + html::escape(str(p["replay"], "message")) + "</p>";
      details += trace_table(p["trace"]) + "</details>";
    }
  }
  return section("properties", "Properties", body + "</table>" + details);
}

std::string simulation_section(const json& r) {
  if (!r.contains("simulation")) return section("simulation", "Simulation", not_run());
  const json& s = r["simulation"];
  std::string body = "<p>" + html::escape(str(s, "runs")) + " runs, " +
                     html::escape(str(s, "completed")) + " completed the mission.</p>";
  for (const auto& floor : s.value("floors", json::array())) {
    body += "<h3>" + html::escape(str(floor, "name")) + "</h3><div class=\"scroll\">" +
            str(floor, "svg") + "</div>";
  }
  std::vector<double> times;
  for (const auto& t : s.value("times_s", json::array())) times.push_back(t.get<double>());
  body += "<h3>Mission time</h3>" + render_histogram_svg(times, 12, "s");
  body += "<h3>Violations</h3>";
  const json violations = s.value("violations", json::array());
  if (violations.empty())
    body += "<p>No property was violated in any run.</p>";
  else {
    body += "<table><tr><th>property</th><th>runs violating</th><th>seeds to reproduce</th></tr>";
    for (const auto& v : violations) {
      body += "<tr><td>" + html::escape(str(v, "property")) + "</td><td>" +
              html::escape(str(v, "count")) + "</td><td><code>" +
              html::escape(join_true(v.value("seeds", json::array()))) + "</code></td></tr>";
    }
    body += "</table>";
  }
  if (r.contains("conformance")) {
    const json& c = r["conformance"];
    const json deviations = c.value("deviations", json::array());
    body += "<h3>Conformance with the abstract model</h3><p>" +
            html::escape(str(c, "checked_runs")) +
            " runs checked: " + badge(deviations.empty() ? "conforms" : "deviates") + "</p>";
    for (const auto& d : deviations)
      body += "<p>" + html::escape(d.is_string() ? d.get<std::string>() : d.dump()) + "</p>";
  }
  return section("simulation", "Simulation", body);
}

std::string log_section(const json& r) {
  std::string text;
  for (const auto& line : r.value("log", json::array())) text += line.get<std::string>() + "\n";
  return section("log", "Log", html::element("pre", text.empty() ? "(empty)" : text));
}

}  // namespace

std::string thesis_notation(const std::string& ascii) {
  std::string out;
  for (std::size_t i = 0; i < ascii.size(); ++i) {
    auto rest = std::string_view(ascii).substr(i);
    if (rest.starts_with("<->")) {
      out += "\u2194";
      i += 2;
    } else if (rest.starts_with("->") || rest.starts_with("=>")) {
      out += "\u2283";
      i += 1;
    } else if (rest.starts_with("&&") || rest.starts_with("||")) {
      out += rest[0] == '&' ? "\u2227" : "\u2228";
      i += 1;
    } else if (ascii[i] == '&')
      out += "\u2227";
    else if (ascii[i] == '|')
      out += "\u2228";
    else if (ascii[i] == '!')
      out += "\u00ac";
    else
      out += ascii[i];
  }
  return out;
}

std::string render_report_html(const json& report) {
  std::string title = "pdbt report: " + str(report, "mission");
  std::string out =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\"><head>"
      "<meta charset=\"utf-8\"/><meta name=\"viewport\" content=\"width=device-width\"/>"
      "<title>" +
      html::escape(title) + "</title><style>" + kStyle + "</style></head><body><header><h1>" +
      html::escape(title) +
      "</h1><nav>"
      "<a href=\"#summary\">Summary</a><a href=\"#policies\">Policies</a>"
      "<a href=\"#ontology\">Ontology</a><a href=\"#tree\">Tree</a>"
      "<a href=\"#properties\">Properties</a><a href=\"#probabilities\">Probabilities</a>"
      "<a href=\"#simulation\">Simulation</a>"
      "<a href=\"#log\">Log</a></nav></header><main>";
  out += summary_section(report) + policies_section(report) + ontology_section(report) +
         tree_section(report) + properties_section(report) + detail::probabilities_section(report) +
         simulation_section(report) + log_section(report);
  return out + "</main></body></html>\n";
}

}  // namespace pdbt::mission

#pragma once
// The codes of the diagnostics the bt layer produces (logic::Diagnostic::code), "area/kebab-case".
// `pdbt lint` turns a "lint/NAME" code into the rule NAME and treats xml/* as input errors, so a
// code never changes once published. docs/diagnostics.md lists every code; a test keeps the two
// in step.

namespace pdbt::bt::codes {

// Reading BT.CPP XML: the file is not XML, or not a BT.CPP file at all (input errors).
inline constexpr char kXmlSyntax[] = "xml/syntax";
inline constexpr char kXmlRootElement[] = "xml/root-element";

// The tree a document describes (XML or pdbt's JSON form).
inline constexpr char kTreeStructure[] = "tree/structure";
inline constexpr char kTreeDuplicate[] = "tree/duplicate";
inline constexpr char kTreeFormat[] = "tree/format";
inline constexpr char kTreeNoTree[] = "tree/no-tree";
inline constexpr char kTreeInclude[] = "tree/include";
inline constexpr char kTreeUnknownNode[] = "tree/unknown-node";
inline constexpr char kTreeRecursiveSubtree[] = "tree/recursive-subtree";
inline constexpr char kTreeTooLarge[] = "tree/too-large";
inline constexpr char kTreePort[] = "tree/port";
inline constexpr char kTreeScript[] = "tree/script";
inline constexpr char kTreeScriptTooDeep[] = "tree/script-too-deep";

// Lint rules; the part after "lint/" is the rule `pdbt lint` reports.
inline constexpr char kLintUndefinedSubtree[] = "lint/undefined-subtree";
inline constexpr char kLintOpaqueNode[] = "lint/opaque-node";
inline constexpr char kLintUnboundLeaf[] = "lint/unbound-leaf";
inline constexpr char kLintUnmatchedBinding[] = "lint/unmatched-binding";
inline constexpr char kLintEndlessLoop[] = "lint/endless-loop";
inline constexpr char kLintReactiveRunning[] = "lint/reactive-running";
inline constexpr char kLintUnreachable[] = "lint/unreachable";
inline constexpr char kLintUngatedAction[] = "lint/ungated-action";
inline constexpr char kLintUnreadKey[] = "lint/unread-key";
inline constexpr char kLintUnwrittenKey[] = "lint/unwritten-key";

// Missions (mission.hpp) and their bindings.
inline constexpr char kMissionShape[] = "mission/shape";
inline constexpr char kMissionUnknownKey[] = "mission/unknown-key";
inline constexpr char kMissionUnknownName[] = "mission/unknown-name";
inline constexpr char kMissionBinding[] = "mission/binding";

// Properties (property.hpp).
inline constexpr char kPropertySyntax[] = "property/syntax";
inline constexpr char kPropertyTooDeep[] = "property/too-deep";
inline constexpr char kPropertyInvalid[] = "property/invalid";

// Traces (trace.hpp).
inline constexpr char kTraceFormat[] = "trace/format";
inline constexpr char kTraceShape[] = "trace/shape";

// Run scripts (run_script.hpp).
inline constexpr char kScriptShape[] = "script/shape";
inline constexpr char kScriptUnknownName[] = "script/unknown-name";

}  // namespace pdbt::bt::codes

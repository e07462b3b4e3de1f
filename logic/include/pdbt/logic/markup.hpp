#pragma once
// Escaping names for the markup pdbt writes: HTML/SVG/XML and Graphviz DOT. Names come from
// inputs (a world, a floor, an object, a property, a tree node) and may hold anything; every
// writer of markup passes them through here, so a name can never become markup.
#include <string>
#include <string_view>

namespace pdbt::logic {

/// Escapes & < > " ' for XML text and for single- or double-quoted attribute values. Control
/// characters other than tab and newline are dropped: XML 1.0 has no way to write them.
std::string xml_escape(std::string_view text);

/// The inside of a DOT double-quoted string: '"' and '\' are escaped, control characters
/// become spaces (a raw newline would end the line of a label).
std::string dot_escape(std::string_view text);

}  // namespace pdbt::logic

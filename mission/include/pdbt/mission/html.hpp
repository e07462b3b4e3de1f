#pragma once
// Minimal, safe HTML/SVG text building for pdbt's self-contained reports: every text and
// attribute value passes through escape(). Output is polyglot XHTML, so it is also well-formed
// XML (the report test parses it with tinyxml2).
#include <string>
#include <string_view>

namespace pdbt::mission::html {

/// Escapes & < > " ' for use in text and in double-quoted attribute values.
std::string escape(std::string_view text);

/// `<tag attrs>escaped text</tag>`; `attrs` is raw (build it with attr()).
std::string element(std::string_view tag, std::string_view text, std::string_view attrs = {});
/// ` name="escaped value"`.
std::string attr(std::string_view name, std::string_view value);
/// A number with at most `decimals` decimals and no trailing zeros ("3.5", "12").
std::string number(double value, int decimals = 2);

}  // namespace pdbt::mission::html

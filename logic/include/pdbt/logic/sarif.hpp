#pragma once
// The parts of a SARIF 2.1.0 log that every pdbt command fills the same way, so that code-scanning
// tools (GitHub's, Microsoft's `sarif-multitool validate`) accept them: where an input file is and
// who the tool is.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace pdbt::logic::sarif {

/// `file` as a URI reference: an absolute path becomes a `file://` URI, a relative one stays
/// relative; either way with '/' separators and every byte outside RFC 3986's unreserved set,
/// '/' and ':' percent-encoded (so spaces, '#', '?' and non-ASCII names survive).
std::string uri_of(std::string_view file);

/// The `artifactLocation` of `file`: `{"uri": "file:///abs/path"}` for an absolute path,
/// `{"uri": "rel/path", "uriBaseId": "%SRCROOT%"}` for a path relative to the directory pdbt ran
/// in (SARIF's conventional name for the root of the sources).
nlohmann::ordered_json artifact_location(std::string_view file);

/// The run's `tool.driver`: `name`, pdbt's `version` and `semanticVersion`, the
/// `informationUri` of its documentation and the `rules`.
nlohmann::ordered_json driver(std::string_view name, nlohmann::ordered_json rules);

/// A whole SARIF log (`$schema`, `version`) holding the one run `run`.
nlohmann::ordered_json log(nlohmann::ordered_json run);

}  // namespace pdbt::logic::sarif

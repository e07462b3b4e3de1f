#include "pdbt/logic/sarif.hpp"

#include <cctype>

#ifndef PDBT_VERSION
#error "PDBT_VERSION is defined by logic/CMakeLists.txt"
#endif
#if !defined(PDBT_INFORMATION_URI) || !defined(PDBT_DOCS_FILE)
#error "PDBT_INFORMATION_URI and PDBT_DOCS_FILE are defined by logic/CMakeLists.txt"
#endif

namespace pdbt::logic::sarif {
namespace {

bool kept_as_is(unsigned char c) {
  return std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/' || c == ':';
}

std::string percent_encoded(std::string_view path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (char ch : path) {
    auto c = static_cast<unsigned char>(ch == '\\' ? '/' : ch);
    if (kept_as_is(c)) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

bool is_absolute(std::string_view file) {
  return !file.empty() && file.front() == '/';
}

}  // namespace

std::string uri_of(std::string_view file) {
  std::string encoded = percent_encoded(file);
  // A relative path whose first segment holds ':' would read as a scheme ("a:b" is a URI).
  if (!is_absolute(file) && encoded.substr(0, encoded.find('/')).find(':') != std::string::npos)
    encoded = "./" + encoded;
  return is_absolute(file) ? "file://" + encoded : encoded;
}

nlohmann::ordered_json artifact_location(std::string_view file) {
  nlohmann::ordered_json location{{"uri", uri_of(file)}};
  if (!is_absolute(file)) location["uriBaseId"] = "%SRCROOT%";
  return location;
}

nlohmann::ordered_json driver(std::string_view name, nlohmann::ordered_json rules) {
  const std::string_view configured = PDBT_INFORMATION_URI;
  return {{"name", std::string(name)},
          {"version", PDBT_VERSION},
          {"semanticVersion", PDBT_VERSION},
          {"informationUri", configured.empty() ? uri_of(PDBT_DOCS_FILE) : std::string(configured)},
          {"rules", std::move(rules)}};
}

nlohmann::ordered_json log(nlohmann::ordered_json run) {
  return {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
          {"version", "2.1.0"},
          {"runs", nlohmann::ordered_json::array({std::move(run)})}};
}

}  // namespace pdbt::logic::sarif

#include "pdbt/mission/html.hpp"

#include <cmath>
#include <cstdio>

#include "pdbt/logic/markup.hpp"

namespace pdbt::mission::html {

std::string escape(std::string_view text) {
  return logic::xml_escape(text);
}

std::string element(std::string_view tag, std::string_view text, std::string_view attrs) {
  std::string out = "<";
  out += tag;
  out += attrs;
  out += ">";
  out += escape(text);
  out += "</";
  out += tag;
  out += ">";
  return out;
}

std::string attr(std::string_view name, std::string_view value) {
  std::string out = " ";
  out += name;
  out += "=\"";
  out += escape(value);
  out += "\"";
  return out;
}

std::string number(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

}  // namespace pdbt::mission::html

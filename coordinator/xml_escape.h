// Text made safe inside HTML and SVG markup and attribute values.
#pragma once

#include <string>
#include <string_view>

namespace bdlc {

inline std::string XmlEscape(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

}  // namespace bdlc

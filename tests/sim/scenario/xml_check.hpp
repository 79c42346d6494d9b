// A small well-formedness check for the report's SVG/XHTML in tests: every element
// closes in order, attributes are quoted, entities are known, no stray '<' or '&'.
#pragma once

#include <string>
#include <vector>

namespace vireloc::sim::testing {

// Empty when well-formed, else the first problem and its offset.
inline std::string XmlProblem(const std::string& text) {
  std::vector<std::string> open;
  std::size_t i = 0;
  const auto at = [&](std::size_t where) { return " at offset " + std::to_string(where); };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '&') {
      const std::size_t semi = text.find(';', i);
      if (semi == std::string::npos || semi - i > 8) return "bad entity" + at(i);
      const std::string entity = text.substr(i + 1, semi - i - 1);
      if (!(entity == "amp" || entity == "lt" || entity == "gt" || entity == "quot" || entity == "apos" ||
            (!entity.empty() && entity[0] == '#'))) {
        return "unknown entity &" + entity + ";" + at(i);
      }
      i = semi + 1;
      continue;
    }
    if (c != '<') { ++i; continue; }
    if (text.compare(i, 9, "<!DOCTYPE") == 0 || text.compare(i, 2, "<?") == 0) {
      i = text.find('>', i);
      if (i == std::string::npos) return "unterminated declaration";
      ++i;
      continue;
    }
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) return "unterminated tag" + at(i);
    std::string tag = text.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag" + at(i);
    // Quotes must balance inside a tag.
    int quotes = 0;
    for (char q : tag) quotes += q == '"';
    if (quotes % 2) return "unbalanced quotes in <" + tag + ">" + at(i);
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) {
        return "</" + name + "> closes " + (open.empty() ? std::string("nothing") : "<" + open.back() + ">") + at(i);
      }
      open.pop_back();
    } else if (tag.empty() || tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
    i = end + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  return "";
}

}  // namespace vireloc::sim::testing

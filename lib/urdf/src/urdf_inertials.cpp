// A small scanner over the URDF text: it finds <link> elements outside comments and CDATA and
// edits only their <inertial> child.

#include "gravcomp/urdf_inertials.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "gravcomp/urdf.hpp"

namespace gravcomp {
namespace {

// An attribute value as an XML parser gives it: the five named entities and character references
// decoded (UTF-8), anything else left as written.
std::string decodeEntities(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::size_t semicolon = text[i] == '&' ? text.find(';', i) : std::string::npos;
    if (semicolon == std::string::npos || semicolon - i > 12) {
      out += text[i];
      continue;
    }
    const std::string name = text.substr(i + 1, semicolon - i - 1);
    static const std::pair<const char*, char> named[] = {{"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    bool done = false;
    for (const auto& [entity, c] : named)
      if (name == entity) {
        out += c;
        done = true;
      }
    if (!done && name.size() > 1 && name[0] == '#') {
      const bool hex = name[1] == 'x' || name[1] == 'X';
      char* end = nullptr;
      const unsigned long code = std::strtoul(name.c_str() + (hex ? 2 : 1), &end, hex ? 16 : 10);
      if (end && *end == 0 && code > 0 && code < 0x110000) {
        if (code < 0x80) out += static_cast<char>(code);
        else if (code < 0x800) out += {static_cast<char>(0xC0 | (code >> 6)), static_cast<char>(0x80 | (code & 0x3F))};
        else if (code < 0x10000)
          out += {static_cast<char>(0xE0 | (code >> 12)), static_cast<char>(0x80 | ((code >> 6) & 0x3F)), static_cast<char>(0x80 | (code & 0x3F))};
        else
          out += {static_cast<char>(0xF0 | (code >> 18)), static_cast<char>(0x80 | ((code >> 12) & 0x3F)),
                  static_cast<char>(0x80 | ((code >> 6) & 0x3F)), static_cast<char>(0x80 | (code & 0x3F))};
        done = true;
      }
    }
    if (!done) {
      out += text[i];
      continue;
    }
    i = semicolon;
  }
  return out;
}

struct Span {
  std::size_t begin = std::string::npos, end = std::string::npos;  // [begin, end)
};

class Scanner {
 public:
  Scanner(const std::string& xml, std::string source) : xml_(xml), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& why) const { throw UrdfError("URDF '" + source_ + "': " + why); }

  // The next tag at or after `from` whose name is `name` (outside comments, CDATA and
  // declarations), as the span of its start tag; npos when there is none.
  Span nextTag(std::size_t from, const std::string& name, bool closing) const {
    const std::string open = closing ? "</" + name : "<" + name;
    for (std::size_t i = xml_.find('<', from); i != std::string::npos; i = xml_.find('<', i + 1)) {
      if (xml_.compare(i, 4, "<!--") == 0) {
        i = skip(i, "-->");
        continue;
      }
      if (xml_.compare(i, 9, "<![CDATA[") == 0) {
        i = skip(i, "]]>");
        continue;
      }
      if (xml_.compare(i, open.size(), open) != 0) continue;
      const std::size_t after = i + open.size();
      if (after < xml_.size() && !std::isspace(static_cast<unsigned char>(xml_[after])) && xml_[after] != '>' && xml_[after] != '/')
        continue;
      return {i, tagEnd(i)};
    }
    return {};
  }

  bool selfClosing(const Span& tag) const { return tag.end >= 2 && xml_[tag.end - 2] == '/'; }

  // The value of attribute `name` in a start tag.
  std::string attribute(const Span& tag, const std::string& name) const {
    const std::string text = xml_.substr(tag.begin, tag.end - tag.begin);
    for (std::size_t i = text.find(name); i != std::string::npos; i = text.find(name, i + 1)) {
      if (i == 0 || !std::isspace(static_cast<unsigned char>(text[i - 1]))) continue;
      std::size_t j = i + name.size();
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size() || text[j] != '=') continue;
      ++j;
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size() || (text[j] != '"' && text[j] != '\'')) continue;
      const std::size_t close = text.find(text[j], j + 1);
      if (close == std::string::npos) fail("an unclosed attribute value");
      return decodeEntities(text.substr(j + 1, close - j - 1));
    }
    return {};
  }

 private:
  std::size_t skip(std::size_t from, const char* end) const {
    const std::size_t found = xml_.find(end, from);
    if (found == std::string::npos) fail("an unclosed comment or CDATA section");
    return found;
  }
  std::size_t tagEnd(std::size_t begin) const {
    char quote = 0;
    for (std::size_t i = begin + 1; i < xml_.size(); ++i) {
      const char c = xml_[i];
      if (quote) quote = c == quote ? 0 : quote;
      else if (c == '"' || c == '\'') quote = c;
      else if (c == '>') return i + 1;
    }
    fail("a tag that never closes");
  }

  const std::string& xml_;
  std::string source_;
};

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string inertialElement(const LinkInertial& l, const std::string& indent) {
  const Eigen::Matrix3d& i = l.inertia;
  return "<inertial>\n" + indent + "  <!-- identified by gravcomp-identify: mass and centre of mass -->\n" + indent +
         "  <origin xyz=\"" + number(l.com.x()) + " " + number(l.com.y()) + " " + number(l.com.z()) + "\" rpy=\"0 0 0\"/>\n" +
         indent + "  <mass value=\"" + number(l.mass) + "\"/>\n" + indent + "  <inertia ixx=\"" + number(i(0, 0)) + "\" ixy=\"" +
         number(i(0, 1)) + "\" ixz=\"" + number(i(0, 2)) + "\" iyy=\"" + number(i(1, 1)) + "\" iyz=\"" + number(i(1, 2)) +
         "\" izz=\"" + number(i(2, 2)) + "\"/>\n" + indent + "</inertial>";
}

// The indentation of the line holding position `at`.
std::string indentAt(const std::string& xml, std::size_t at) {
  const std::size_t line = xml.rfind('\n', at);
  const std::size_t start = line == std::string::npos ? 0 : line + 1;
  std::size_t end = start;
  while (end < at && (xml[end] == ' ' || xml[end] == '\t')) ++end;
  return xml.substr(start, end - start);
}

}  // namespace

std::string rewriteInertials(const std::string& xml, const std::vector<LinkInertial>& links,
                             const std::vector<std::string>& cleared, const std::string& source) {
  const Scanner scan(xml, source);
  std::map<std::string, const LinkInertial*> wanted;
  for (const LinkInertial& l : links) wanted[l.link] = &l;
  std::map<std::string, bool> clear;
  for (const std::string& name : cleared) clear[name] = true;
  std::map<std::string, int> seen;

  std::string out;
  std::size_t copied = 0;
  for (Span link = scan.nextTag(0, "link", false); link.begin != std::string::npos; link = scan.nextTag(link.end, "link", false)) {
    const std::string name = scan.attribute(link, "name");
    const auto found = wanted.find(name);
    const bool clearing = clear.count(name) > 0;
    if (found == wanted.end() && !clearing) continue;
    ++seen[name];
    const std::string indent = indentAt(xml, link.begin) + "  ";
    if (scan.selfClosing(link)) {  // <link name="x"/>: give it a body
      if (clearing) continue;
      out += xml.substr(copied, link.end - 2 - copied) + ">\n" + indent + inertialElement(*found->second, indent) + "\n" +
             indentAt(xml, link.begin) + "</link>";
      copied = link.end;
      continue;
    }
    const Span close = scan.nextTag(link.end, "link", true);
    if (close.begin == std::string::npos) scan.fail("link '" + printable(name) + "' has no </link>");
    const Span inertial = scan.nextTag(link.end, "inertial", false);
    if (inertial.begin != std::string::npos && inertial.begin < close.begin) {
      std::size_t inertial_end = inertial.end;
      if (!scan.selfClosing(inertial)) {
        const Span inertial_close = scan.nextTag(inertial.end, "inertial", true);
        if (inertial_close.begin == std::string::npos || inertial_close.begin > close.begin)
          scan.fail("link '" + printable(name) + "' has an <inertial> without </inertial>");
        inertial_end = inertial_close.end;
      }
      out += xml.substr(copied, inertial.begin - copied);
      if (!clearing) out += inertialElement(*found->second, indentAt(xml, inertial.begin));
      else out += "<!-- inertial moved into its chain link by gravcomp-identify -->";
      copied = inertial_end;
    } else if (!clearing) {
      out += xml.substr(copied, close.begin - copied) + "  " + inertialElement(*found->second, indent) + "\n" + indentAt(xml, close.begin);
      copied = close.begin;
    }
    link.end = close.end;
  }
  out += xml.substr(copied);
  for (const auto& [name, l] : wanted)
    if (seen[name] != 1) scan.fail("link '" + printable(name) + "' appears " + std::to_string(seen[name]) + " times, not once");
  for (const std::string& name : cleared)
    if (seen[name] != 1) scan.fail("link '" + printable(name) + "' appears " + std::to_string(seen[name]) + " times, not once");
  return out;
}

}  // namespace gravcomp

#include "gravcomp/text.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "gravcomp/types.hpp"

namespace gravcomp {
namespace {

// The length of the well-formed UTF-8 sequence starting at text[i], or 0 if there is none
// (RFC 3629: no overlong forms, no surrogates, nothing beyond U+10FFFF).
std::size_t utf8Length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned lead = byte(i);
  const std::size_t length = lead < 0x80 ? 1 : lead >= 0xc2 && lead <= 0xdf ? 2 : lead >= 0xe0 && lead <= 0xef ? 3
                             : lead >= 0xf0 && lead <= 0xf4 ? 4 : 0;
  for (std::size_t k = 1; k < length; ++k)
    if ((byte(i + k) & 0xc0) != 0x80) return 0;
  if (length == 3 && ((lead == 0xe0 && byte(i + 1) < 0xa0) || (lead == 0xed && byte(i + 1) >= 0xa0))) return 0;
  if (length == 4 && ((lead == 0xf0 && byte(i + 1) < 0x90) || (lead == 0xf4 && byte(i + 1) >= 0x90))) return 0;
  return length;
}

void appendEscaped(std::string& out, const char* format, unsigned value) {
  char escaped[8];
  std::snprintf(escaped, sizeof escaped, format, value);
  out += escaped;
}

// A cap as people read it: "256 MiB", "1 GiB", else in bytes.
std::string sizeText(std::size_t bytes) {
  for (const auto& [shift, unit] : {std::pair<int, const char*>{30, "GiB"}, {20, "MiB"}, {10, "KiB"}})
    if (bytes >= (std::size_t(1) << shift) && bytes % (std::size_t(1) << shift) == 0)
      return std::to_string(bytes >> shift) + " " + unit;
  return std::to_string(bytes) + " bytes";
}

std::string named(const std::string& what, const std::string& path) { return what + " '" + printable(path) + "'"; }

}  // namespace

std::ifstream openTextFile(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) throw Error(named(what, path) + " is a directory, not a file");
  if (fs::is_fifo(status) || fs::is_socket(status))
    throw Error(named(what, path) + " is a pipe or a socket, not a file (write it to a file first)");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(named(what, path) + " cannot be read (missing file or no permission)");
  return file;
}

std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& what) {
  std::ifstream file = openTextFile(path, what);
  std::string text;
  std::vector<char> block(std::size_t(1) << 16);
  while (file.read(block.data(), static_cast<std::streamsize>(block.size())) || file.gcount() > 0) {
    const auto got = static_cast<std::size_t>(file.gcount());
    if (const void* nul = std::memchr(block.data(), '\0', got)) {
      const std::size_t offset = text.size() + static_cast<std::size_t>(static_cast<const char*>(nul) - block.data());
      throw Error(named(what, path) + " holds a NUL byte at offset " + std::to_string(offset) + ": not a text file");
    }
    if (got > max_bytes - text.size()) throw Error(named(what, path) + " is larger than " + sizeText(max_bytes) + ": not read");
    text.append(block.data(), got);
  }
  if (file.bad()) throw Error(named(what, path) + " could not be read to its end");
  return text;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const std::size_t length = utf8Length(text, i);
    if (length == 0) {
      out += "\\ufffd";
      ++i;
      continue;
    }
    if (byte == '"' || byte == '\\') {
      out += '\\';
      out += text[i];
    } else if (byte < 0x20 || byte == 0x7f) {
      appendEscaped(out, "\\u%04x", byte);
    } else {
      out.append(text, i, length);
    }
    i += length;
  }
  return out + "\"";
}

std::string printable(const std::string& text, std::size_t max_bytes) {
  std::string out;
  out.reserve(std::min(text.size(), max_bytes));
  std::size_t i = 0;
  while (i < text.size() && i < max_bytes) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const std::size_t length = utf8Length(text, i);
    // C1 controls (U+0080 to U+009F) are two bytes, 0xc2 then 0x80 to 0x9f; terminals obey some.
    const bool control = byte < 0x20 || byte == 0x7f || (byte == 0xc2 && length == 2 && static_cast<unsigned char>(text[i + 1]) < 0xa0);
    if (byte == '\n') out += "\\n";
    else if (byte == '\t') out += "\\t";
    else if (length == 0 || control)
      for (std::size_t k = 0; k < std::max<std::size_t>(length, 1); ++k) appendEscaped(out, "\\x%02x", static_cast<unsigned char>(text[i + k]));
    else out.append(text, i, length);
    i += std::max<std::size_t>(length, 1);
  }
  if (i < text.size()) out += "...";
  return out;
}

std::string oneLine(const std::string& message) {
  std::string joined;
  for (const char c : message) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      if (!joined.empty() && joined.back() != ' ') joined += ' ';
    } else {
      joined += c;
    }
  }
  while (!joined.empty() && joined.back() == ' ') joined.pop_back();
  return printable(joined);
}

void appendf(std::string& out, const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int length = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (length > 0) {
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(length) + 1);
    std::vsnprintf(&out[at], static_cast<std::size_t>(length) + 1, format, again);
    out.resize(at + static_cast<std::size_t>(length));
  }
  va_end(again);
}

}  // namespace gravcomp

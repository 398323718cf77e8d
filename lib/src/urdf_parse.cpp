#include "urdf_parse.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "gravcomp/urdf.hpp"

namespace gravcomp::detail {
namespace {

// Keeps the errors urdfdom reports (the first few, joined) instead of letting them print.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || ++count > 3) return;
    first_error += (first_error.empty() ? "" : "; ") + text;
  }
  std::string first_error;
  int count = 0;
};

std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return printable(text);
}

}  // namespace


urdf::ModelInterfaceSharedPtr parseUrdfQuietly(const std::string& xml, const std::string& source) {
  CapturingOutput capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.first_error = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  // urdfdom returns a model even after some errors (an unparsable <mass> becomes 0 kg): any
  // logged error fails the load.
  if (!model || !capture.first_error.empty())
    throw UrdfError(printable("URDF " + source) + " is not valid: " +
                    (capture.first_error.empty() ? std::string("urdfdom could not parse it") : oneLine(capture.first_error)));
  return model;
}

std::string readUrdfFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw UrdfError("URDF '" + printable(path) + "' is a directory, not a file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw UrdfError("URDF '" + printable(path) + "' cannot be read (missing file or no permission)");
  // Counted as read, not by the size the file system reports (a device or a pipe reports 0).
  std::string text;
  char block[1 << 16];
  while (file.read(block, sizeof block) || file.gcount() > 0) {
    const std::size_t got = static_cast<std::size_t>(file.gcount());
    if (const void* nul = std::memchr(block, '\0', got)) {
      const std::size_t offset = text.size() + static_cast<std::size_t>(static_cast<const char*>(nul) - block);
      throw UrdfError("URDF '" + printable(path) + "' holds a NUL byte at offset " + std::to_string(offset) + ": not an XML text file");
    }
    if (text.size() + got > kMaxUrdfBytes)
      throw UrdfError("URDF '" + printable(path) + "' is larger than " + std::to_string(kMaxUrdfBytes >> 20) + " MiB: not read");
    text.append(block, got);
  }
  if (text.empty()) throw UrdfError("URDF '" + printable(path) + "' is empty");
  return text;
}

}  // namespace gravcomp::detail

namespace gravcomp {

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (byte < 0x20 || byte == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 15];
    } else out += c;
  }
  return out;
}

}  // namespace gravcomp

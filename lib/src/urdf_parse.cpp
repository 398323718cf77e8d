#include "urdf_parse.hpp"

#include <algorithm>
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
  return text;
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
    throw UrdfError("URDF " + source + " is not valid: " +
                    (capture.first_error.empty() ? std::string("urdfdom could not parse it") : oneLine(capture.first_error)));
  return model;
}

std::string readUrdfFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw UrdfError("URDF '" + path + "' is a directory, not a file");
  std::ifstream file(path);
  if (!file) throw UrdfError("URDF '" + path + "' cannot be read (missing file or no permission)");
  std::ostringstream text;
  text << file.rdbuf();
  if (text.str().empty()) throw UrdfError("URDF '" + path + "' is empty");
  return text.str();
}

}  // namespace gravcomp::detail

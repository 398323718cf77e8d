#include "urdf_parse.hpp"

#include <algorithm>
#include <cstring>
#include <exception>
#include <functional>

#include <pthread.h>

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

// TinyXML recurses once per nested element: deeper XML is refused before it gets there. A URDF
// nests five levels.
constexpr int kMaxXmlDepth = 256;

// The deepest element nesting in `xml`, by a light scan that skips comments, CDATA, declarations
// and quoted attribute values.
int deepestNesting(const std::string& xml) {
  int depth = 0, deepest = 0;
  const std::size_t n = xml.size();
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    const auto skipPast = [&](const char* end, std::size_t from) {
      const std::size_t found = xml.find(end, from);
      return found == std::string::npos ? n : found + std::strlen(end);
    };
    if (xml.compare(i, 4, "<!--") == 0) { i = skipPast("-->", i + 4); continue; }
    if (xml.compare(i, 9, "<![CDATA[") == 0) { i = skipPast("]]>", i + 9); continue; }
    if (i + 1 < n && (xml[i + 1] == '?' || xml[i + 1] == '!')) { i = skipPast(">", i + 1); continue; }
    std::size_t end = i + 1;
    for (char quote = 0; end < n; ++end) {
      const char c = xml[end];
      if (quote) quote = c == quote ? 0 : quote;
      else if (c == '"' || c == '\'') quote = c;
      else if (c == '>') break;
    }
    if (end >= n) break;
    if (xml[i + 1] == '/') --depth;
    else if (xml[end - 1] != '/') deepest = std::max(deepest, ++depth);
    i = end + 1;
  }
  return deepest;
}

// Runs `work` on a thread with a large stack and rethrows what it threw. urdfdom frees a model
// it could not finish recursively, one call per link (a long line of links with one bad joint
// at the end), inside parseURDF where nothing else can flatten it first.
void onLargeStack(const std::function<void()>& work) {
  struct Call {
    const std::function<void()>* work;
    std::exception_ptr error;
  } call{&work, nullptr};
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_attr_setstacksize(&attributes, std::size_t(512) << 20);  // reserved, touched only as used
  pthread_t thread;
  const auto body = [](void* argument) -> void* {
    auto* c = static_cast<Call*>(argument);
    try {
      (*c->work)();
    } catch (...) {
      c->error = std::current_exception();
    }
    return nullptr;
  };
  const bool started = pthread_create(&thread, &attributes, body, &call) == 0;
  pthread_attr_destroy(&attributes);
  if (!started) {
    work();  // no thread to be had: the default stack still serves every ordinary file
    return;
  }
  pthread_join(thread, nullptr);
  if (call.error) std::rethrow_exception(call.error);
}

// urdfdom's links own their children, so releasing a 200 000-link line of links nests 200 000
// calls. Cutting every child list first makes each release shallow.
urdf::ModelInterfaceSharedPtr flattenedOnRelease(urdf::ModelInterfaceSharedPtr model) {
  if (!model) return model;
  urdf::ModelInterface* raw = model.get();
  return urdf::ModelInterfaceSharedPtr(raw, [owner = std::move(model)](urdf::ModelInterface* m) {
    for (auto& [name, link] : m->links_) {
      link->child_links.clear();
      link->child_joints.clear();
    }
    (void)owner;  // released with this deleter, after the lists are cut
  });
}

}  // namespace

urdf::ModelInterfaceSharedPtr parseUrdfQuietly(const std::string& xml, const std::string& source) {
  const int depth = deepestNesting(xml);
  if (depth > kMaxXmlDepth)
    throw UrdfError(printable("URDF " + source) + " is not valid: its XML nests " + std::to_string(depth) +
                    " elements deep (a URDF needs about 5; at most " + std::to_string(kMaxXmlDepth) + " are read)");
  CapturingOutput capture;
  urdf::ModelInterfaceSharedPtr model;
  onLargeStack([&] {
    console_bridge::useOutputHandler(&capture);
    try {
      model = flattenedOnRelease(urdf::parseURDF(xml));
    } catch (const std::exception& e) {
      capture.first_error = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
  });
  // urdfdom returns a model even after some errors (an unparsable <mass> becomes 0 kg): any
  // logged error fails the load.
  if (!model || !capture.first_error.empty())
    throw UrdfError(printable("URDF " + source) + " is not valid: " +
                    (capture.first_error.empty() ? std::string("urdfdom could not parse it") : oneLine(capture.first_error)));
  return model;
}

std::string readUrdfFile(const std::string& path) {
  std::string text;
  try {
    text = readTextFile(path, kMaxUrdfBytes, "URDF");
  } catch (const Error& e) {  // the core's plain Error, as the URDF layer's type
    throw UrdfError(e.what());
  }
  if (text.empty()) throw UrdfError("URDF '" + printable(path) + "' is empty");
  return text;
}

}  // namespace gravcomp::detail

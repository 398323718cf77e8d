#pragma once
// A small JSON writer for gravcomp-experiment's results: numbers (non-finite ones as null),
// strings (text.hpp's jsonString), vectors and nested objects, written in order.

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include "gravcomp/text.hpp"

namespace gravcomp::experiment {

using gravcomp::jsonString;  // the one JSON string writer (text.hpp)

inline std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

inline std::string jsonVector(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + jsonNumber(v[i]);
  return out + "]";
}

/// Fields of one object, in order: add() then str().
class JsonObject {
 public:
  JsonObject& raw(const std::string& key, const std::string& json) {
    body_ += (body_.empty() ? "" : ", ") + jsonString(key) + ": " + json;
    return *this;
  }
  JsonObject& add(const std::string& key, double v) { return raw(key, jsonNumber(v)); }
  JsonObject& add(const std::string& key, const std::string& v) { return raw(key, jsonString(v)); }
  JsonObject& add(const std::string& key, const char* v) { return raw(key, jsonString(v)); }
  JsonObject& add(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  JsonObject& add(const std::string& key, const Eigen::VectorXd& v) { return raw(key, jsonVector(v)); }
  std::string str() const { return "{" + body_ + "}"; }

 private:
  std::string body_;
};

}  // namespace gravcomp::experiment

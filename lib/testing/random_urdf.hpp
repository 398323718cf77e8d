#pragma once
// A seeded random URDF serial chain for cross-checks: revolute, continuous and prismatic joints
// with random origins (xyz, rpy) and non-normalized axes, links with full physical inertias in
// rotated inertial frames, fixed joints carrying massive links between them, and fixed side
// branches (sensor-like links) that must fold into their parents.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace gravcomp::testing {

struct RandomUrdf {
  std::string xml;
  int movable_joints = 0;
  bool has_prismatic = false;
};

class RandomUrdfGenerator {
 public:
  explicit RandomUrdfGenerator(unsigned seed) : rng_(seed) {}

  RandomUrdf make(int movable_joints) {
    RandomUrdf out;
    out.movable_joints = movable_joints;
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n<robot name=\"random\">\n  <link name=\"base\"/>\n";
    std::string parent = "base";
    int fixed = 0;
    for (int i = 0; i < movable_joints; ++i) {
      if (uniform(0, 1) < 0.3) {  // a fixed joint with a massive link before the next movable one
        const std::string link = "fixed_link" + std::to_string(fixed);
        xml << joint("fixed" + std::to_string(fixed++), "fixed", parent, link) << massiveLink(link);
        parent = link;
      }
      const double pick = uniform(0, 1);
      const char* type = pick < 0.45 ? "revolute" : pick < 0.7 ? "continuous" : "prismatic";
      out.has_prismatic = out.has_prismatic || pick >= 0.7;
      const std::string link = "link" + std::to_string(i);
      xml << joint("joint" + std::to_string(i), type, parent, link) << (uniform(0, 1) < 0.1 ? "  <link name=\"" + link + "\"/>\n" : massiveLink(link));
      if (uniform(0, 1) < 0.3) {  // a fixed side branch
        const std::string side = "sensor" + std::to_string(i);
        xml << joint("sensor_mount" + std::to_string(i), "fixed", link, side) << massiveLink(side);
      }
      parent = link;
    }
    xml << joint("tool_mount", "fixed", parent, "tool") << "  <link name=\"tool\"/>\n</robot>\n";
    out.xml = xml.str();
    return out;
  }

  /// Writes the URDF to a file and returns its path.
  static std::string write(const RandomUrdf& robot, const std::string& path) {
    std::ofstream(path) << robot.xml;
    return path;
  }

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

 private:
  static std::string num(double x) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
  }
  std::string triple(double lo, double hi) { return num(uniform(lo, hi)) + " " + num(uniform(lo, hi)) + " " + num(uniform(lo, hi)); }

  std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child) {
    const std::string axis = triple(-2, 2);  // not normalized, on purpose
    std::string text = "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
                       "\"/>\n    <child link=\"" + child + "\"/>\n    <origin xyz=\"" + triple(-0.4, 0.4) + "\" rpy=\"" +
                       triple(-3.1, 3.1) + "\"/>\n";
    if (type != "fixed") text += "    <axis xyz=\"" + axis + "\"/>\n";
    if (type == "revolute") text += "    <limit lower=\"-2.5\" upper=\"2.5\" effort=\"10\" velocity=\"1\"/>\n";
    if (type == "prismatic") text += "    <limit lower=\"-0.3\" upper=\"0.3\" effort=\"10\" velocity=\"1\"/>\n";
    return text + "  </joint>\n";
  }

  // Principal moments that satisfy the triangle inequality, in a randomly turned inertial frame.
  std::string massiveLink(const std::string& name) {
    const double a = uniform(0.01, 0.2), b = uniform(0.01, 0.2), c = uniform(std::fabs(a - b) + 1e-3, a + b);
    return "  <link name=\"" + name + "\">\n    <inertial>\n      <origin xyz=\"" + triple(-0.3, 0.3) + "\" rpy=\"" +
           triple(-3.1, 3.1) + "\"/>\n      <mass value=\"" + num(uniform(0.1, 4.0)) + "\"/>\n      <inertia ixx=\"" +
           num(a) + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + num(b) + "\" iyz=\"0\" izz=\"" + num(c) +
           "\"/>\n    </inertial>\n  </link>\n";
  }

  std::mt19937 rng_;
};

}  // namespace gravcomp::testing

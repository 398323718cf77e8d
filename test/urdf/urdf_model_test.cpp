// parseUrdfModel(), the URDF layer's interface to urdfdom's own model: the document's links and
// joints as urdfdom reads them, and the loader's refusals with one-line messages.
#include <string>

#include <gtest/gtest.h>
#include <urdf_model/model.h>

#include "gravcomp/urdf.hpp"
#include "gravcomp/urdf_model.hpp"

namespace {

const char* kTwoLinks =
    "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><inertial><mass value=\"2.5\"/>"
    "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
    "<joint name=\"j\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 3\"/>"
    "<limit lower=\"-1\" upper=\"2\" effort=\"7\" velocity=\"1\"/></joint></robot>";

TEST(UrdfModel, GivesUrdfdomsOwnReading) {
  const auto model = gravcomp::parseUrdfModel(kTwoLinks, "<two links>");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getRoot()->name, "a");
  const auto joint = model->getJoint("j");
  ASSERT_TRUE(joint);
  EXPECT_EQ(joint->type, urdf::Joint::PRISMATIC);
  EXPECT_EQ(joint->axis.z, 3.0) << "urdfdom's axis, not normalized: interpreting it is the caller's";
  EXPECT_EQ(model->getLink("b")->inertial->mass, 2.5);
  EXPECT_EQ(joint->limits->effort, 7.0);
}

TEST(UrdfModel, RefusesWhatTheLoaderRefusesOnOneLine) {
  const auto message = [](const std::string& xml) {
    try {
      (void)gravcomp::parseUrdfModel(xml, "<bad\nname>");
    } catch (const gravcomp::UrdfError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  // urdfdom logs an error for an unparsable mass and would read 0 kg.
  std::string bad_mass = kTwoLinks;
  bad_mass.replace(bad_mass.find("2.5"), 3, "heavy");
  for (const std::string& xml : {std::string("<robot name=\"r\">"), bad_mass, std::string(300, '<') + "robot/>"}) {
    const std::string text = message(xml);
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
    EXPECT_NE(text.find("URDF <bad\\nname>"), std::string::npos) << text;
    EXPECT_NE(text.find("is not valid"), std::string::npos) << text;
  }
  std::string deep = "<robot name=\"r\">";
  for (int k = 0; k < 300; ++k) deep += "<a>";
  EXPECT_NE(message(deep).find("nests 301 elements deep"), std::string::npos) << message(deep);
}

}  // namespace

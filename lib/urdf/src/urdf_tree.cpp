#include "urdf_tree.hpp"

#include <algorithm>

#include "gravcomp/urdf.hpp"
#include "urdf_parse.hpp"

namespace gravcomp::detail {

bool isMovable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

const char* jointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

UrdfTree::UrdfTree(const urdf::ModelInterface& model, const std::string& source) {
  const auto fail = [&](const std::string& what) { throw UrdfError(printable("URDF " + source + ": " + what)); };
  nodes_.reserve(model.links_.size());
  for (const auto& [name, link] : model.links_) {
    index_.emplace(name, static_cast<int>(nodes_.size()));
    nodes_.push_back(Node{link.get(), -1, nullptr, {}});
  }
  for (const auto& [name, joint] : model.joints_) {
    if (joint->parent_link_name == joint->child_link_name)
      fail("joint '" + name + "' connects link '" + joint->child_link_name + "' to itself");
    const int parent = find(joint->parent_link_name), child = find(joint->child_link_name);
    if (parent < 0 || child < 0)
      fail("joint '" + name + "' names a link that does not exist ('" +
           (parent < 0 ? joint->parent_link_name : joint->child_link_name) + "')");
    Node& node = nodes_[static_cast<std::size_t>(child)];
    if (node.joint)
      fail("link '" + joint->child_link_name + "' is the child of two joints ('" + node.joint->name + "' and '" + name +
           "'): a URDF is a tree, and these joints close a loop");
    node.parent = parent;
    node.joint = joint.get();
    nodes_[static_cast<std::size_t>(parent)].children.push_back(child);
  }
  std::vector<int> roots;
  for (int i = 0; i < size(); ++i)
    if (nodes_[static_cast<std::size_t>(i)].parent < 0) roots.push_back(i);
  if (roots.size() != 1) {
    if (roots.empty()) fail("every link has a parent, so the joints form a loop and there is no root link");
    fail("it has " + std::to_string(roots.size()) + " root links ('" + name(roots[0]) + "', '" + name(roots[1]) +
         "', ...): the links are not connected by joints into one tree");
  }
  root_ = roots[0];
  const std::vector<int> reached = subtree(root_);
  if (static_cast<int>(reached.size()) != size()) {
    std::vector<bool> seen(nodes_.size(), false);
    for (int i : reached) seen[static_cast<std::size_t>(i)] = true;
    int start = 0;
    while (seen[static_cast<std::size_t>(start)]) ++start;
    // Climbing parents from an unreached link must come back to a link already visited: a loop.
    std::vector<bool> on_walk(nodes_.size(), false);
    int link = start;
    while (!on_walk[static_cast<std::size_t>(link)]) {
      on_walk[static_cast<std::size_t>(link)] = true;
      link = nodes_[static_cast<std::size_t>(link)].parent;
    }
    std::string loop = name(link);  // parents climbed from `link` back to it, at most six shown
    int shown = 1;
    for (int k = node(link).parent; k != link && shown < 6; k = node(k).parent, ++shown) loop = name(k) + " -> " + loop;
    loop = name(link) + " -> " + (shown == 6 ? "... -> " : "") + loop;
    fail("its joints form a loop (" + loop + "), not connected to the root link '" + name(root_) + "'");
  }
}

int UrdfTree::find(const std::string& link_name) const {
  const auto it = index_.find(link_name);
  return it == index_.end() ? -1 : it->second;
}

bool UrdfTree::isAtOrBelow(int link, int ancestor) const {
  for (; link >= 0; link = node(link).parent)
    if (link == ancestor) return true;
  return false;
}

std::vector<int> UrdfTree::path(int top, int bottom) const {
  std::vector<int> out;
  for (int link = bottom; link >= 0; link = node(link).parent) {
    out.push_back(link);
    if (link == top) break;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<int> UrdfTree::subtree(int top) const {
  std::vector<int> out{top};
  for (std::size_t k = 0; k < out.size(); ++k)  // breadth first: parents before children
    for (int child : node(out[k]).children) out.push_back(child);
  return out;
}

}  // namespace gravcomp::detail

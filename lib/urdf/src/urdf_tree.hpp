#pragma once
// Private to the library: a URDF's links and joints as a checked tree. urdfdom accepts a joint back
// to an ancestor or from a link to itself and links its tree into a loop; this tree refuses them
// before anything walks it, and every walk here is iterative (100 000-link branches are fine).
// Used by the URDF loader.

#include <string>
#include <unordered_map>
#include <vector>

#include <urdf_model/model.h>

namespace gravcomp::detail {

class UrdfTree {
 public:
  struct Node {
    const urdf::Link* link = nullptr;
    int parent = -1;                              ///< -1 for the root
    const urdf::Joint* joint = nullptr;           ///< the joint from the parent; nullptr for the root
    std::vector<int> children;                    ///< in urdfdom's order of the joints (by name)
  };

  /// Throws gravcomp::UrdfError ("URDF <source>: ...", one line) for a joint from a link to
  /// itself, a link that is the child of two joints, links not connected to the root (a cycle),
  /// or a joint naming a link that does not exist.
  UrdfTree(const urdf::ModelInterface& model, const std::string& source);

  int root() const { return root_; }
  int size() const { return static_cast<int>(nodes_.size()); }
  const Node& node(int index) const { return nodes_[static_cast<std::size_t>(index)]; }
  const std::string& name(int index) const { return node(index).link->name; }
  /// -1 when there is no such link.
  int find(const std::string& link_name) const;

  /// Whether `link` is `ancestor` or lies below it.
  bool isAtOrBelow(int link, int ancestor) const;
  /// Links from `top` down to `bottom`, both included; `bottom` must be at or below `top`.
  std::vector<int> path(int top, int bottom) const;
  /// `top` and every link below it, parents before children.
  std::vector<int> subtree(int top) const;

 private:
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> index_;
  int root_ = -1;
};

bool isMovable(const urdf::Joint& joint);
const char* jointTypeName(int type);

}  // namespace gravcomp::detail

#pragma once
/// Resolution of the paths written in links. The forms are SOFA's:
///
///   @/child/comp       absolute, from the root (the root's own name may be
///                      written first: @/root/child/comp)
///   @../sibling/comp   relative to the node holding the link's owner
///   @child/comp        relative, going down
///   @name              a component or child node named `name` in the owner's
///                      node, else in the nearest ancestor that has one
///   @path.field        a Data field of the object named by `path`
///   @[-1]              SOFA's index path: the object declared just before the
///                      link's owner in its node ([-2] the one before, ...)
///
/// A link to a node where a component is expected names the node's one
/// component of the link's type (SOFA's object1="@FirstObject" for the state
/// of node FirstObject): see Simulation's link binding.

#include <string>
#include <string_view>

namespace flexgraph {

class Base;
class BaseData;
class Node;

namespace paths {

/// The node or component that `path` (without '@') names, seen from `from`;
/// nullptr with `why` set when there is none. `owner`, the object holding the
/// link, anchors index paths ([-1]); without it they are refused.
Base* findObject(const Node& from, std::string_view path, std::string& why, const Base* owner = nullptr);

/// The Data field that `path` ("obj.field", without '@') names; nullptr with `why` set.
BaseData* findField(const Node& from, std::string_view path, std::string& why, const Base* owner = nullptr);

} // namespace paths
} // namespace flexgraph

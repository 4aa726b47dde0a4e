// The ASF reader: asf_amc.h describes the format and the conversion.
#include <Eigen/Geometry>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "motion/acclaim.h"
#include "util/error.h"

namespace synopsis::acclaim {
namespace {

// Axes in the order they apply: "XYZ" = {0, 1, 2}, meaning Rz*Ry*Rx.
using AxisOrder = std::array<int, 3>;

struct Bone {
  std::string name;
  long line = 0;  // where its block begins
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0.0;
  Eigen::Vector3d axis_angles = Eigen::Vector3d::Zero();  // x, y, z in the ASF's angle unit
  AxisOrder axis_order = {0, 1, 2};
  std::vector<Dof> dofs;
  int parent = -1;
  std::vector<int> children;  // in :hierarchy order
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

int axis_index(char c) {
  switch (c) {
    case 'x':
    case 'X': return 0;
    case 'y':
    case 'Y': return 1;
    case 'z':
    case 'Z': return 2;
    default: return -1;
  }
}

double number(TextScanner& in, const std::string& what) {
  const Token t = in.peek();
  const double value = in.expect_number(what);
  if (std::abs(value) > kMaxMagnitude)
    in.fail(t, "expected " + what + " of magnitude at most 1e6, found " + quoted(t.text));
  return value;
}

Eigen::Vector3d vector3(TextScanner& in, const std::string& what) {
  Eigen::Vector3d v;
  for (int axis = 0; axis < 3; ++axis) v[axis] = number(in, std::string("the ") + "xyz"[axis] + " of " + what);
  return v;
}

Token word_on_line(TextScanner& in, const Token& key, const std::string& what) {
  if (in.at_line_start()) in.fail(key, "expected " + what + " after '" + std::string(key.text) + "'");
  return in.next();
}

AxisOrder axis_order(TextScanner& in, const Token& key) {
  const Token t = word_on_line(in, key, "a rotation order like XYZ");
  AxisOrder order{};
  std::array<bool, 3> used{};
  bool ok = t.text.size() == 3;
  for (size_t i = 0; ok && i < 3; ++i) {
    const int axis = axis_index(t.text[i]);
    ok = axis >= 0 && !used[axis];
    if (ok) used[axis] = true, order[i] = axis;
  }
  if (!ok) in.fail(t, "expected a rotation order of X, Y and Z like XYZ, found " + quoted(t.text));
  return order;
}

// The rest of the line: dofs like `rx ry rz` (bones) or `TX TY TZ RX RY RZ` (the root's order).
std::vector<Dof> dof_list(TextScanner& in, const Token& key) {
  std::vector<Dof> dofs;
  while (!in.at_line_start()) {
    const Token t = in.next();
    const std::string name = lower(t.text);
    if (name == "l") in.fail(t, "dof 'l' (bone stretching) is not supported; expected rx, ry, rz, tx, ty or tz");
    const bool ok = name.size() == 2 && (name[0] == 'r' || name[0] == 't') && axis_index(name[1]) >= 0;
    if (!ok) in.fail(t, "expected a dof rx, ry, rz, tx, ty or tz, found " + quoted(t.text));
    const Dof dof{name[0] == 't', axis_index(name[1])};
    for (const Dof& d : dofs)
      if (d == dof) in.fail(t, "dof " + quoted(t.text) + " is listed twice");
    dofs.push_back(dof);
  }
  if (dofs.empty()) in.fail(key, "expected dofs like 'rx ry rz' after '" + std::string(key.text) + "'");
  return dofs;
}

// `limits (lo hi) (lo hi) ...`, one interval per dof, often one per line. They constrain capture,
// not playback, so they are checked for shape only.
void skip_limits(TextScanner& in) {
  int depth = 0;
  for (bool first = true;; first = false) {
    const bool line_start = in.at_line_start();
    const Token t = in.peek();
    if (depth == 0 && !first && !starts_with(t.text, '(')) return;
    if (depth > 0 && line_start) in.fail(t, "expected ')' closing the limit interval, found " + quoted(t.text));
    if (depth == 0 && !starts_with(t.text, '(')) in.fail(t, "expected a limit interval '(', found " + quoted(t.text));
    in.next();
    for (const char c : t.text) {
      depth += c == '(' ? 1 : c == ')' ? -1 : 0;
      if (depth < 0 || depth > 1) in.fail(t, "unbalanced parentheses in limits: " + quoted(t.text));
    }
  }
}

class AsfParser {
 public:
  AsfParser(std::string_view text, const std::string& file) : in_(file, text) {
    bones_.emplace_back().name = "root";
    index_.emplace("root", 0);
  }

  void parse() {
    while (true) {
      skip_comments(in_);
      const Token t = in_.next();
      if (t.at_end()) break;
      if (t.text == ":units") parse_units();
      else if (t.text == ":root") parse_root(t);
      else if (t.text == ":bonedata") parse_bonedata();
      else if (t.text == ":hierarchy") parse_hierarchy();
      else if (starts_with(t.text, ':')) skip_section();  // :version, :name, :documentation, ...
      else in_.fail(t, "expected an ASF section like ':root' or ':bonedata', found " + quoted(t.text));
    }
    if (!have_root_) in_.fail_here("expected a :root section, found the end of the file");
  }

  // Joints in depth-first order from the root, which is cgspeed's BVH order for CMU skeletons.
  Skeleton skeleton(double scale, std::vector<JointChannels>* channels) const {
    const std::vector<int> order = joint_order();
    std::vector<int> joint_of(bones_.size());
    for (size_t j = 0; j < order.size(); ++j) joint_of[order[j]] = static_cast<int>(j);
    Skeleton out;
    size_t values = 0;
    for (const int b : order) {
      const Bone& bone = bones_[b];
      const Eigen::Vector3d offset =
          b == 0 ? Eigen::Vector3d(root_position_ * scale) : end_of(bones_[bone.parent], scale);
      out.names.push_back(bone.name);
      out.parents.push_back(b == 0 ? -1 : joint_of[bone.parent]);
      out.offsets.push_back(offset);
      if (b != 0 && bone.children.empty()) out.end_sites.push_back({joint_of[b], end_of(bone, scale)});
      Eigen::Quaterniond axis = Eigen::Quaterniond::Identity();
      for (const int a : bone.axis_order) axis = axis_rotation(a, bone.axis_angles[a] * angle_scale_) * axis;
      channels->push_back({bone.name, bone.dofs, axis, offset, values});
      values += bone.dofs.size();
    }
    SYNOPSIS_CHECK(out.valid());
    return out;
  }

  double angle_scale() const { return angle_scale_; }

 private:
  static Eigen::Vector3d end_of(const Bone& bone, double scale) { return bone.direction * (bone.length * scale); }

  bool section_ends() {
    skip_comments(in_);
    const Token t = in_.peek();
    return t.at_end() || starts_with(t.text, ':');
  }

  void skip_section() {
    in_.rest_of_line();
    while (!section_ends()) {
      in_.next();
      in_.rest_of_line();
    }
  }

  void parse_units() {
    while (!section_ends()) {
      const Token key = in_.next();
      if (key.text == "angle") {
        const Token unit = word_on_line(in_, key, "deg or rad");
        const std::string u = lower(unit.text);
        if (u != "deg" && u != "rad") in_.fail(unit, "expected the angle unit deg or rad, found " + quoted(unit.text));
        angle_scale_ = u == "deg" ? std::numbers::pi / 180.0 : 1.0;
      } else if (key.text == "mass" || key.text == "length") {
        // Checked but not applied: CMU's BVH conversions keep the ASF's length units too.
        number(in_, "the " + std::string(key.text) + " unit");
      } else {
        in_.rest_of_line();
      }
    }
  }

  void parse_root(const Token& section) {
    if (have_root_) in_.fail(section, "a second :root section");
    have_root_ = true;
    Bone& root = bones_[0];
    while (!section_ends()) {
      const Token key = in_.next();
      if (key.text == "order") root.dofs = dof_list(in_, key);
      else if (key.text == "axis") root.axis_order = axis_order(in_, key);
      else if (key.text == "position") root_position_ = vector3(in_, "the root position");
      else if (key.text == "orientation") root.axis_angles = vector3(in_, "the root orientation");
      else in_.fail(key, "expected order, axis, position or orientation in :root, found " + quoted(key.text));
    }
  }

  void parse_bonedata() {
    while (!section_ends()) {
      const Token begin = in_.expect("begin");
      if (bones_.size() >= static_cast<size_t>(int_limit(Limit::kJoints)))
        in_.fail(begin, "too many bones (with the root): " + over_limit(Limit::kJoints));
      Bone bone;
      bone.line = begin.line;
      bool has_direction = false, has_length = false, has_axis = false;
      while (true) {
        skip_comments(in_);
        const Token key = in_.next();
        if (key.at_end())
          in_.fail(key, "expected 'end' closing the bone begun at line " + std::to_string(begin.line) +
                            ", found the end of the file");
        if (key.text == "end") {
          const char* missing = bone.name.empty() ? "name"
                                : !has_direction  ? "direction"
                                : !has_length     ? "length"
                                : !has_axis       ? "axis"
                                                  : nullptr;
          if (missing)
            in_.fail(key,
                     "expected '" + std::string(missing) + "' in the bone begun at line " + std::to_string(begin.line));
          break;
        }
        if (key.text == "id") {
          in_.expect_integer("a bone id", 0, 1L << 30);  // ids are not referred to anywhere
        } else if (key.text == "name") {
          if (!bone.name.empty()) in_.fail(key, "a second name for bone '" + bone.name + "'");
          const Token name = word_on_line(in_, key, "a bone name");
          const auto [it, added] = index_.emplace(std::string(name.text), static_cast<int>(bones_.size()));
          if (!added)
            in_.fail(name, it->second == 0 ? "the bone name 'root' is reserved for the root"
                                           : "bone name " + quoted(name.text) + " is used twice (first at line " +
                                                 std::to_string(bones_[it->second].line) + ")");
          bone.name = name.text;
        } else if (key.text == "direction") {
          bone.direction = vector3(in_, "the bone direction");
          has_direction = true;
        } else if (key.text == "length") {
          const Token t = in_.peek();
          bone.length = number(in_, "the bone length");
          if (bone.length < 0) in_.fail(t, "expected a bone length >= 0, found " + quoted(t.text));
          has_length = true;
        } else if (key.text == "axis") {
          bone.axis_angles = vector3(in_, "the bone axis");
          bone.axis_order = axis_order(in_, key);
          has_axis = true;
        } else if (key.text == "dof") {
          bone.dofs = dof_list(in_, key);
        } else if (key.text == "limits") {
          skip_limits(in_);
        } else if (key.text == "bodymass" || key.text == "cofmass") {
          in_.rest_of_line();
        } else {
          in_.fail(key, "expected a bone field (id, name, direction, length, axis, dof, limits) or 'end', found " +
                            quoted(key.text));
        }
      }
      bones_.push_back(std::move(bone));
    }
  }

  int bone_index(const Token& t) {
    const auto it = index_.find(t.text);
    if (it == index_.end()) in_.fail(t, "unknown bone " + quoted(t.text) + " in :hierarchy");
    return it->second;
  }

  void parse_hierarchy() {
    skip_comments(in_);
    const Token begin = in_.expect("begin");
    hierarchy_line_ = begin.line;
    while (true) {
      skip_comments(in_);
      const Token parent = in_.next();
      if (parent.at_end())
        in_.fail(parent, "expected 'end' closing the :hierarchy begun at line " + std::to_string(begin.line) +
                             ", found the end of the file");
      if (parent.text == "end") return;
      const int p = bone_index(parent);
      while (!in_.at_line_start()) {
        const Token child = in_.next();
        const int c = bone_index(child);
        if (c == 0) in_.fail(child, "the root cannot be a child in :hierarchy");
        if (c == p) in_.fail(child, "bone " + quoted(child.text) + " cannot be its own parent");
        if (bones_[c].parent >= 0)
          in_.fail(child,
                   "bone " + quoted(child.text) + " already has the parent '" + bones_[bones_[c].parent].name + "'");
        bones_[c].parent = p;
        bones_[p].children.push_back(c);
      }
    }
  }

  // Every bone has at most one parent and the root none, so the walk visits a tree: no bone twice.
  std::vector<int> joint_order() const {
    std::vector<int> order;
    std::vector<std::pair<int, size_t>> stack = {{0, 0}};  // bone, depth below the root
    while (!stack.empty()) {
      const auto [b, depth] = stack.back();
      stack.pop_back();
      if (depth > static_cast<size_t>(limit(Limit::kDepth)))
        throw InputError(in_.file(), hierarchy_line_, 0,
                         "bone '" + bones_[b].name + "' is " + std::to_string(depth) +
                             " levels below the root: " + over_limit(Limit::kDepth));
      order.push_back(b);
      for (auto c = bones_[b].children.rbegin(); c != bones_[b].children.rend(); ++c) stack.emplace_back(*c, depth + 1);
    }
    if (order.size() == bones_.size()) return order;
    std::vector<bool> reached(bones_.size());
    for (const int b : order) reached[b] = true;
    int b = 0;
    while (reached[b]) ++b;  // one is unreached: fewer joints than bones
    throw unreachable(b);
  }

  InputError unreachable(int bone) const {
    // Going up from an unreached bone ends at a parentless bone other than the root, or loops.
    int top = bone;
    for (size_t steps = 0; steps <= bones_.size() && bones_[top].parent >= 0; ++steps) top = bones_[top].parent;
    const std::string name = "bone '" + bones_[bone].name + "' is not connected to the root: ";
    const std::string why = bones_[top].parent >= 0 ? "its ancestors form a cycle"
                            : top == bone           ? "it has no parent"
                                                    : "its ancestor '" + bones_[top].name + "' has no parent";
    return InputError(in_.file(), hierarchy_line_, 0,
                      name + why + (hierarchy_line_ > 0 ? " in :hierarchy" : " (there is no :hierarchy section)"));
  }

  TextScanner in_;
  std::vector<Bone> bones_;  // bones_[0] is the root
  std::map<std::string, int, std::less<>> index_;
  Eigen::Vector3d root_position_ = Eigen::Vector3d::Zero();
  double angle_scale_ = std::numbers::pi / 180.0;  // Acclaim's default unit is degrees
  bool have_root_ = false;
  long hierarchy_line_ = 0;
};

}  // namespace

AsfSkeleton parse_asf(std::string_view text, const std::string& file, double scale) {
  AsfParser parser(text, file);
  parser.parse();
  AsfSkeleton asf;
  asf.skeleton = parser.skeleton(scale, &asf.channels);
  asf.angle_scale = parser.angle_scale();
  return asf;
}

}  // namespace synopsis::acclaim

#include "motion/asf_amc.h"

#include <Eigen/Geometry>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <vector>

#include "util/text_scanner.h"
#include "util/error.h"
#include "util/limits.h"

namespace synopsis {
namespace {

// Far beyond any capture (a CMU unit is ~5.6 cm), small enough that no later product overflows.
constexpr double kMaxMagnitude = 1e6;

struct Dof {
  bool translation = false;
  int axis = 0;  // 0, 1, 2 = x, y, z
  bool operator==(const Dof&) const = default;
};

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

// What the AMC reader needs to turn one joint's values into its local transform.
struct JointChannels {
  std::string name;
  std::vector<Dof> dofs;
  Eigen::Quaterniond axis;  // C
  Eigen::Vector3d offset;   // scaled rest translation
  size_t first_value = 0;   // into the per-frame value array
};

std::string quoted(std::string_view s) {
  if (s.empty()) return "the end of the file";
  return "'" + std::string(s.substr(0, 40)) + (s.size() > 40 ? "...'" : "'");
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool starts_with(std::string_view s, char c) { return !s.empty() && s.front() == c; }

int axis_index(char c) {
  switch (c) {
    case 'x': case 'X': return 0;
    case 'y': case 'Y': return 1;
    case 'z': case 'Z': return 2;
    default: return -1;
  }
}

std::string dof_name(const Dof& d) { return std::string(1, d.translation ? 't' : 'r') + "xyz"[d.axis]; }

std::string dof_names(const std::vector<Dof>& dofs) {
  std::string s;
  for (const Dof& d : dofs) {
    if (!s.empty()) s += ' ';
    s += dof_name(d);
  }
  return s;
}

Eigen::Quaterniond axis_rotation(int axis, double radians) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(radians, Eigen::Vector3d::Unit(axis)));
}

// The format's only comments are whole lines starting with '#'.
void skip_comments(TextScanner& in) {
  while (in.at_line_start() && starts_with(in.peek().text, '#')) {
    in.next();
    in.rest_of_line();
  }
}

double number(TextScanner& in, const std::string& what) {
  const Token t = in.peek();
  const double value = in.expect_number(what);
  if (std::abs(value) > kMaxMagnitude) in.fail(t, "expected " + what + " of magnitude at most 1e6, found " + quoted(t.text));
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
    if (name == "l")
      in.fail(t, "dof 'l' (bone stretching) is not supported; expected rx, ry, rz, tx, ty or tz");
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
          const char* missing = bone.name.empty() ? "name" : !has_direction ? "direction" : !has_length ? "length"
                                : !has_axis ? "axis" : nullptr;
          if (missing) in_.fail(key, "expected '" + std::string(missing) + "' in the bone begun at line " +
                                         std::to_string(begin.line));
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
          in_.fail(child, "bone " + quoted(child.text) + " already has the parent '" + bones_[bones_[c].parent].name + "'");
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
        throw InputError(in_.file(), hierarchy_line_, 0, "bone '" + bones_[b].name + "' is " + std::to_string(depth) +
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
                            : top == bone          ? "it has no parent"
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

class AmcParser {
 public:
  AmcParser(std::string_view text, const std::string& file, const std::string& asf_file,
            const std::vector<JointChannels>& joints, double angle_scale, double scale)
      : in_(file, text), text_(text), asf_file_(asf_file), joints_(joints), angle_scale_(angle_scale), scale_(scale) {
    for (size_t j = 0; j < joints.size(); ++j) {
      index_.emplace(joints[j].name, static_cast<int>(j));
      value_count_ += joints[j].dofs.size();
    }
  }

  Motion parse() {
    parse_header();
    check_frame_count();
    std::vector<double> values(value_count_);
    std::vector<long> seen(joints_.size(), 0);  // the last frame that had a line for the joint
    long frame = 0;
    while (true) {
      skip_comments(in_);
      const Token t = in_.next();
      const bool frame_line = !t.at_end() && std::isdigit(static_cast<unsigned char>(t.text.front()));
      if (frame > 0 && !t.at_end() && !frame_line) {
        read_bone_line(t, frame, &values, &seen);
        continue;
      }
      if (frame > 0) finish_frame(t, frame, values, seen);
      if (t.at_end() && frame > 0) break;
      expect_frame_number(t, frame + 1);
      ++frame;
    }
    Motion motion;
    motion.frame_time = kAmcFrameTime;
    motion.frame_count = static_cast<int>(frame);
    motion.joint_count = static_cast<int>(joints_.size());
    motion.translations = std::move(translations_);
    motion.rotations = std::move(rotations_);
    return motion;
  }

 private:
  // `#` comments, `:FULLY-SPECIFIED` and the unit of the angles.
  void parse_header() {
    while (true) {
      skip_comments(in_);
      if (!starts_with(in_.peek().text, ':')) return;
      const Token t = in_.next();
      if (t.text == ":DEGREES") angle_scale_ = std::numbers::pi / 180.0;
      if (t.text == ":RADIANS") angle_scale_ = 1.0;
      in_.rest_of_line();
    }
  }

  // A frame can be a few bytes of text while every joint costs 56 bytes a frame, so the file size
  // alone does not bound memory. The lines that start with a digit are the frames (or errors
  // the parse will find): counting them first refuses an endless clip before anything is stored.
  void check_frame_count() const {
    std::int64_t frames = 0;
    bool line_start = true;
    for (const char c : text_) {
      if (line_start && std::isdigit(static_cast<unsigned char>(c))) ++frames;
      if (c == '\n') line_start = true;
      else if (c != ' ' && c != '\t') line_start = false;
    }
    const std::int64_t poses = frames * static_cast<std::int64_t>(joints_.size());
    if (poses > limit(Limit::kJointPoses))
      throw InputError(in_.file(), 0, 0, "too many frames: " + std::to_string(frames) + " frames of " +
                                             std::to_string(joints_.size()) + " joints are " + std::to_string(poses) +
                                             " joint poses: " + over_limit(Limit::kJointPoses));
  }

  void expect_frame_number(const Token& t, long expected) {
    long value = 0;
    const char* end = t.text.data() + t.text.size();
    const auto result = std::from_chars(t.text.data(), end, value);
    if (t.at_end() || result.ec != std::errc() || result.ptr != end || value != expected)
      in_.fail(t, "expected frame number " + std::to_string(expected) + ", found " + quoted(t.text));
    if (!in_.at_line_start()) in_.fail(in_.peek(), "expected only the frame number on its line, found " +
                                                       quoted(in_.peek().text));

  }

  void read_bone_line(const Token& name, long frame, std::vector<double>* values, std::vector<long>* seen) {
    const auto it = index_.find(name.text);
    if (it == index_.end())
      in_.fail(name, "unknown bone " + quoted(name.text) + ": expected a bone of " + asf_file_ + " or a frame number");
    const int j = it->second;
    if ((*seen)[j] == frame) in_.fail(name, "bone " + quoted(name.text) + " appears twice in frame " + std::to_string(frame));
    (*seen)[j] = frame;
    const JointChannels& joint = joints_[j];
    const auto expected = [&] {
      return "expected " + std::to_string(joint.dofs.size()) + " values for bone '" + joint.name + "' (" +
             dof_names(joint.dofs) + ")";
    };
    for (size_t i = 0; i < joint.dofs.size(); ++i) {
      if (in_.at_line_start()) in_.fail(name, expected() + ", found " + std::to_string(i));
      const Token t = in_.next();
      const auto value = parse_finite_double(t.text);
      if (!value || std::abs(*value) > kMaxMagnitude)
        in_.fail(t, "expected " + joint.name + " " + dof_name(joint.dofs[i]) +
                        " (a finite number of magnitude at most 1e6), found " + quoted(t.text));
      (*values)[joint.first_value + i] = *value;
    }
    if (!in_.at_line_start()) in_.fail(in_.peek(), expected() + ", found more: " + quoted(in_.peek().text));
  }

  // `next` is the token after the frame's lines: the next frame number or the end of the file.
  void finish_frame(const Token& next, long frame, const std::vector<double>& values, const std::vector<long>& seen) {
    for (size_t j = 0; j < joints_.size(); ++j)
      if (!joints_[j].dofs.empty() && seen[j] != frame)
        in_.fail(next, "expected a line for bone '" + joints_[j].name + "' in frame " + std::to_string(frame) +
                           ", found " + quoted(next.text));
    for (size_t j = 0; j < joints_.size(); ++j) {
      const JointChannels& joint = joints_[j];
      Eigen::Quaterniond m = Eigen::Quaterniond::Identity();
      Eigen::Vector3d shift = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < joint.dofs.size(); ++i) {
        const double v = values[joint.first_value + i];
        if (joint.dofs[i].translation) shift[joint.dofs[i].axis] += v * scale_;
        else m = axis_rotation(joint.dofs[i].axis, v * angle_scale_) * m;
      }
      // A bone's translation dofs move it in its axis frame; the root's are world positions.
      translations_.push_back(joint.offset + (j == 0 ? shift : joint.axis * shift));
      rotations_.push_back((joint.axis * m * joint.axis.conjugate()).normalized());
    }
  }

  TextScanner in_;
  std::string_view text_;
  const std::string& asf_file_;
  const std::vector<JointChannels>& joints_;
  double angle_scale_;
  double scale_;
  std::map<std::string_view, int, std::less<>> index_;
  size_t value_count_ = 0;
  std::vector<Eigen::Vector3d> translations_;
  std::vector<Eigen::Quaterniond> rotations_;
};

}  // namespace

AsfAmcData parse_asf_amc(std::string_view asf_text, const std::string& asf_file, std::string_view amc_text,
                         const std::string& amc_file, double scale) {
  if (!(std::isfinite(scale) && scale > 0)) throw InputError("the length scale must be a positive finite number");
  AsfParser asf(asf_text, asf_file);
  asf.parse();
  std::vector<JointChannels> channels;
  AsfAmcData data;
  data.skeleton = asf.skeleton(scale, &channels);
  data.motion = AmcParser(amc_text, amc_file, asf_file, channels, asf.angle_scale(), scale).parse();
  return data;
}

AsfAmcData read_asf_amc(const std::string& asf_path, const std::string& amc_path, double scale) {
  const std::string asf = read_text_file(asf_path);
  const std::string amc = read_text_file(amc_path);
  return parse_asf_amc(asf, asf_path, amc, amc_path, scale);
}

}  // namespace synopsis

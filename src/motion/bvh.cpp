#include "motion/bvh.h"

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>
#include <vector>

#include "util/error.h"
#include "util/limits.h"
#include "util/text_scanner.h"

namespace synopsis {
namespace {

// Listed so that `index % 3` is the axis and `index >= 3` means a rotation.
constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};

struct JointChannels {
  std::array<int, 6> channels{};  // indices into kChannelNames, in file order
  int count = 0;
};

class BvhParser {
 public:
  BvhParser(std::string_view text, const std::string& file, double scale)
      : in_(file, text), text_end_(text.data() + text.size()), scale_(scale) {}

  BvhData parse() {
    parse_hierarchy();
    parse_motion();
    return {std::move(skeleton_), std::move(motion_), std::move(warnings_)};
  }

 private:
  // Cut like the scanner's own messages, so a line of garbage cannot make a huge message.
  static std::string quoted(std::string_view s) {
    std::string q = "'";
    q += s.substr(0, 40);
    q += s.size() > 40 ? "...'" : "'";
    return q;
  }

  Eigen::Vector3d read_offset() {
    in_.expect("OFFSET");
    Eigen::Vector3d offset;
    for (int axis = 0; axis < 3; ++axis)
      offset[axis] = in_.expect_number(std::string("the ") + "xyz"[axis] + " of OFFSET");
    return scale_ * offset;
  }

  JointChannels read_channels() {
    in_.expect("CHANNELS");
    JointChannels jc;
    jc.count = static_cast<int>(in_.expect_integer("a channel count", 1, 6));
    for (int i = 0; i < jc.count; ++i) {
      const Token t = in_.expect_word("a channel name");
      int kind = 0;
      while (kind < 6 && kChannelNames[kind] != t.text) ++kind;
      if (kind == 6)
        in_.fail(t,
                 "expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or "
                 "Zrotation), found " +
                     quoted(t.text));
      for (int k = 0; k < i; ++k)
        if (jc.channels[k] == kind)
          in_.fail(t, "channel " + quoted(t.text) + " is listed twice; expected each channel once");
      jc.channels[i] = kind;
    }
    return jc;
  }

  // Reads `name { OFFSET ... CHANNELS ... ` after ROOT or JOINT; the children and '}' come later.
  int begin_joint(const Token& keyword, int parent, size_t depth) {
    if (skeleton_.joint_count() >= int_limit(Limit::kJoints))
      in_.fail(keyword, "too many joints: " + over_limit(Limit::kJoints));
    if (depth > static_cast<size_t>(limit(Limit::kDepth)))
      in_.fail(keyword, "a joint " + std::to_string(depth) + " levels below the root: " + over_limit(Limit::kDepth));
    const Token name = in_.expect_word("a joint name after " + std::string(keyword.text));
    if (name.text == "{" || name.text == "}")
      in_.fail(name, "expected a joint name after " + std::string(keyword.text) + ", found " + quoted(name.text));
    const auto [it, inserted] = first_line_.try_emplace(name.text, name.line);
    if (!inserted)
      in_.fail(name, "duplicate joint name " + quoted(name.text) + " (first declared on line " +
                         std::to_string(it->second) + "); expected unique names");
    in_.expect("{");
    skeleton_.names.emplace_back(name.text);
    skeleton_.parents.push_back(parent);
    skeleton_.offsets.push_back(read_offset());
    channels_.push_back(read_channels());
    joint_lines_.push_back(name.line);
    channel_count_ += channels_.back().count;
    return skeleton_.joint_count() - 1;
  }

  // Iterative, with an explicit stack of open joints, so nesting depth cannot exhaust the call stack.
  void parse_hierarchy() {
    in_.expect("HIERARCHY");
    const Token root = in_.expect("ROOT");
    std::vector<int> open = {begin_joint(root, -1, 0)};
    while (!open.empty()) {
      const int joint = open.back();
      const Token t = in_.next();
      if (t.text == "JOINT") {
        open.push_back(begin_joint(t, joint, open.size()));
      } else if (t.text == "End") {
        in_.expect("Site");
        in_.expect("{");
        skeleton_.end_sites.push_back({joint, read_offset()});
        in_.expect("}");
      } else if (t.text == "}") {
        open.pop_back();
      } else {
        const std::string where =
            "joint " + quoted(skeleton_.names[joint]) + " (line " + std::to_string(joint_lines_[joint]) + ")";
        if (t.at_end()) in_.fail(t, "expected '}' closing " + where + ", found the end of the file");
        in_.fail(t, "expected JOINT, End Site or '}' in " + where + ", found " + quoted(t.text));
      }
    }
    const Token t = in_.next();
    if (t.text == "ROOT")
      in_.fail(t, "a second ROOT " + quoted(in_.peek().text) + "; synopsis reads one skeleton per file");
    if (t.text == "}")
      in_.fail(t, "unbalanced '}': the hierarchy of ROOT " + quoted(skeleton_.names[0]) +
                      " is already closed; expected MOTION");
    if (t.text != "MOTION")
      in_.fail(t,
               "expected MOTION after the hierarchy, found " + (t.at_end() ? "the end of the file" : quoted(t.text)));
  }

  void parse_motion() {
    in_.expect("Frames:");
    const Token frames_token = in_.peek();
    const int frames = static_cast<int>(in_.expect_integer("a frame count", 1, INT_MAX));
    in_.expect("Frame");
    in_.expect("Time:");
    const Token time_token = in_.peek();
    const double frame_time = in_.expect_number("the frame time in seconds");
    if (frame_time <= 0)
      in_.fail(time_token, "expected a positive frame time in seconds, found " + quoted(time_token.text));

    const std::int64_t poses = static_cast<std::int64_t>(frames) * skeleton_.joint_count();
    if (poses > limit(Limit::kJointPoses))
      in_.fail(frames_token, std::to_string(frames) + " frames of " + std::to_string(skeleton_.joint_count()) +
                                 (skeleton_.joint_count() == 1 ? " joint are " : " joints are ") +
                                 std::to_string(poses) + " joint poses: " + over_limit(Limit::kJointPoses));
    // Each value takes at least one character and one separator, so the rest of the text bounds the
    // number of frames it can hold; checking first keeps a false count from allocating anything.
    const int channels = channel_count_;
    const auto remaining = static_cast<size_t>(text_end_ - in_.peek().text.data());
    const size_t max_frames = (remaining + 1) / (2 * static_cast<size_t>(channels));
    const std::string declared =
        "'Frames: " + std::string(frames_token.text) + "' (line " + std::to_string(frames_token.line) + ")";
    if (static_cast<size_t>(frames) > max_frames)
      in_.fail(frames_token, "Frames: " + std::to_string(frames) +
                                 " disagrees with the data: the rest of the file "
                                 "holds at most " +
                                 std::to_string(max_frames) + " frame lines of " + std::to_string(channels) +
                                 " values");

    const int joints = skeleton_.joint_count();
    motion_ = Motion(frames, joints, frame_time);
    std::vector<double> values(channels);
    for (int f = 0; f < frames; ++f) {
      Token t = in_.next();
      if (t.at_end())
        in_.fail(t, "expected " + std::to_string(frames) + " frame lines as " + declared + " declares, found " +
                        std::to_string(f));
      const long line = t.line;
      for (int c = 0; c < channels; ++c) {
        if (c > 0) t = in_.next();
        if (t.at_end() || t.line != line) fail_value_count(line, c);
        const auto value = parse_finite_double(t.text);
        if (!value) in_.fail(t, "expected a finite number for " + channel_label(c) + ", found " + quoted(t.text));
        values[c] = *value;
      }
      if (!in_.at_line_start()) {
        int found = channels;
        for (; !in_.at_line_start(); ++found) in_.next();
        fail_value_count(line, found);
      }
      store_frame(f, values);
    }
    // Exporters that write one line more than they declare exist (OptiTrack Arena); three.js and
    // Blender read what the header declares, and so does this, saying so.
    const Token extra = in_.next();
    if (extra.at_end()) return;
    long lines = 1;
    for (long line = extra.line; true;) {
      const Token t = in_.next();
      if (t.at_end()) break;
      if (t.line != line) ++lines, line = t.line;
    }
    warnings_.push_back(InputError::format(in_.file(), extra.line, 0,
                                           "ignored " + counted(lines, "line") + " after the frames that " + declared +
                                               " declares"));
  }

  // Names the line only: the problem is the line as a whole.
  [[noreturn]] void fail_value_count(long line, int found) const {
    in_.fail(Token{{}, line, 0}, "expected " + std::to_string(channel_count_) +
                                     " values on this frame line (one per channel), found " + std::to_string(found));
  }

  std::string channel_label(int value_index) const {
    for (int j = 0;; ++j) {
      const JointChannels& jc = channels_[j];
      if (value_index < jc.count)
        return "channel " + skeleton_.names[j] + " " + std::string(kChannelNames[jc.channels[value_index]]);
      value_index -= jc.count;
    }
  }

  void store_frame(int frame, const std::vector<double>& values) {
    constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
    int c = 0;
    for (int j = 0; j < skeleton_.joint_count(); ++j) {
      Eigen::Vector3d translation = skeleton_.offsets[j];
      Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
      const JointChannels& jc = channels_[j];
      for (int k = 0; k < jc.count; ++k, ++c) {
        const int axis = jc.channels[k] % 3;
        if (jc.channels[k] < 3) translation[axis] = scale_ * values[c];
        else
          rotation *= Eigen::Quaterniond(Eigen::AngleAxisd(values[c] * kRadiansPerDegree, Eigen::Vector3d::Unit(axis)));
      }
      motion_.translation(frame, j) = translation;
      motion_.rotation(frame, j) = rotation.normalized();
    }
  }

  TextScanner in_;
  const char* text_end_;
  double scale_;
  Skeleton skeleton_;
  std::vector<JointChannels> channels_;                    // per joint
  std::vector<long> joint_lines_;                          // per joint: where it was declared
  std::unordered_map<std::string_view, long> first_line_;  // joint name -> line, to refuse duplicates
  int channel_count_ = 0;                                  // values per frame line
  Motion motion_;
  std::vector<std::string> warnings_;
};

}  // namespace

BvhData parse_bvh(std::string_view text, const std::string& file, double scale) {
  if (!std::isfinite(scale) || scale <= 0)
    throw InputError(file, 0, 0, "scale " + std::to_string(scale) + " is not allowed; expected a positive number");
  return BvhParser(text, file, scale).parse();
}

BvhData read_bvh(const std::string& path, double scale) { return parse_bvh(read_text_file(path), path, scale); }

}  // namespace synopsis

// The AMC reader: asf_amc.h describes the format and the conversion.
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <vector>

#include "motion/acclaim.h"
#include "motion/asf_amc.h"
#include "util/error.h"
#include "util/limits.h"

namespace synopsis::acclaim {
namespace {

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
      throw InputError(in_.file(), 0, 0,
                       "too many frames: " + std::to_string(frames) + " frames of " + std::to_string(joints_.size()) +
                           " joints are " + std::to_string(poses) + " joint poses: " + over_limit(Limit::kJointPoses));
  }

  void expect_frame_number(const Token& t, long expected) {
    long value = 0;
    const char* end = t.text.data() + t.text.size();
    const auto result = std::from_chars(t.text.data(), end, value);
    if (t.at_end() || result.ec != std::errc() || result.ptr != end || value != expected)
      in_.fail(t, "expected frame number " + std::to_string(expected) + ", found " + quoted(t.text));
    if (!in_.at_line_start())
      in_.fail(in_.peek(), "expected only the frame number on its line, found " + quoted(in_.peek().text));
  }

  void read_bone_line(const Token& name, long frame, std::vector<double>* values, std::vector<long>* seen) {
    const auto it = index_.find(name.text);
    if (it == index_.end())
      in_.fail(name, "unknown bone " + quoted(name.text) + ": expected a bone of " + asf_file_ + " or a frame number");
    const int j = it->second;
    if ((*seen)[j] == frame)
      in_.fail(name, "bone " + quoted(name.text) + " appears twice in frame " + std::to_string(frame));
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

Motion parse_amc(std::string_view text, const std::string& file, const std::string& asf_file, const AsfSkeleton& asf,
                 double scale) {
  return AmcParser(text, file, asf_file, asf.channels, asf.angle_scale, scale).parse();
}

}  // namespace synopsis::acclaim

#include "rig/mannequin.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "motion/kinematics.h"
#include "rig/bones.h"
#include "rig/loft.h"
#include "util/error.h"

namespace synopsis {

namespace {

using Eigen::Vector3d;

const Vector3d kUp = Vector3d::UnitY();

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Vector3d horizontal(const Vector3d& v) { return v - v.dot(kUp) * kUp; }

// ---- Weights along one coordinate of a part

// Intervals of a coordinate, one joint each, cross-faded over +-blend around each boundary: the
// weights of a tube that bends at joints. Boundaries come in ascending order.
class ChainWeights {
 public:
  explicit ChainWeights(int first_joint) : joints_{first_joint} {}

  // From `at` on, `joint` moves the part; the cross-fade into it is `blend` either side at most.
  void then(double at, int joint, double blend) {
    if (joint == joints_.back()) return;
    if (!breaks_.empty() && at <= breaks_.back()) {  // an empty interval: its joint never shows
      joints_.back() = joint;
      if (joints_.size() >= 2 && joints_[joints_.size() - 2] == joint) {
        joints_.pop_back();
        breaks_.pop_back();
        blends_.pop_back();
      }
      return;
    }
    breaks_.push_back(at);
    blends_.push_back(blend);
    joints_.push_back(joint);
  }

  // Appends the (joint, weight) pairs at coordinate x to `out`.
  void at(double x, std::vector<std::pair<int, double>>* out) const {
    const size_t k = static_cast<size_t>(std::upper_bound(breaks_.begin(), breaks_.end(), x) - breaks_.begin());
    for (size_t i : {k - 1, k}) {  // the boundaries either side of x (k - 1 wraps when k == 0)
      if (i >= breaks_.size()) continue;
      const double b = blend(i);
      if (b > 0 && std::abs(x - breaks_[i]) < b) {
        const double s = smoothstep((x - breaks_[i] + b) / (2 * b));
        out->emplace_back(joints_[i], 1 - s);
        out->emplace_back(joints_[i + 1], s);
        return;
      }
    }
    out->emplace_back(joints_[k], 1.0);
  }

 private:
  // Zones of neighbouring boundaries never overlap: each takes at most a third of either interval.
  double blend(size_t i) const {
    double b = blends_[i];
    if (i > 0) b = std::min(b, (breaks_[i] - breaks_[i - 1]) / 3);
    if (i + 1 < breaks_.size()) b = std::min(b, (breaks_[i + 1] - breaks_[i]) / 3);
    return b;
  }

  std::vector<double> breaks_, blends_;
  std::vector<int> joints_;
};

// ---- The body plan: which bones are torso, neck, head and limbs

enum class LimbKind { kLeg, kArm, kOther };

struct Limb {
  LimbKind kind = LimbKind::kOther;
  std::vector<int> main;  // bones from the spine outwards, following the longest reach
  std::vector<int> side;  // the branch's other bones (a thumb)
  int girdle = 0;         // main[0, girdle): collar / hip bones; then upper, lower, extremity
  bool proper = false;    // has an upper and a lower bone
  int upper() const { return main[girdle]; }
  int lower() const { return main[girdle + 1]; }
  size_t extremity_begin() const { return static_cast<size_t>(girdle) + 2; }
  bool has_extremity() const { return proper && main.size() > extremity_begin(); }
};

struct BodyPlan {
  double height = 0;
  std::vector<int> chain;  // spine: root .. top, towards the highest point of the rest pose
  int top_branch = -1;     // index into chain of the highest joint with side branches, or -1
  int head_bone = -1;
  std::vector<Limb> limbs;
  Vector3d forward = Vector3d::UnitZ();
  Vector3d lateral = Vector3d::UnitX();
};

// An ellipsoid hanging from the top of the head (the end site is the crown), rigid with the last
// spine joint.
struct HeadShape {
  int joint = 0;
  Vector3d centre = Vector3d::Zero(), pole = Vector3d::Zero(), side = Vector3d::Zero(), front = Vector3d::Zero();
  double lowest() const {  // the chin's height
    return centre.y() - std::sqrt(pole.y() * pole.y() + side.y() * side.y() + front.y() * front.y());
  }
};

// The trunk as rings along the spine: heights ys, half-widths ws, half-depths ds, and how far in
// front of the spine's centre line each ring's middle sits; domes close both ends.
struct TorsoShape {
  std::vector<Vector3d> line;  // the spine's centre line, rising
  std::vector<double> ys, ws, ds, ahead;
  double bottom_dome = 0, top_dome = 0;
};

// The point of the spine's centre line at height y (its ends continued straight up and down).
Vector3d centre_at(const std::vector<Vector3d>& line, double y) {
  if (y <= line.front().y()) return {line.front().x(), y, line.front().z()};
  for (size_t i = 0; i + 1 < line.size(); ++i)
    if (y <= line[i + 1].y()) {
      const double t = (y - line[i].y()) / (line[i + 1].y() - line[i].y());
      const Vector3d p = line[i] + t * (line[i + 1] - line[i]);
      return {p.x(), y, p.z()};
    }
  return {line.back().x(), y, line.back().z()};
}

class Mannequin {
 public:
  Mannequin(const Skeleton& skeleton, const MannequinOptions& options)
      : s_(skeleton), options_(options), rest_(rest_pose(skeleton)), bones_(skeleton_bones(skeleton, rest_)) {}

  Rig build();

 private:
  // analysis
  void plan();
  Limb trace_limb(int first_joint) const;
  int bone_between(int joint, const Vector3d& end) const;
  double radius_scale() const { return options_.girth; }

  // weights
  int before(const Bone& b) const;
  ChainWeights bone_weights(const Bone& b, double blend_start, double blend_end) const;
  void extend_along(const std::vector<int>& path, double origin, ChainWeights* w, double blend) const;

  // geometry
  int sectors(double radius) const;
  double ring_spacing(double radius) const;
  void add(const Loft& loft, int sector_count,
           const std::function<void(const Vector3d&, double, std::vector<std::pair<int, double>>*)>& weigh);
  void add_capsule(const Vector3d& a, const Vector3d& b, double ra, double rb, const Vector3d& flat_axis,
                   double flatten, const ChainWeights& w, double coordinate_offset = 0.0,
                   double coordinate_scale = 1.0);
  void add_bone_capsule(int bone, double ra, double rb);
  void add_torso();
  void add_torso_loft(const TorsoShape& t);
  void add_spine_capsules();
  double shoulder_height() const;
  HeadShape head_shape() const;
  void add_neck_and_head();
  void add_limb(const Limb& limb);
  void add_hand(const Limb& limb, double wrist_radius);
  void add_foot(const Limb& limb, double ankle_radius);

  const Skeleton& s_;
  MannequinOptions options_;
  WorldPose rest_;
  std::vector<Bone> bones_;
  BodyPlan plan_;
  std::vector<bool> covered_;
  HeadShape head_;
  double spacing_ = 1;

  TriangleMesh mesh_;
  std::vector<VertexInfluences> influences_;
};

int Mannequin::bone_between(int joint, const Vector3d& end) const {
  const double close = kColocated * plan_.height;
  for (size_t b = 0; b < bones_.size(); ++b)
    if (bones_[b].joint == joint && (bones_[b].end - end).norm() <= close) return static_cast<int>(b);
  return -1;
}

// The branch from `first_joint` outwards: at every joint, the child (or end site) with the
// longest reach beyond it continues the main path.
Limb Mannequin::trace_limb(int first_joint) const {
  const int n = s_.joint_count();
  std::vector<double> reach(n, 0.0);
  for (const EndSite& e : s_.end_sites) reach[e.joint] = std::max(reach[e.joint], e.offset.norm());
  for (int j = n - 1; j > 0; --j)
    reach[s_.parents[j]] = std::max(reach[s_.parents[j]], s_.offsets[j].norm() + reach[j]);
  const std::vector<std::vector<int>> children = s_.children();

  Limb limb;
  int a = first_joint;
  while (a >= 0) {
    double best = -1;
    int next = -1;
    Vector3d end = rest_.positions[a];
    for (int c : children[a])
      if (s_.offsets[c].norm() + reach[c] > best)
        best = s_.offsets[c].norm() + reach[c], next = c, end = rest_.positions[c];
    for (size_t e = 0; e < s_.end_sites.size(); ++e)
      if (s_.end_sites[e].joint == a && s_.end_sites[e].offset.norm() > best)
        best = s_.end_sites[e].offset.norm(), next = -1, end = rest_.end_sites[e];
    if (best < 0) break;
    const int b = bone_between(a, end);
    if (b >= 0) limb.main.push_back(b);
    a = next;
  }
  std::vector<bool> inside(n, false);
  inside[first_joint] = true;
  for (int j = first_joint + 1; j < n; ++j) inside[j] = inside[s_.parents[j]];
  for (size_t b = 0; b < bones_.size(); ++b)
    if (inside[bones_[b].joint] &&
        std::find(limb.main.begin(), limb.main.end(), static_cast<int>(b)) == limb.main.end())
      limb.side.push_back(static_cast<int>(b));

  // The extremity (hand, foot) is the tail of the path within 26% of its length: a forearm or a
  // shin is always longer than that, toes and finger bones together never are.
  double total = 0;
  for (int b : limb.main) total += bones_[b].length();
  size_t tail = 0;
  double tail_length = 0;
  while (tail < limb.main.size() &&
         tail_length + bones_[limb.main[limb.main.size() - 1 - tail]].length() <= 0.26 * total)
    tail_length += bones_[limb.main[limb.main.size() - 1 - tail++]].length();
  const int body = static_cast<int>(limb.main.size() - tail);
  limb.proper = body >= 2;
  limb.girdle = limb.proper ? body - 2 : 0;
  return limb;
}

void Mannequin::plan() {
  const int n = s_.joint_count();
  const double extent = vertical_extent(rest_), size = skeleton_size(s_);
  // Height sizes everything; a skeleton lying flat in its rest pose falls back to its extent.
  plan_.height = extent > 0.25 * size ? extent : size;
  if (!(plan_.height > 0))
    throw InputError("skeleton: every joint sits at one point; there is nothing to size a mannequin on");

  // Spine: from the root towards the highest point (the top of the head in any upright rest pose).
  std::vector<double> top(n);
  for (int j = 0; j < n; ++j) top[j] = rest_.positions[j].y();
  for (size_t e = 0; e < s_.end_sites.size(); ++e)
    top[s_.end_sites[e].joint] = std::max(top[s_.end_sites[e].joint], rest_.end_sites[e].y());
  for (int j = n - 1; j > 0; --j) top[s_.parents[j]] = std::max(top[s_.parents[j]], top[j]);
  const std::vector<std::vector<int>> children = s_.children();
  for (int j = 0; j >= 0;) {
    plan_.chain.push_back(j);
    int next = -1;
    for (int c : children[j])
      if (next < 0 || top[c] > top[next]) next = c;
    j = next;
  }
  const int top_joint = plan_.chain.back();
  double head_y = -1e300;
  for (size_t b = 0; b < bones_.size(); ++b)
    if (bones_[b].joint == top_joint && bones_[b].end.y() > head_y)
      head_y = bones_[b].end.y(), plan_.head_bone = static_cast<int>(b);

  // Limbs: the side branches of the spine. Those leaving the lowest branching spine joint are
  // legs and those leaving the highest are arms; with one branching joint, a branch that drops
  // more than half its length is a leg.
  struct Branch {
    int chain_index, joint;
  };
  // A branch that forks into two long limbs (MakeHuman's Hips beside the spine, carrying both
  // legs) is two branches, one per fork; what they share before it gets the plain capsules.
  std::vector<double> reach(n, 0.0);
  for (const EndSite& e : s_.end_sites) reach[e.joint] = std::max(reach[e.joint], e.offset.norm());
  for (int j = n - 1; j > 0; --j)
    reach[s_.parents[j]] = std::max(reach[s_.parents[j]], s_.offsets[j].norm() + reach[j]);
  auto forks = [&](int joint) {
    for (int a = joint;;) {
      std::vector<int> long_children;
      for (int c : children[a])
        if (s_.offsets[c].norm() + reach[c] >= 0.25 * plan_.height) long_children.push_back(c);
      if (long_children.size() != 1) return long_children.size() >= 2 ? long_children : std::vector<int>{joint};
      a = long_children[0];
    }
  };
  std::vector<Branch> branches;
  for (size_t i = 0; i < plan_.chain.size(); ++i)
    for (int c : children[plan_.chain[i]])
      if (i + 1 >= plan_.chain.size() || c != plan_.chain[i + 1])
        for (int start : forks(c)) branches.push_back({static_cast<int>(i), start});
  int lowest = -1, highest = -1;
  for (const Branch& b : branches) {
    lowest = lowest < 0 ? b.chain_index : std::min(lowest, b.chain_index);
    highest = std::max(highest, b.chain_index);
  }
  plan_.top_branch = highest;
  for (const Branch& b : branches) {
    Limb limb = trace_limb(b.joint);
    if (limb.main.empty()) continue;
    if (limb.proper) {
      if (lowest != highest) {
        limb.kind = b.chain_index == lowest    ? LimbKind::kLeg
                    : b.chain_index == highest ? LimbKind::kArm
                                               : LimbKind::kOther;
      } else {
        const Bone& first = bones_[limb.main.front()];
        const Bone& last = bones_[limb.main.back()];
        double length = 0;
        for (int m : limb.main) length += bones_[m].length();
        limb.kind = first.start.y() - last.end.y() > 0.5 * length ? LimbKind::kLeg : LimbKind::kArm;
      }
    }
    plan_.limbs.push_back(limb);
  }

  // Facing: where the feet point; sideways: up x forward (the character's left in a BVH file).
  Vector3d forward = Vector3d::Zero();
  for (const Limb& limb : plan_.limbs)
    if (limb.kind == LimbKind::kLeg && limb.has_extremity()) {
      const Vector3d d = horizontal(bones_[limb.main.back()].end - bones_[limb.main[limb.extremity_begin()]].start);
      if (d.norm() > 0) forward += d.normalized();
    }
  if (forward.norm() > 1e-6) plan_.forward = forward.normalized();
  plan_.lateral = kUp.cross(plan_.forward).normalized();
}

// The joint whose frame carries the body just before a bone's start.
int Mannequin::before(const Bone& b) const {
  if (b.owner >= 0) return b.owner;
  return s_.parents[b.joint] >= 0 ? s_.parents[b.joint] : b.joint;
}

// Along a bone from its start (coordinate 0) to its end (its length): the joint before it, the
// owner's half, the bone's joint, and past the end the child it leads to.
ChainWeights Mannequin::bone_weights(const Bone& b, double blend_start, double blend_end) const {
  ChainWeights w(before(b));
  if (b.owner >= 0) w.then(0.5 * b.length(), b.joint, 0.25 * b.length());
  else w.then(0.0, b.joint, blend_start);
  if (b.child >= 0) w.then(b.length(), b.child, blend_end);
  return w;
}

// Appends a path of bones (each starting where the previous ends) to `w`, coordinates from `origin`.
void Mannequin::extend_along(const std::vector<int>& path, double origin, ChainWeights* w, double blend) const {
  double at = origin;
  for (int index : path) {
    const Bone& b = bones_[index];
    if (b.owner >= 0) {
      w->then(at, b.owner, blend);
      w->then(at + 0.5 * b.length(), b.joint, std::min(blend, 0.25 * b.length()));
    } else {
      w->then(at, b.joint, blend);
    }
    at += b.length();
  }
}

int Mannequin::sectors(double radius) const {
  return std::clamp(static_cast<int>(std::lround(2 * std::numbers::pi * radius / spacing_)), 10, 40);
}

double Mannequin::ring_spacing(double radius) const {
  return std::max(0.5 * spacing_, 2 * std::numbers::pi * radius / sectors(radius));
}

void Mannequin::add(const Loft& loft, int sector_count,
                    const std::function<void(const Vector3d&, double, std::vector<std::pair<int, double>>*)>& weigh) {
  std::vector<double> coordinates;
  const int first = mesh_.vertex_count();
  append_loft(loft, sector_count, &mesh_, &coordinates);
  std::vector<std::pair<int, double>> weights;
  for (int v = first; v < mesh_.vertex_count(); ++v) {
    weights.clear();
    weigh(mesh_.positions[v].cast<double>(), coordinates[v - first], &weights);
    // Merge a joint named twice (two cross-fades meeting on one joint).
    std::sort(weights.begin(), weights.end());
    std::vector<std::pair<int, double>> merged;
    for (const auto& [joint, weight] : weights) {
      if (weight <= 0) continue;
      if (!merged.empty() && merged.back().first == joint) merged.back().second += weight;
      else merged.emplace_back(joint, weight);
    }
    influences_.push_back(strongest_influences(merged));
  }
}

void Mannequin::add_capsule(const Vector3d& a, const Vector3d& b, double ra, double rb, const Vector3d& flat_axis,
                            double flatten, const ChainWeights& w, double coordinate_offset, double coordinate_scale) {
  const double r = std::max(ra, rb);
  add(capsule_loft(a, b, ra, rb, flat_axis, flatten, ring_spacing(r)), sectors(r),
      [&](const Vector3d&, double x, std::vector<std::pair<int, double>>* out) {
        w.at((x + coordinate_offset) * coordinate_scale, out);
      });
}

void Mannequin::add_bone_capsule(int index, double ra, double rb) {
  const Bone& b = bones_[index];
  covered_[index] = true;
  add_capsule(b.start, b.end, ra, rb, plan_.forward, 1.0, bone_weights(b, 0.8 * ra, 0.8 * rb));
}

// ---- Torso: one lofted trunk from below the hips to the shoulders

// Piecewise cubic through (x_i, y_i) with Catmull-Rom slopes, flat at the ends.
double through(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const size_t i = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  auto slope = [&](size_t k) {
    if (k == 0 || k + 1 == xs.size()) return 0.0;
    return (ys[k + 1] - ys[k - 1]) / (xs[k + 1] - xs[k - 1]);
  };
  const double h = xs[i + 1] - xs[i], t = (x - xs[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * ys[i] + (t3 - 2 * t2 + t) * h * slope(i) + (-2 * t3 + 3 * t2) * ys[i + 1] +
         (t3 - t2) * h * slope(i + 1);
}

void Mannequin::add_torso() {
  const double H = plan_.height;
  std::vector<const Limb*> legs, arms;
  for (const Limb& limb : plan_.limbs) {
    if (limb.kind == LimbKind::kLeg) legs.push_back(&limb);
    if (limb.kind == LimbKind::kArm) arms.push_back(&limb);
  }
  // The spine's centre line through the heights of the chain (rising joints only).
  std::vector<Vector3d> line;
  for (int j : plan_.chain)
    if (line.empty() || rest_.positions[j].y() > line.back().y() + kColocated * H) line.push_back(rest_.positions[j]);
  if (legs.empty() || arms.empty() || line.size() < 2) {
    add_spine_capsules();
    return;
  }
  auto centre = [&](double y) { return centre_at(line, y); };
  // Mean height of the limbs' roots (hip or shoulder joints), their mean distance sideways from
  // the spine and how far in front of it they sit.
  struct Roots {
    double height = 0, side = 0, ahead = 0;
  };
  auto roots = [&](const std::vector<const Limb*>& limbs) {
    Roots r;
    for (const Limb* limb : limbs) {
      const Vector3d& p = bones_[limb->upper()].start;
      r.height += p.y();
      r.side += std::abs((p - centre(p.y())).dot(plan_.lateral));
      r.ahead += (p - centre(p.y())).dot(plan_.forward);
    }
    const double n = static_cast<double>(limbs.size());
    return Roots{r.height / n, r.side / n, r.ahead / n};
  };
  const Roots hips = roots(legs), shoulders = roots(arms);
  const double hip_y = hips.height, shoulder_y = shoulders.height;
  if (shoulder_y < hip_y + 0.1 * H) {
    add_spine_capsules();
    return;
  }
  double thigh = 0;
  for (const Limb* leg : legs) {
    const double lm = bones_[leg->upper()].length() + bones_[leg->lower()].length();
    thigh += 0.1 * lm * radius_scale() / static_cast<double>(legs.size());
  }
  const double g = radius_scale();
  const double hip_w = std::max(hips.side + thigh, 0.09 * H * g);
  const double hip_d = 0.62 * hip_w;
  const double shoulder_w = std::max(shoulders.side, 0.08 * H * g);
  const double chest_w = std::max(0.9 * hip_w, 0.95 * shoulder_w);
  const double chest_d = 0.7 * chest_w;
  double deltoid = 0;  // the arms' root radius: the shoulder balls' size
  for (const Limb* arm : arms) {
    const double lm = bones_[arm->upper()].length() + bones_[arm->lower()].length();
    deltoid += 0.1 * lm * radius_scale() / static_cast<double>(arms.size());
  }
  const double span = shoulder_y - hip_y;
  // Heights and half-widths of a trunk: pelvis, hips, waist, chest, the shoulder joints, and the
  // top of the shoulders, which covers the upper half of the shoulder balls. The pelvis is
  // centred on the hip joints (in a CMU skeleton they sit 4 cm in front of the spine), the chest
  // on the shoulders.
  const double top = shoulder_y + 0.45 * deltoid;
  TorsoShape t;
  t.ys = {hip_y - 0.03 * H, hip_y, hip_y + 0.42 * span, hip_y + 0.76 * span, shoulder_y, top};
  t.ws = {0.85 * hip_w, hip_w, 0.76 * hip_w, chest_w, 0.86 * shoulder_w, 0.8 * shoulder_w};
  t.ds = {0.8 * hip_d, hip_d, 0.92 * hip_d, chest_d, 0.8 * chest_d, 0.7 * chest_d};
  t.ahead = {hips.ahead,      hips.ahead,      0.5 * (hips.ahead + shoulders.ahead),
             shoulders.ahead, shoulders.ahead, shoulders.ahead};
  // The top slopes up from the shoulders towards the neck, but stops short of the chin.
  t.bottom_dome = 0.03 * H;
  t.top_dome = std::clamp(0.9 * (head_.lowest() - top), 0.015 * H, 0.05 * H);
  t.line = std::move(line);
  add_torso_loft(t);
}

// The trunk's loft from its shape, weighted by height along the spine.
void Mannequin::add_torso_loft(const TorsoShape& t) {
  const double H = plan_.height;
  const std::vector<double>&ys = t.ys, &ws = t.ws, &ds = t.ds, &ahead = t.ahead;
  const double bottom_dome = t.bottom_dome, top_dome = t.top_dome;
  auto centre = [&](double y) { return centre_at(t.line, y); };
  const Vector3d side = plan_.lateral, front = kUp.cross(plan_.lateral);  // side x front = up
  auto middle = [&](double y, double at) -> Vector3d { return centre(at) + through(ys, ahead, y) * plan_.forward; };
  Loft loft;
  loft.squareness = 2.5;
  auto ring = [&](double y, double scale, double at) {
    loft.rings.push_back({middle(y, at), scale * through(ys, ws, y) * side, scale * through(ys, ds, y) * front, at});
  };
  const double arc = 0.5 * std::numbers::pi;
  const int bottom_steps = std::max(3, static_cast<int>(std::ceil(arc * bottom_dome / spacing_)));
  for (int i = bottom_steps - 1; i >= 1; --i) {
    const double a = arc * i / bottom_steps;
    ring(ys.front(), std::cos(a), ys.front() - bottom_dome * std::sin(a));
  }
  const int body_steps = std::max(4, static_cast<int>(std::ceil((ys.back() - ys.front()) / spacing_)));
  for (int i = 0; i <= body_steps; ++i) {
    const double y = ys.front() + (ys.back() - ys.front()) * i / body_steps;
    ring(y, 1.0, y);
  }
  const int top_steps = std::max(3, static_cast<int>(std::ceil(arc * top_dome / spacing_)));
  for (int i = 1; i < top_steps; ++i) {
    const double a = arc * i / top_steps;
    ring(ys.back(), std::cos(a), ys.back() + top_dome * std::sin(a));
  }
  loft.start_pole = middle(ys.front(), ys.front() - bottom_dome);
  loft.start_coordinate = ys.front() - bottom_dome;
  loft.end_pole = middle(ys.back(), ys.back() + top_dome);
  loft.end_coordinate = ys.back() + top_dome;

  // Weights by height along the spine bones up to the joint the arms leave from; above it, that
  // joint (the thorax) carries the chest.
  ChainWeights w(plan_.chain.front());
  const double blend = 0.05 * H;
  for (int i = 0; i <= plan_.top_branch && i + 1 < static_cast<int>(plan_.chain.size()); ++i) {
    const int b = bone_between(plan_.chain[i], rest_.positions[plan_.chain[i + 1]]);
    if (b < 0) continue;
    covered_[b] = true;
    extend_along({b}, bones_[b].start.y(), &w, blend);
  }
  w.then(rest_.positions[plan_.chain[plan_.top_branch]].y(), plan_.chain[plan_.top_branch], blend);
  add(loft, 64, [&](const Vector3d&, double y, std::vector<std::pair<int, double>>* out) { w.at(y, out); });
}

// Without legs and arms to measure a trunk by: a thick capsule on every spine bone below the head.
void Mannequin::add_spine_capsules() {
  const double r = 0.07 * plan_.height * radius_scale();
  for (size_t i = 0; i + 1 < plan_.chain.size(); ++i) {
    const int b = bone_between(plan_.chain[i], rest_.positions[plan_.chain[i + 1]]);
    if (b >= 0 && b != plan_.head_bone) add_bone_capsule(b, r, r);
  }
}

// ---- Neck and head

// The mean height of the arms' roots (the shoulder joints), or -infinity without arms.
double Mannequin::shoulder_height() const {
  double sum = 0;
  int count = 0;
  for (const Limb& limb : plan_.limbs)
    if (limb.kind == LimbKind::kArm) sum += bones_[limb.upper()].start.y(), ++count;
  return count > 0 ? sum / count : -std::numeric_limits<double>::infinity();
}

HeadShape Mannequin::head_shape() const {
  const double H = plan_.height;
  HeadShape head;
  head.joint = plan_.chain.back();
  Vector3d up = kUp, crown = rest_.positions[head.joint] + 0.12 * H * kUp;
  if (plan_.head_bone >= 0) {
    const Bone& b = bones_[plan_.head_bone];
    up = (b.end - b.start).normalized();
    crown = b.end;
  }
  // A head is 13% of a body's height, but the chin must clear the shoulders: CMU's ASF
  // skeletons put the crown only 19 cm above the shoulder joints.
  const double a = std::min(0.066 * H * radius_scale(), 0.42 * (crown.y() - shoulder_height()));
  const Vector3d side = (plan_.lateral - plan_.lateral.dot(up) * up).normalized();
  const Vector3d front = (plan_.forward - plan_.forward.dot(up) * up).normalized();
  head.centre = crown - a * up + 0.08 * a * front;
  head.pole = a * up;
  head.side = 0.74 * a * side;
  head.front = 0.86 * a * front;
  return head;
}

void Mannequin::add_neck_and_head() {
  const double neck = 0.036 * plan_.height * radius_scale();
  for (size_t i = static_cast<size_t>(std::max(plan_.top_branch + 1, 0)); i + 1 < plan_.chain.size(); ++i) {
    const int b = bone_between(plan_.chain[i], rest_.positions[plan_.chain[i + 1]]);
    if (b >= 0 && !covered_[b] && b != plan_.head_bone) add_bone_capsule(b, neck, neck);
  }
  // A spine that goes from the joint the arms leave straight to the head's joint has no neck bone
  // above the torso: the torso's bone is then all the neck there is, and the torso's top stops
  // short of the chin, so it gets the neck capsule too.
  if (plan_.top_branch >= 0 && static_cast<size_t>(plan_.top_branch) + 2 == plan_.chain.size()) {
    const int b = bone_between(plan_.chain[plan_.top_branch], rest_.positions[plan_.chain.back()]);
    if (b >= 0 && b != plan_.head_bone) add_bone_capsule(b, neck, neck);
  }
  if (plan_.head_bone >= 0) covered_[plan_.head_bone] = true;
  const double a = head_.pole.norm();
  auto rigid = [&](const Vector3d&, double, std::vector<std::pair<int, double>>* out) {
    out->emplace_back(head_.joint, 1.0);
  };
  add(ellipsoid_loft(head_.centre, head_.pole, head_.side, head_.front, ring_spacing(a)), sectors(a), rigid);
  // A nose: without it the figure looks the same from the front and from the back.
  const Vector3d up = head_.pole / a, side = head_.side.normalized(), front = head_.front.normalized();
  const Vector3d nose = head_.centre + 0.9 * head_.front - 0.1 * head_.pole;
  add(ellipsoid_loft(nose, 0.25 * a * up, 0.15 * a * side, 0.28 * a * front, ring_spacing(0.25 * a)), sectors(0.25 * a),
      rigid);
}

// ---- Limbs

void Mannequin::add_limb(const Limb& limb) {
  const double g = radius_scale();
  if (!limb.proper || limb.kind == LimbKind::kOther) {
    double total = 0;
    for (int b : limb.main) total += bones_[b].length();
    for (int b : limb.main) {
      const double r = std::min(0.25 * bones_[b].length() + 0.02 * total, 0.035 * plan_.height) * g;
      add_bone_capsule(b, r, r);
    }
    for (int b : limb.side) {
      const double r = std::min(0.3 * bones_[b].length(), 0.02 * plan_.height) * g;
      add_bone_capsule(b, r, r);
    }
    return;
  }
  const double lm = bones_[limb.upper()].length() + bones_[limb.lower()].length();
  const bool leg = limb.kind == LimbKind::kLeg;
  const double root = 0.1 * lm * g, middle = (leg ? 0.068 : 0.074) * lm * g, end = (leg ? 0.044 : 0.055) * lm * g;
  for (int i = 0; i < limb.girdle; ++i) add_bone_capsule(limb.main[i], 0.72 * root, 0.72 * root);
  add_bone_capsule(limb.upper(), root, middle);
  add_bone_capsule(limb.lower(), middle, end);
  if (!limb.has_extremity()) return;
  if (leg) add_foot(limb, end);
  else add_hand(limb, end);
}

// A mitten along the hand's bones, stretched to at least 3/4 of the forearm (a cgspeed hand is
// only its finger bones, 5 cm), and a thumb along the first side bone that points away from it.
void Mannequin::add_hand(const Limb& limb, double wrist) {
  const std::vector<int> path(limb.main.begin() + static_cast<std::ptrdiff_t>(limb.extremity_begin()), limb.main.end());
  const Vector3d w0 = bones_[path.front()].start, tip = bones_[path.back()].end;
  double actual = 0;
  for (int b : path) {
    actual += bones_[b].length();
    covered_[b] = true;
  }
  const Vector3d lower = bones_[limb.lower()].end - bones_[limb.lower()].start;
  const Vector3d h = (tip - w0).norm() > 1e-9 ? Vector3d((tip - w0).normalized()) : Vector3d(lower.normalized());
  const double length = std::max(actual, 0.75 * lower.norm());
  const double stretch = length / actual;
  int thumb = -1;
  for (int b : limb.side) {
    const Vector3d d = (bones_[b].end - bones_[b].start).normalized();
    if (thumb < 0 && d.cross(h).norm() > 0.35) thumb = b;
  }
  const Vector3d palm_normal = thumb >= 0 ? Vector3d(h.cross(bones_[thumb].end - bones_[thumb].start).normalized())
                                          : Vector3d((kUp - kUp.dot(h) * h).normalized());
  const double g = radius_scale();
  const double palm = std::max(0.29 * length * g, wrist);
  ChainWeights w(before(bones_[path.front()]));
  extend_along(path, 0.0, &w, 0.35 * palm / stretch);
  const double tip_radius = 0.72 * palm;
  add_capsule(w0 + 0.1 * length * h, w0 + (length - tip_radius * 0.4) * h, 0.85 * palm, tip_radius, palm_normal, 0.4, w,
              0.1 * length, 1.0 / stretch);
  for (int b : limb.side) {
    if (b == thumb) continue;
    const Vector3d d = (bones_[b].end - bones_[b].start).normalized();
    if (d.dot(h) > 0.9) covered_[b] = true;  // a finger inside the mitten
  }
  if (thumb < 0) return;
  const Bone& t = bones_[thumb];
  covered_[thumb] = true;
  const Vector3d along = t.start - w0;
  const Vector3d base = w0 + along.dot(h) * stretch * h + (along - along.dot(h) * h) + 0.15 * length * h;
  const Vector3d dir = (t.end - t.start).normalized();
  const double thumb_length = std::max(t.length(), 0.4 * length);
  const double r = 0.26 * palm;
  add_capsule(base, base + dir * thumb_length, r, 0.8 * r, palm_normal, 0.85, bone_weights(t, 0.5 * r, 0.5 * r), 0.0,
              t.length() / thumb_length);
}

// A shoe: a sole from heel to the ball of the foot, an instep from the ankle down to it, and the
// toes; all follow the foot's bones by their distance forward from the ankle.
void Mannequin::add_foot(const Limb& limb, double ankle) {
  const double H = plan_.height, g = radius_scale();
  const std::vector<int> path(limb.main.begin() + static_cast<std::ptrdiff_t>(limb.extremity_begin()), limb.main.end());
  const Vector3d q0 = bones_[path.front()].start;
  const Vector3d tip = bones_[path.back()].end;
  Vector3d f = horizontal(tip - q0);
  f = f.norm() > 1e-9 ? Vector3d(f.normalized()) : plan_.forward;
  double sole = q0.y();
  for (int b : path) {
    covered_[b] = true;
    sole = std::min(sole, bones_[b].end.y());
  }
  sole -= 0.016 * H;
  const double reach = std::max((tip - q0).dot(f), 1e-6);
  const double length = std::max(1.25 * reach, 0.15 * H);
  const double heel_back = 0.2 * length, front = std::max(reach, 0.8 * length);
  const double ball_r = 0.028 * H * g, heel_r = 0.62 * ball_r, toe_r = 0.72 * ball_r;
  const double flat = 0.55;
  const Vector3d ground(q0.x(), sole, q0.z());
  const double ball_x = std::clamp((bones_[path.front()].end - q0).dot(f), 0.3 * front, 0.85 * front);
  const Vector3d heel = ground - f * (heel_back - heel_r) + kUp * (flat * heel_r);
  const Vector3d ball = ground + f * ball_x + kUp * (flat * ball_r);
  const Vector3d toe = ground + f * (front - toe_r) + kUp * (flat * toe_r);

  ChainWeights w(bones_[path.front()].joint);
  extend_along(path, 0.0, &w, 0.3 * ball_r);
  auto by_reach = [&](const Vector3d& p, double, std::vector<std::pair<int, double>>* out) {
    w.at((p - q0).dot(f), out);
  };
  add(capsule_loft(heel, ball, heel_r, ball_r, kUp, flat, ring_spacing(ball_r)), sectors(ball_r), by_reach);
  add(capsule_loft(q0, ball, 0.85 * ankle, 0.8 * ball_r, kUp, 0.7, ring_spacing(ball_r)), sectors(ball_r), by_reach);
  add(capsule_loft(ball, toe, 0.95 * ball_r, toe_r, kUp, flat, ring_spacing(ball_r)), sectors(ball_r), by_reach);
  for (int b : limb.side)
    add_bone_capsule(b, std::min(0.3 * bones_[b].length(), 0.3 * ball_r),
                     std::min(0.3 * bones_[b].length(), 0.3 * ball_r));
}

Rig Mannequin::build() {
  plan();
  SYNOPSIS_CHECK(options_.detail > 0 && options_.girth > 0);
  spacing_ = plan_.height / (100.0 * options_.detail);
  covered_.assign(bones_.size(), false);
  head_ = head_shape();
  add_torso();
  add_neck_and_head();
  for (const Limb& limb : plan_.limbs) add_limb(limb);
  // Whatever no part took (a bone off the spine between branches, a prop): a plain capsule.
  for (size_t b = 0; b < bones_.size(); ++b)
    if (!covered_[b]) {
      const double r = std::min(0.25 * bones_[b].length(), 0.03 * plan_.height) * radius_scale();
      add_bone_capsule(static_cast<int>(b), r, r);
    }
  return make_rig(std::move(mesh_), std::move(influences_), rest_);
}

}  // namespace

Rig make_mannequin(const Skeleton& skeleton, const MannequinOptions& options) {
  SYNOPSIS_CHECK(skeleton.valid());
  return Mannequin(skeleton, options).build();
}

}  // namespace synopsis

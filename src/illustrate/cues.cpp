#include "illustrate/cues.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "util/error.h"

namespace synopsis {

namespace {

// Dark enough to read on the floor and on white, apart from the poses' reds and blues.
constexpr std::array<std::uint32_t, 6> kSegmentColours = {0x1b9e77, 0xd95f02, 0x7570b3, 0xe7298a, 0x66a61e, 0xa6761d};

// Seconds the drawn path is averaged over (a centred box): every step sways the root sideways,
// which drawn as it is reads as a wobble, not as where the figure went.
constexpr double kPathSmoothing = 0.3;

Eigen::Vector2d to_page(const Eigen::Vector2f& pixel, const PageRect& rect) {
  return {static_cast<double>(pixel.x()) + rect.x, static_cast<double>(pixel.y()) + rect.y};
}

double line_width(const PageRect& rect) { return std::max(1.5, rect.height / 220.0); }

// Consecutive points at least `spacing` apart, the last one kept: a path that stops (the clip
// ends standing still) would otherwise end in a pile of points and point its arrow anywhere.
std::vector<Eigen::Vector2d> thin(const std::vector<Eigen::Vector2d>& points, double spacing) {
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& p : points)
    if (kept.empty() || (p - kept.back()).norm() >= spacing) kept.push_back(p);
  if (kept.size() > 1 && !points.empty() && kept.back() != points.back()) kept.back() = points.back();
  return kept;
}

PageMark marker(const Eigen::Vector2d& at, double radius, const Eigen::Vector3f& colour, const std::string& label,
                const PageRect& clip) {
  PageMark m;
  m.kind = PageMark::Kind::kMarker;
  m.points = {at};
  m.radius = radius;
  m.colour = colour;
  m.label = label;
  m.clip = clip;
  return m;
}

}  // namespace

Eigen::Vector3f segment_colour(int segment) {
  const std::uint32_t c = kSegmentColours[static_cast<size_t>(segment) % kSegmentColours.size()];
  return Eigen::Vector3f(static_cast<float>((c >> 16) & 0xff), static_cast<float>((c >> 8) & 0xff),
                         static_cast<float>(c & 0xff)) /
         255.0f;
}

std::vector<Eigen::Vector3f> floor_path(const Clip& clip, int first, int last, float floor_height) {
  SYNOPSIS_CHECK(first >= 0 && first <= last && last < clip.motion.frame_count);
  const int half = std::max(0, static_cast<int>(std::lround(kPathSmoothing / 2.0 / clip.motion.frame_time)));
  std::vector<Eigen::Vector3f> path;
  for (int f = first; f <= last; ++f) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const int a = std::max(0, f - half), b = std::min(clip.motion.frame_count - 1, f + half);
    for (int g = a; g <= b; ++g) sum += clip.motion.translation(g, 0);
    Eigen::Vector3f p = (sum / (b - a + 1)).cast<float>();
    p.y() = floor_height;
    path.push_back(p);
  }
  return path;
}

float track_lead(const Camera& camera, std::span<const TriangleMesh> meshes) {
  Eigen::Vector3f ahead(camera.forward.x(), 0.0f, camera.forward.z());
  if (ahead.norm() < 1e-4f) return 0.0f;  // looking straight down: the path is beside the figures anyway
  ahead.normalize();
  float depth = 0.0f, low = std::numeric_limits<float>::infinity(), high = -low;
  for (const TriangleMesh& mesh : meshes) {
    float near = std::numeric_limits<float>::infinity(), far = -near;
    for (const Eigen::Vector3f& v : mesh.positions) {
      near = std::min(near, ahead.dot(v)), far = std::max(far, ahead.dot(v));
      low = std::min(low, v.y()), high = std::max(high, v.y());
    }
    if (far >= near) depth = std::max(depth, 0.5f * (far - near));
  }
  return high >= low ? depth + 0.05f * (high - low) : depth;
}

std::vector<PageMark> path_marks(const std::vector<Eigen::Vector3f>& path, float lead, const Camera& camera,
                                 const PageRect& rect, const PathStyle& style) {
  // Towards the eye across the floor, by `lead` of depth. Perspective: along the floor line whose
  // points share the point's image column, so a dot stays under its figure (moving along the
  // point's azimuth instead pulls every dot towards the picture's centre when the view looks down).
  const Eigen::Vector3f ahead = Eigen::Vector3f(camera.forward.x(), 0.0f, camera.forward.z()).normalized();
  const auto towards = [&](const Eigen::Vector3f& p) -> Eigen::Vector3f {
    if (!ahead.allFinite()) return Eigen::Vector3f::Zero();
    if (camera.projection == Camera::Projection::kOrthographic) return -ahead * lead;
    Eigen::Vector3f along = (p - camera.eye).cross(camera.up).cross(Eigen::Vector3f::UnitY());
    if (along.norm() < 1e-6f) return Eigen::Vector3f::Zero();
    along.normalize();
    const float closer = -along.dot(ahead);
    if (std::abs(closer) < 1e-3f) return Eigen::Vector3f::Zero();
    return along * (lead / closer);
  };
  const auto seen = [&](const Eigen::Vector3f& p, Eigen::Vector2d* out) {
    const ImagePoint q = project(camera, p + towards(p), rect.width, rect.height);
    if (q.depth <= 0.0f) return false;
    *out = to_page(q.pixel, rect);
    return true;
  };
  const double width = line_width(rect);
  std::vector<PageMark> marks;
  std::vector<Eigen::Vector2d> line;
  Eigen::Vector2d q;
  for (const Eigen::Vector3f& p : path)
    if (seen(p, &q)) line.push_back(q);
  if (!style.line && style.dots.size() >= 2) {  // a straight arrow from the first pose to the last
    line.clear();
    for (const Eigen::Vector3f* p : {&style.dots.front(), &style.dots.back()})
      if (seen(*p, &q)) line.push_back(q);
  }
  line = thin(line, 2.0 * width);
  const std::optional<Eigen::Vector2d> end = line.empty() ? std::nullopt : std::optional(line.back());
  // With dots, the arrowhead goes past the last one instead of covering it.
  if (style.line && style.arrow && !style.dots.empty() && line.size() >= 2) {
    const Eigen::Vector2d along = (line.back() - line[line.size() - 2]).normalized();
    if (along.allFinite()) line.push_back(line.back() + along * (4.0 * width + 6.0 + 2.2 * width));
  }
  if (line.size() >= 2 && (style.line || style.arrow)) {
    PageMark m;
    m.kind = style.arrow ? PageMark::Kind::kArrow : PageMark::Kind::kLine;
    m.points = line;
    m.width = width;
    m.colour = style.colour;
    m.opacity = 0.85;
    m.clip = rect;
    marks.push_back(m);
  }
  for (const Eigen::Vector3f& dot : style.dots)
    if (style.line && seen(dot, &q)) marks.push_back(marker(q, 2.2 * width, style.colour, "", rect));
  const double radius = std::max(5.0, rect.height / 36.0);
  if (!style.start_label.empty() && !line.empty())
    marks.push_back(marker(line.front(), radius, style.colour, style.start_label, rect));
  if (!style.end_label.empty() && end) marks.push_back(marker(*end, radius, style.end_colour, style.end_label, rect));
  return marks;
}

std::vector<PageMark> overview_marks(const std::vector<Eigen::Vector3f>& path,
                                     const std::vector<size_t>& segment_starts, const PageRect& rect, float min_span) {
  SYNOPSIS_CHECK(!path.empty() && !segment_starts.empty() && segment_starts.front() == 0);
  // Seen from above: x to the right, z down the page (a right-handed view from +y, not a mirror),
  // then turned so the principal axis is horizontal and the first segment runs to the right.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3f& p : path) mean += Eigen::Vector2d(p.x(), p.z());
  mean /= static_cast<double>(path.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3f& p : path) {
    const Eigen::Vector2d d = Eigen::Vector2d(p.x(), p.z()) - mean;
    scatter += d * d.transpose();
  }
  Eigen::Vector2d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1);
  if (!axis.allFinite() || axis.norm() < 0.5) axis = Eigen::Vector2d::UnitX();
  const size_t first_end = segment_starts.size() > 1 ? segment_starts[1] : path.size() - 1;
  const Eigen::Vector3f first_move = path[first_end] - path.front();
  if (axis.dot(Eigen::Vector2d(first_move.x(), first_move.z())) < 0.0) axis = -axis;
  const Eigen::Vector2d across(-axis.y(), axis.x());  // the axis turned a quarter, as +x is to +z
  const auto flat = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector2d d(p.x(), p.z());
    return Eigen::Vector2d(d.dot(axis), d.dot(across));
  };
  Eigen::Vector2d low = flat(path.front()), high = low;
  for (const Eigen::Vector3f& p : path) {
    low = low.cwiseMin(flat(p));
    high = high.cwiseMax(flat(p));
  }
  const double radius = std::max(5.0, rect.height / 30.0), margin = 2.0 * radius;
  const Eigen::Vector2d room(std::max(1.0, rect.width - 2.0 * margin), std::max(1.0, rect.height - 2.0 * margin));
  const Eigen::Vector2d grow = ((Eigen::Vector2d::Constant(min_span) - (high - low)).cwiseMax(0.0)) / 2.0;
  low -= grow;
  high += grow;
  const Eigen::Vector2d span = (high - low).cwiseMax(1e-6);
  const double scale = std::min(room.x() / span.x(), room.y() / span.y());
  const Eigen::Vector2d offset =
      Eigen::Vector2d(rect.x, rect.y) + Eigen::Vector2d::Constant(margin) + 0.5 * (room - scale * span);
  const auto at = [&](const Eigen::Vector3f& p) { return Eigen::Vector2d(offset + scale * (flat(p) - low)); };
  const double width = std::max(2.0, rect.height / 110.0);
  std::vector<PageMark> marks, labels;
  for (size_t s = 0; s < segment_starts.size(); ++s) {
    const size_t begin = segment_starts[s];
    const size_t end =
        s + 1 < segment_starts.size() ? segment_starts[s + 1] : path.size() - 1;  // shares its last point
    std::vector<Eigen::Vector2d> line;
    for (size_t i = begin; i <= end; ++i) line.push_back(at(path[i]));
    line = thin(line, 1.5 * width);
    const Eigen::Vector3f colour = segment_colour(static_cast<int>(s));
    if (line.size() >= 2) {
      PageMark m;
      m.kind = s + 1 == segment_starts.size() ? PageMark::Kind::kArrow : PageMark::Kind::kLine;
      m.points = line;
      m.width = width;
      m.colour = colour;
      m.clip = rect;
      marks.push_back(m);
    }
    // A path that comes back to where a part began would put two numbers on one spot: the later
    // one steps aside (up the page, then down) until it is clear of those before it.
    Eigen::Vector2d place = at(path[begin]);
    const auto clear = [&](const Eigen::Vector2d& q) {
      return std::all_of(labels.begin(), labels.end(),
                         [&](const PageMark& l) { return (l.points.front() - q).norm() >= 2.2 * radius; });
    };
    for (int step = 1; step <= 6 && !clear(place); ++step) {
      const Eigen::Vector2d up = at(path[begin]) - Eigen::Vector2d(0.0, 2.2 * radius * ((step + 1) / 2));
      const Eigen::Vector2d down = at(path[begin]) + Eigen::Vector2d(0.0, 2.2 * radius * ((step + 1) / 2));
      place = step % 2 == 1 ? up : down;
    }
    labels.push_back(marker(place, radius, colour, std::to_string(s + 1), rect));
  }
  marks.insert(marks.end(), labels.begin(), labels.end());  // numbers over every line
  return marks;
}

}  // namespace synopsis

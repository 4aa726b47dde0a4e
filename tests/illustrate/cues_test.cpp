// The top-down map of the segments style (cues.h overview_marks): turned so it reads the way the
// views do, never mirrored.
#include "illustrate/cues.h"

#include <gtest/gtest.h>

namespace synopsis {
namespace {

std::vector<Eigen::Vector3f> line_from(const Eigen::Vector3f& a, const Eigen::Vector3f& b, int n = 21) {
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (static_cast<float>(i) / static_cast<float>(n - 1)));
  return out;
}

const PageMark& first_line(const std::vector<PageMark>& marks) {
  for (const PageMark& m : marks)
    if (m.kind != PageMark::Kind::kMarker) return m;
  return marks.front();
}

TEST(OverviewMap, APathTowardsMinusZRunsLeftToRightAcrossTheWidth) {
  const PageRect rect{0, 0, 400, 200};
  const std::vector<PageMark> marks = overview_marks(line_from({0, 0, 0}, {0, 0, -10}), {0}, rect, 1.0f);
  const PageMark& m = first_line(marks);
  ASSERT_GE(m.points.size(), 2u);
  const Eigen::Vector2d d = m.points.back() - m.points.front();
  EXPECT_GT(d.x(), 0.8 * rect.width) << "heads right and fills the width";
  EXPECT_LT(std::abs(d.y()), 1.0) << "horizontal";
}

TEST(OverviewMap, ATurnKeepsItsHandedness) {
  // Along +x, then a left turn seen from above (+x to -z is counter-clockwise from +y).
  std::vector<Eigen::Vector3f> path = line_from({0, 0, 0}, {10, 0, 0});
  const std::vector<Eigen::Vector3f> turn = line_from({10, 0, 0}, {10, 0, -3});
  path.insert(path.end(), turn.begin() + 1, turn.end());
  const std::vector<PageMark> marks = overview_marks(path, {0, 21}, PageRect{0, 0, 400, 200}, 1.0f);
  std::vector<Eigen::Vector2d> points;
  for (const PageMark& m : marks)
    if (m.kind != PageMark::Kind::kMarker) points.insert(points.end(), m.points.begin(), m.points.end());
  ASSERT_GE(points.size(), 3u);
  const Eigen::Vector2d a = points.front(), b = points[points.size() / 2], c = points.back();
  EXPECT_GT(b.x(), a.x()) << "the first segment heads right";
  // Seen from above with x right and z down the page, a left turn goes up the page.
  EXPECT_LT(c.y(), b.y());
}

}  // namespace
}  // namespace synopsis

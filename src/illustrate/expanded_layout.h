// expanded_layout.h — the spatially expanded layout (paper section 6.2): when the key poses of a
// strobe hide each other, move them apart while keeping the structure of the action. A pure 2-D
// algorithm on the poses' areas of interest; it renders nothing and says nothing about pixels
// beyond where each pose should be shifted to.
//
// Area of interest (ellipse_of). The ellipse of a pose's silhouette pixels (overlap.h's instance
// mask): centre = the mean of the pixel centres (x + 1/2, y + 1/2); semi-axes = 2 sqrt(eigenvalues)
// of the covariance, each pixel counted as a uniform unit square (the covariance of the centres
// plus 1/12 on the diagonal). That is both "2 standard deviations" and the filled ellipse with the
// silhouette's second moments (a uniform ellipse with semi-axis a has variance a^2 / 4 along it):
// a filled ellipse gives itself back, a filled W x H rectangle gives semi-axes W / sqrt 3 and
// H / sqrt 3 (it sticks out past the sides and leaves the corners out). Pixel coordinates: x to
// the right, y down the rows; `angle` is the direction of the major axis from +x towards +y, in
// (-pi/2, pi/2]; 0 for a round silhouette. axes = (semi-major, semi-minor), never below
// 1 / sqrt 3 (a single pixel). No pixels: nullopt.
//
// Layout. Poses i = 0..n-1 in time order, ellipse centres c_i, candidate offsets o_i, placed
// centres p_i = c_i + o_i. For a pair (i, j) with D = p_j - p_i and u = D / |D| (u = +x when the
// centres coincide), the radius of ellipse i along u is r_i(u) = 1 / sqrt(u^T A_i u), A_i the
// ellipse's quadratic form, and
//   R_ij = r_i(u) + r_j(u)      the centre distance at which the two touch along the centre line
//   s_ij = |D| / R_ij           normalised distance: 0 on top of each other, 1 touching, > 1 apart
//   g_ij = |D| - R_ij           the gap between the boundaries along the centre line, in pixels
// (exact for circles; for ellipses it measures along the centre line only).
//
// Energy (layout_energy), the paper's three terms and an anchor; weights are options:
//   (i)   orientation  w_o sum_i (1 - cos angle(d_i, D_i)) over consecutive pairs, d_i = c_{i+1} - c_i
//                      (original), D_i = p_{i+1} - p_i (placed). A pair that did not move apart
//                      (|d_i| <= 1e-9 px) has no direction to keep and adds 0; placed centres that
//                      coincide count as cos = 0.
//   (ii)  repulsion    w_r sum_{|i-j| >= 2} exp(-(s_ij / range)^2): non-consecutive poses that come
//                      close push apart; past a few `repulsion_range`s it is nothing (s = 3 range:
//                      1.2e-4).
//   (iii) distance     w_d sum_i (excess_i / R_i)^2 over consecutive pairs, excess = how far the gap
//                      g_i lies outside [gap, gap + gap_slack]: consecutive poses are pulled to the
//                      proximity range, from either side.
//         occlusion    w_c sum_i max(0, 1 - s_i)^2 over consecutive pairs: those that overlap are
//                      pushed apart on top of (iii); 1 when they sit on the same spot.
//   anchor             w_a sum_i |o_i|^2 / a_i^2 (a_i the semi-major axis). Every other term sees
//                      only relative positions, so without it the whole layout could drift for
//                      nothing; a small weight picks, of the equally good layouts, the one nearest
//                      the original.
// All terms are dimensionless (distances over ellipse sizes), so the weights and temperatures do
// not depend on the picture's resolution; only `gap` and `gap_slack` are in pixels.
//
// Time order. The principal direction e of the original layout (layout_direction: the major axis
// of the covariance of the c_i, pointing from the first pose to the last; +x when the centres do
// not spread out) reads the layout: after annealing e . p_i never decreases with i. Enforced
// exactly, by rejecting moves that would break it. The original layout need not be in order (a
// jump goes up and comes down), so annealing starts from the order-repaired layout: each pose
// moved along e just far enough not to be behind the one before it (t_i := max(t_i, t_{i-1})).
//
// Canvas (optional, [x0, y0, x1, y1] in pixels). A pose's extent is its ellipse's bounding box;
// a move is rejected if it makes that box stick further out of the canvas (sum over the four
// sides of the excess) than it did before. Poses inside stay inside; a pose that starts outside
// can only come in.
//
// Annealing (expand_layout). std::mt19937_64(seed); uniform numbers are taken from the raw engine
// output ((x >> 11) 2^-53), not std:: distributions, so the moves drawn do not depend on the
// standard library: same ellipses, options and seed, same offsets, bit for bit. Each iteration k = 0..iterations-1:
//   T_k  = start_temperature (end_temperature / start_temperature)^(k / (iterations - 1))
//   move: a uniform pose m and a uniform offset change in the square of half-side
//         step a_m sqrt(T_k / start_temperature) (moves get finer as it cools);
//   reject it if it breaks the time order or the canvas rule; else accept it with the Metropolis
//   rule, probability min(1, exp(-dE / T_k)).
// The energy change of a move only involves the moved pose, so an iteration costs O(n). The
// lowest-energy layout met is returned: its energy is at most that of the start, which is the
// original layout's (energy_before) whenever that is already in time order.
//
// Overlap measure (ellipse_overlap): sum over all pairs i < j of the fraction of the smaller
// ellipse (by area) that lies inside the other, measured on a fixed grid: the 16 x 16 lattice of
// cell centres over [-1, 1]^2, the 208 inside the unit disc, mapped onto the smaller ellipse. 0
// when no two ellipses overlap, 1 for a pair of identical ellipses at one place, n (n - 1) / 2 for
// n of them. O(208 n^2).
//
// Errors (InputError): no ellipses; a centre, axis or angle that is not finite, or an axis <= 0;
// offsets not one per ellipse or not finite. The options are synopsis's own (no file or flag sets
// them), so a bad one fails SYNOPSIS_CHECK: a weight, gap or gap_slack not finite and >= 0;
// repulsion_range or step not finite and > 0; iterations < 1; temperatures not finite and > 0,
// or end_temperature > start_temperature; a canvas not finite with x1 > x0 and y1 > y0.
//
// Cost: O(iterations n); 7 poses at the default 20,000 iterations take about 8 ms of one core.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace synopsis {

struct PoseEllipse {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // pixels
  Eigen::Vector2d axes = Eigen::Vector2d::Ones();    // semi-major, semi-minor, pixels
  double angle = 0.0;                                // radians, major axis from +x towards +y
};

struct LayoutOptions {
  double orientation_weight = 1.0;  // w_o
  double repulsion_weight = 1.0;    // w_r
  double repulsion_range = 1.0;     // in normalised distance s
  double distance_weight = 1.0;     // w_d
  double occlusion_weight = 4.0;    // w_c
  double anchor_weight = 0.01;      // w_a
  double gap = 0.0;                 // pixels: the proximity range of consecutive poses starts here
  double gap_slack = 0.0;           // pixels: and is this wide
  int iterations = 20000;
  double start_temperature = 1.0;
  double end_temperature = 1e-3;
  double step = 1.0;  // move half-side at the start temperature, in semi-major axes of the pose
  std::uint64_t seed = 1;
  std::optional<std::array<double, 4>> canvas;  // [x0, y0, x1, y1] pixels
  // Moves along x only, and time order read left to right along +x instead of along the principal
  // direction: for a picture whose x is horizontal in the world (and whose camera already puts
  // the start on the left), the poses stay on their floor and time reads the way text does.
  bool horizontal_only = false;
};

struct LayoutEnergy {  // weighted terms
  double orientation = 0.0, repulsion = 0.0, distance = 0.0, occlusion = 0.0, anchor = 0.0;
  double total = 0.0;
};

struct LayoutResult {
  std::vector<Eigen::Vector2d> offsets;  // one per ellipse: place pose i at c_i + offsets[i]
  double energy_before = 0.0;            // the original layout (all offsets 0)
  double energy_after = 0.0;
  double overlap_before = 0.0;  // ellipse_overlap
  double overlap_after = 0.0;
};

// The area of interest of `instance`'s silhouette in an instance mask (overlap.h's layout:
// masks.size() == width x height, 0 <= instance < 64).
std::optional<PoseEllipse> ellipse_of(std::span<const std::uint64_t> masks, int width, int height, int instance);

LayoutResult expand_layout(const std::vector<PoseEllipse>& ellipses_in_time_order, const LayoutOptions& options);

LayoutEnergy layout_energy(const std::vector<PoseEllipse>& ellipses_in_time_order,
                           const std::vector<Eigen::Vector2d>& offsets, const LayoutOptions& options);

double ellipse_overlap(const std::vector<PoseEllipse>& ellipses, const std::vector<Eigen::Vector2d>& offsets);

// The reading direction e (unit) of the original layout.
Eigen::Vector2d layout_direction(const std::vector<PoseEllipse>& ellipses_in_time_order);

}  // namespace synopsis

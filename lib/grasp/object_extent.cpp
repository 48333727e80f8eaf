#include "grasp/object_extent.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "io/math_constants.hpp"

namespace ccvfh::grasp {
namespace {

constexpr double kBin = 0.01;          // height bins of the radius profile (m)
constexpr double kEdgeBand = 0.01;     // side points exclude this much at the table and at the top (cap, contact)
constexpr std::size_t kMinPoints = 30;

struct Side {                          // side points in plane coordinates
  std::vector<Eigen::Vector2d> q;
  std::vector<int> bin;
  // The points of each bin, in their order in q: bin b's are grouped[start[b] .. start[b + 1]).
  // Copies, not indices into q: the costs of a search read them hundreds of times, in sequence.
  std::vector<Eigen::Vector2d> grouped;
  std::vector<std::size_t> start;
  void groupByBin(int bins) {
    start.assign(static_cast<std::size_t>(bins) + 1, 0);
    for (int b : bin) ++start[static_cast<std::size_t>(b) + 1];
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    grouped.resize(q.size());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < q.size(); ++i) grouped[next[static_cast<std::size_t>(bin[i])]++] = q[i];
  }
};

constexpr double kTruncate = 0.01;  // m: residuals are capped here, so that a handle or a stray point weighs little

// What revolutionCost reuses between calls: the distances of the points in bin order, their
// buckets and one bin's counts of them, a lower bound of the residuals of bins b.. on, and one
// bin's distances as the median's selection leaves them.
struct CostBuffers {
  std::vector<double> dist, rest, select;
  std::vector<int> bucket, count;
};

constexpr int kBuckets = 16;  // per kTruncate: the bound's buckets of distance

// A lower bound of the truncated residuals of the distances d[b0 .. b1) from their median, without
// finding it: their buckets of kTruncate / kBuckets grow with the distance (truncation is floor for
// distances), so the median's bucket is where the counts pass half of them, and a distance k
// buckets from it is more than k - 1 buckets from the median.
double residualBound(CostBuffers& buf, std::size_t b0, std::size_t b1) {
  constexpr double per_metre = kBuckets / kTruncate, width = kTruncate / kBuckets;
  int lo = 0, hi = 0;
  buf.bucket.resize(b1 - b0);
  for (std::size_t i = b0; i < b1; ++i) {
    const int k = static_cast<int>(buf.dist[i] * per_metre);
    buf.bucket[i - b0] = k;
    lo = i == b0 ? k : std::min(lo, k), hi = i == b0 ? k : std::max(hi, k);
  }
  if (hi - lo > (1 << 16)) return 0;  // a cloud metres wide: not worth the counts
  buf.count.assign(static_cast<std::size_t>(hi - lo) + 1, 0);
  for (int k : buf.bucket) ++buf.count[static_cast<std::size_t>(k - lo)];
  const std::size_t half = (b1 - b0) / 2;
  std::size_t below = 0, median = 0;
  while (below + static_cast<std::size_t>(buf.count[median]) <= half) below += static_cast<std::size_t>(buf.count[median++]);
  // Those k = 2 .. kBuckets buckets away weigh (k - 1) buckets, less than kTruncate; the rest
  // kTruncate each.
  std::size_t near = 0;
  double bound = 0;
  const std::size_t first = median > kBuckets ? median - kBuckets : 0;
  const std::size_t last = std::min(buf.count.size() - 1, median + kBuckets);
  for (std::size_t k = first; k <= last; ++k) {
    const std::size_t away = k > median ? k - median : median - k;
    near += static_cast<std::size_t>(buf.count[k]);
    if (away > 1) bound += buf.count[k] * (static_cast<double>(away - 1) * width);
  }
  return bound + static_cast<double>(b1 - b0 - near) * kTruncate;
}

// out[i] = |p[i] - c| for i in [b0, b1): the distances were the search's hottest loop (a
// scalar square root per point, perf annotate on a table_1 frame), so where SSE2 is there two
// are taken at once, each still the correctly rounded root of dx^2 + dy^2 as Eigen's norm()
// gives it: the same doubles.
void distancesFrom(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& c, std::size_t b0, std::size_t b1,
                   std::vector<double>& out) {
  std::size_t i = b0;
#if defined(__SSE2__)
  const __m128d cc = _mm_set_pd(c.y(), c.x());
  for (; i + 2 <= b1; i += 2) {
    const __m128d d0 = _mm_sub_pd(_mm_loadu_pd(p[i].data()), cc), d1 = _mm_sub_pd(_mm_loadu_pd(p[i + 1].data()), cc);
    const __m128d s0 = _mm_mul_pd(d0, d0), s1 = _mm_mul_pd(d1, d1);
    const __m128d sum = _mm_add_pd(_mm_unpacklo_pd(s0, s1), _mm_unpackhi_pd(s0, s1));
    _mm_storeu_pd(out.data() + i, _mm_sqrt_pd(sum));
  }
#endif
  for (; i < b1; ++i) out[i] = (p[i] - c).norm();
}

// Per-bin radius (median distance from c) and the mean truncated residual of the side points.
// A search only needs to know that a centre is worse than its best so far: the sum only grows, so
// it stops once it exceeds `give_up` (the mean), and the result is then some value > give_up.
// Each bin's residuals are summed in the order its median's selection leaves its distances.
double revolutionCost(const Side& s, int bins, const Eigen::Vector2d& c, CostBuffers& buf,
                      std::vector<double>* radii = nullptr, double give_up = 1e300) {
  double cost = 0;
  const double n = static_cast<double>(s.q.size());
  if (radii) radii->assign(static_cast<std::size_t>(bins), -1);
  buf.dist.resize(s.grouped.size());
  auto distances = [&](std::size_t b0, std::size_t b1) { distancesFrom(s.grouped, c, b0, b1, buf.dist); };
  // Most centres of a search give up, and the medians' selection was most of their time (perf
  // samples on a table_1 frame): the bound lets them give up before it, most of them before the
  // distances of all bins. The sum of the exact bins so far and of the bound of the rest is at
  // most the cost's; the factor 1 - 1e-9 is far more than the rounding of sums of fewer than 10^6
  // terms (some 10^-10) and of the buckets, so a centre given up on by the bound is one the exact
  // sum gives up on or ends above give_up.
  const bool bounded = give_up < 1e300;
  if (bounded) {
    buf.rest.assign(static_cast<std::size_t>(bins) + 1, 0);
    double bound = 0;
    for (int b = 0; b < bins; ++b) {
      const std::size_t b0 = s.start[static_cast<std::size_t>(b)], b1 = s.start[static_cast<std::size_t>(b) + 1];
      distances(b0, b1);
      buf.rest[static_cast<std::size_t>(b)] = b0 < b1 ? residualBound(buf, b0, b1) : 0;
      bound += buf.rest[static_cast<std::size_t>(b)];
      if (bound * (1 - 1e-9) > give_up * n) return std::nextafter(give_up, HUGE_VAL);
    }
    for (int b = bins - 1; b >= 0; --b) buf.rest[static_cast<std::size_t>(b)] += buf.rest[static_cast<std::size_t>(b) + 1];
  } else {
    distances(0, s.grouped.size());
  }
  for (int b = 0; b < bins; ++b) {
    const std::size_t b0 = s.start[static_cast<std::size_t>(b)], b1 = s.start[static_cast<std::size_t>(b) + 1];
    if (b0 == b1) continue;
    if (bounded && (cost + buf.rest[static_cast<std::size_t>(b)]) * (1 - 1e-9) > give_up * n)
      return std::nextafter(give_up, HUGE_VAL);
    std::vector<double>& d = buf.select;
    d.assign(buf.dist.begin() + static_cast<long>(b0), buf.dist.begin() + static_cast<long>(b1));
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    const double r = d[d.size() / 2];
    if (radii) (*radii)[static_cast<std::size_t>(b)] = r;
    for (double x : d) cost += std::min(std::abs(x - r), kTruncate);
    if (cost / n > give_up) return cost / n;
  }
  return cost / n;
}

// The axis by exhaustive search, coarse then fine, around the visible centroid (the origin of
// `s`): the visible half of a body leaves a least-squares circle fit free to slide to a wide,
// flat circle, and a handle pulls it; the truncated cost over a grid has neither problem.
// Every k-th point of s, k = n / about (so about to 2 x about of them): s itself when k is 1,
// otherwise the thinned copy, kept in `storage`.
const Side& everyKth(const Side& s, int bins, std::size_t about, Side& storage) {
  const std::size_t stride = s.q.size() / about;
  if (stride <= 1) return s;
  storage.q.reserve(s.q.size() / stride + 1);
  storage.bin.reserve(s.q.size() / stride + 1);
  for (std::size_t i = 0; i < s.q.size(); i += stride) storage.q.push_back(s.q[i]), storage.bin.push_back(s.bin[i]);
  storage.groupByBin(bins);
  return storage;
}

// The lowest cost over a (2 n + 1)^2 grid of `step` around `centre`, ties to the first cell in row
// order. The cells are visited from the middle out: the axis is near the visible centroid, so the
// best cost comes early and most of the far cells give up after a few bins.
Eigen::Vector2d gridMinimum(const Side& pts, int bins, const Eigen::Vector2d& centre, double half, double step,
                            CostBuffers& scratch, double& best_cost) {
  const int n = static_cast<int>(std::round(half / step)), side = 2 * n + 1;
  std::vector<int> cells(static_cast<std::size_t>(side * side));
  for (int k = 0; k < side * side; ++k) cells[static_cast<std::size_t>(k)] = k;
  auto ring = [&](int k) { return std::max(std::abs(k / side - n), std::abs(k % side - n)); };
  std::stable_sort(cells.begin(), cells.end(), [&](int a, int b) { return ring(a) < ring(b); });
  Eigen::Vector2d best = centre;
  best_cost = 1e300;
  int best_cell = -1;
  for (int k : cells) {
    const Eigen::Vector2d c = centre + step * Eigen::Vector2d(k / side - n, k % side - n);
    const double cost = revolutionCost(pts, bins, c, scratch, nullptr, best_cost);
    if (cost < best_cost || (cost == best_cost && k < best_cell)) best_cost = cost, best_cell = k, best = c;
  }
  return best;
}

// Steepest descent on a grid of `step` within `half` of `centre`, to the best of the 8 neighbours
// and, where none is better, of the 24 within two cells: the coarse passes leave the axis in the
// basin of the truncated cost, where a walk of a few steps costs 8 cells, at most 5 new ones per
// step and the outer ring's 16 on stopping, instead of the window's 169 (the time it saves:
// docs/results/grasp.md, "The shape fits' speed"), and the wider ring steps over the small pits that
// the medians' noise leaves in it (on 150 Table II scenes 2 of 612 axes differ from the exhaustive
// window's). Neighbours are compared in row order, ties to the first; a cell that gave up is
// worse than the best so far and is never revisited.
Eigen::Vector2d descend(const Side& pts, int bins, const Eigen::Vector2d& centre, double half, double step,
                        CostBuffers& scratch) {
  const int n = static_cast<int>(std::round(half / step)), side = 2 * n + 1;
  std::vector<double> cost(static_cast<std::size_t>(side * side), -1);
  int at_u = 0, at_v = 0;
  double best_cost = revolutionCost(pts, bins, centre, scratch);
  cost[static_cast<std::size_t>(n * side + n)] = best_cost;
  // The neighbours within `reach` cells of the current one, in row order; true when one is better.
  auto move = [&](int reach) {
    int next_u = at_u, next_v = at_v;
    for (int du = -reach; du <= reach; ++du)
      for (int dv = -reach; dv <= reach; ++dv) {
        const int u = at_u + du, v = at_v + dv;
        if ((du == 0 && dv == 0) || std::abs(u) > n || std::abs(v) > n) continue;
        double& c = cost[static_cast<std::size_t>((u + n) * side + v + n)];
        if (c < 0) c = revolutionCost(pts, bins, centre + step * Eigen::Vector2d(u, v), scratch, nullptr, best_cost);
        if (c < best_cost) best_cost = c, next_u = u, next_v = v;
      }
    const bool moved = next_u != at_u || next_v != at_v;
    at_u = next_u, at_v = next_v;
    return moved;
  };
  while (move(1) || move(2)) {
  }
  return centre + step * Eigen::Vector2d(at_u, at_v);
}

Eigen::Vector2d searchAxis(const Side& s, int bins, CostBuffers& scratch) {
  // The coarse passes (10 mm over +-10 cm, then 5 mm over +-1 cm) on every k-th point (k = n / 400:
  // 400 to 800 of them): they only have to land in the basin of the truncated cost, which is about
  // 2 cm wide (the residuals grow by half the offset until the 1 cm cap). The fine descent likewise
  // on 4000 to 8000, some 200 per 1 cm bin of a tall object: the median radius of a bin is then
  // known to a tenth of the depth noise, and a window blind of 60k points costs what an object does.
  Side coarse_points, fine_points;
  const Side& coarse = everyKth(s, bins, 400, coarse_points);
  const Side& fine = everyKth(s, bins, 4000, fine_points);
  double cost = 0;
  Eigen::Vector2d best = gridMinimum(coarse, bins, Eigen::Vector2d::Zero(), 0.10, 0.01, scratch, cost);
  best = gridMinimum(coarse, bins, best, 0.01, 0.005, scratch, cost);
  return descend(fine, bins, best, 0.006, 0.001, scratch);
}

// The normal equations of the shared-centre fit, whose rows have three non-zeros (the centre's
// two and the point's bin's): each entry summed on its own, in the points' order, so the same
// doubles as adding each row's 3 x 3 outer product into the dense (2 + bins)^2 matrix, which had
// made a wall or a window blind a second of ccvfh-grasp's time, and whose loads and stores of
// the matrix in memory were most of the fit's time still (perf annotate on a table_1 frame).
// The two halves of a symmetric pair are the same products (v_p v_q = v_q v_p exactly).
struct NormalEquations {
  double cc00 = 0, cc01 = 0, cc11 = 0, r0 = 0, r1 = 0;  // centre block and right-hand side
  std::vector<double> cb0, cb1, bb, rb;                 // per bin: centre x / y with it, diagonal, right-hand side
  explicit NormalEquations(int bins) : cb0(bins, 0.0), cb1(bins, 0.0), bb(bins, 0.0), rb(bins, 0.0) {}
  void add(int bin, const Eigen::Vector3d& v, double rhs) {
    const auto b = static_cast<std::size_t>(bin);
    cc00 += v[0] * v[0], cc01 += v[0] * v[1], cb0[b] += v[0] * v[2], r0 += v[0] * rhs;
    cc11 += v[1] * v[1], cb1[b] += v[1] * v[2], r1 += v[1] * rhs;
    bb[b] += v[2] * v[2], rb[b] += v[2] * rhs;
  }
  // The dense system; an empty bin gets 1 on its diagonal (k_b = 0, unused).
  void assemble(const std::vector<int>& count, Eigen::MatrixXd& ata, Eigen::VectorXd& atb) const {
    ata.setZero();
    ata(0, 0) = cc00, ata(0, 1) = ata(1, 0) = cc01, ata(1, 1) = cc11;
    atb[0] = r0, atb[1] = r1;
    for (std::size_t b = 0; b < bb.size(); ++b) {
      const auto i = static_cast<Eigen::Index>(2 + b);
      ata(0, i) = ata(i, 0) = cb0[b];
      ata(1, i) = ata(i, 1) = cb1[b];
      ata(i, i) = count[b] == 0 ? 1 : bb[b];
      atb[i] = rb[b];
    }
  }
};

// Shared-centre circle fit of every height bin, the centre in closed form first (Kasa's algebraic
// fit: |q|^2 = 2 c.q + k_b is linear in c and k_b = r_b^2 - |c|^2), then Gauss-Newton on the
// geometric residual |q - c| - r_b. Returns the rms residual; `keep` masks outliers (a handle).
double fitRevolution(const Side& s, const std::vector<char>& keep, int bins, Eigen::Vector2d& c,
                     std::vector<double>& r) {
  const int n = 2 + bins;
  Eigen::MatrixXd ata(n, n);
  Eigen::VectorXd atb(n);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  NormalEquations kasa(bins);
  for (std::size_t i = 0; i < s.q.size(); ++i) {
    if (!keep[i]) continue;
    kasa.add(s.bin[i], Eigen::Vector3d(2 * s.q[i].x(), 2 * s.q[i].y(), 1), s.q[i].squaredNorm());
    ++count[static_cast<std::size_t>(s.bin[i])];
  }
  kasa.assemble(count, ata, atb);
  Eigen::VectorXd x = ata.ldlt().solve(atb);
  c = x.head<2>();
  r.assign(static_cast<std::size_t>(bins), 0);
  for (int b = 0; b < bins; ++b) r[static_cast<std::size_t>(b)] = std::sqrt(std::max(0.0, x[2 + b] + c.squaredNorm()));
  double rms = 0;
  for (int it = 0; it < 8; ++it) {
    NormalEquations gn(bins);
    double ss = 0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < s.q.size(); ++i) {
      if (!keep[i]) continue;
      const Eigen::Vector2d d = s.q[i] - c;
      const double len = std::max(d.norm(), 1e-9);
      const double e = len - r[static_cast<std::size_t>(s.bin[i])];
      gn.add(s.bin[i], Eigen::Vector3d(-d.x() / len, -d.y() / len, -1), -e);
      ss += e * e;
      ++m;
    }
    rms = m ? std::sqrt(ss / static_cast<double>(m)) : 0;
    gn.assemble(count, ata, atb);
    const Eigen::VectorXd step = ata.ldlt().solve(atb);
    if (!step.allFinite()) break;
    c += step.head<2>();
    for (int b = 0; b < bins; ++b) r[static_cast<std::size_t>(b)] += step[2 + b];
    if (step.head<2>().norm() < 1e-7) break;
  }
  for (int b = 0; b < bins; ++b)
    if (count[static_cast<std::size_t>(b)] == 0) r[static_cast<std::size_t>(b)] = -1;  // filled in by the caller
  return rms;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

constexpr double kMinSpan = 70 * kPi / 180;  // rad

// Whether the points cover less than kMinSpan around c: a full turn less the widest gap between
// their angles. Sorting the angles was a few per cent of planning (perf samples on a table_1
// frame), so they are first marked in 5-degree sectors: a gap wider than a full turn less
// kMinSpan (290 degrees, 58 sectors) leaves all the sectors strictly between its two ends empty
// (the sector only grows with the angle), at least 58 - 3 in a row (a partial sector at each end,
// one lost to the clamp at +pi); with fewer there is no such gap, and the span is wider. Only
// otherwise are the angles sorted and the gap measured, as ever.
bool spansLessThanMinimum(const std::vector<Eigen::Vector2d>& q, const Eigen::Vector2d& c) {
  if (q.size() < 2) return 0 < kMinSpan;
  std::vector<double> a;
  a.reserve(q.size());
  for (const auto& p : q) a.push_back(std::atan2(p.y() - c.y(), p.x() - c.x()));
  constexpr int kSectors = 72;
  constexpr int kEmptyInGap = static_cast<int>((2 * kPi - kMinSpan) / (2 * kPi) * kSectors) - 3;
  std::array<bool, kSectors> seen{};
  for (double x : a) {
    const int k = static_cast<int>((x + kPi) / (2 * kPi) * kSectors);  // atan2 is within [-pi, pi]
    seen[static_cast<std::size_t>(std::clamp(k, 0, kSectors - 1))] = true;
  }
  int run = 0, longest = 0;
  for (int k = 0; k < 2 * kSectors && longest < kSectors; ++k) {  // twice round: a run may wrap
    run = seen[static_cast<std::size_t>(k % kSectors)] ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  if (longest < kEmptyInGap) return false;
  std::sort(a.begin(), a.end());
  double gap = a.front() + 2 * kPi - a.back();
  for (std::size_t i = 1; i < a.size(); ++i) gap = std::max(gap, a[i] - a[i - 1]);
  return 2 * kPi - gap < kMinSpan;
}

// Andrew's monotone chain.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

struct Rect {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), a = Eigen::Vector2d::UnitX();  // a: unit axis; b = perp(a)
  double ha = 0, hb = 0;
};

// The minimum-area rectangle has a side on a hull edge (Freeman & Shapira 1975); it gives the
// orientation. The extents along it are the 1st and 99th percentiles of the points, so that the
// depth noise at the silhouette does not make the box wider.
Rect minAreaRect(const std::vector<Eigen::Vector2d>& hull, const std::vector<Eigen::Vector2d>& points) {
  Rect best;
  double best_area = 1e300;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
    if (e.norm() < 1e-9) continue;
    const Eigen::Vector2d a = e.normalized(), b(-a.y(), a.x());
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const auto& p : hull) {
      a0 = std::min(a0, p.dot(a)), a1 = std::max(a1, p.dot(a));
      b0 = std::min(b0, p.dot(b)), b1 = std::max(b1, p.dot(b));
    }
    const double area = (a1 - a0) * (b1 - b0);
    if (area < best_area - 1e-12) best_area = area, best.a = a;
  }
  const Eigen::Vector2d b(-best.a.y(), best.a.x());
  std::vector<double> pa, pb;
  for (const auto& p : points) pa.push_back(p.dot(best.a)), pb.push_back(p.dot(b));
  auto quantile = [](std::vector<double>& v, double q) {
    const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(i), v.end());
    return v[i];
  };
  const double a0 = quantile(pa, 0.01), a1 = quantile(pa, 0.99), b0 = quantile(pb, 0.01), b1 = quantile(pb, 0.99);
  best.ha = (a1 - a0) / 2;
  best.hb = (b1 - b0) / 2;
  best.centre = best.a * (a0 + a1) / 2 + b * (b0 + b1) / 2;
  return best;
}

double rectDistance(const Rect& r, const Eigen::Vector2d& q) {
  const Eigen::Vector2d b(-r.a.y(), r.a.x());
  const double u = std::abs((q - r.centre).dot(r.a)) - r.ha, v = std::abs((q - r.centre).dot(b)) - r.hb;
  if (u > 0 || v > 0) return std::hypot(std::max(u, 0.0), std::max(v, 0.0));
  return std::min(-u, -v);  // inside: to the nearest side
}

}  // namespace

double ObjectExtent::halfWidth(const Eigen::Vector3d& dir, double h0, double h1) const {
  h0 = std::max(h0, 0.0);
  h1 = std::min(h1, height);
  if (h1 < h0) return 0;
  if (shape == "box") return std::abs(dir.dot(axis_a)) * half_a + std::abs(dir.dot(axis_b)) * half_b;
  if (shape == "revolution") {
    double r = 0;
    const int b0 = static_cast<int>(h0 / bin), b1 = static_cast<int>(h1 / bin);
    for (int b = b0; b <= b1 && b < static_cast<int>(radii.size()); ++b) r = std::max(r, radii[static_cast<std::size_t>(b)]);
    return r;
  }
  return 0;
}

std::vector<Eigen::Vector3d> ObjectExtent::surfaceSamples(double step) const {
  std::vector<Eigen::Vector3d> out;
  if (shape == "visible" || height <= 0) return out;
  // Points at height h above the plane on the axis / centre line.
  const Eigen::Vector3d foot = centre - up * heightOf(centre);
  const Eigen::Vector3d e1 = (std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(up).normalized();
  const Eigen::Vector3d e2 = up.cross(e1);
  for (double h = step / 2; h <= height + 1e-9; h += step) {
    if (shape == "revolution") {
      const double r = radii[std::min(radii.size() - 1, static_cast<std::size_t>(h / bin))];
      const bool top = h + step > height;
      for (double rr = top ? step : r; rr <= r + 1e-9; rr += step)
        for (double t = 0; t < 2 * kPi; t += step / std::max(rr, step))
          out.push_back(foot + up * h + rr * (std::cos(t) * e1 + std::sin(t) * e2));
    } else {
      const bool top = h + step > height;
      for (double u = -half_a; u <= half_a + 1e-9; u += step)
        for (double v = -half_b; v <= half_b + 1e-9; v += step)
          if (top || std::abs(u) + step > half_a || std::abs(v) + step > half_b)
            out.push_back(foot + up * h + u * axis_a + v * axis_b);
    }
  }
  return out;
}

ObjectExtent estimateObjectExtent(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4d& plane) {
  ObjectExtent x;
  x.bin = kBin;
  if (points.empty()) return x;
  for (const auto& p : points) x.visible_centroid += p;
  x.visible_centroid /= static_cast<double>(points.size());
  x.centre = x.visible_centroid;
  const double norm = plane.head<3>().norm();
  x.up = plane.head<3>() / norm;
  x.plane_offset = plane[3] / norm;
  if (x.heightOf(x.visible_centroid) < 0) x.up = -x.up, x.plane_offset = -x.plane_offset;
  std::vector<double> h(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) h[i] = x.heightOf(points[i]);
  std::vector<double> sorted = h;
  // The top: the 99th percentile, so that a few flying pixels do not make the object taller.
  const std::size_t top_i = std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(top_i), sorted.end());
  x.height = std::max(0.0, sorted[top_i]);
  const Eigen::Vector3d e1 = (std::abs(x.up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(x.up).normalized();
  const Eigen::Vector3d e2 = x.up.cross(e1);
  const int bins = std::max(1, static_cast<int>(std::ceil(x.height / kBin)));
  Side side;
  std::vector<Eigen::Vector2d> all;
  all.reserve(points.size());
  side.q.reserve(points.size());
  side.bin.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d q(e1.dot(points[i]), e2.dot(points[i]));
    all.push_back(q);
    if (h[i] > kEdgeBand && h[i] < x.height - kEdgeBand) {
      side.q.push_back(q);
      side.bin.push_back(std::min(bins - 1, static_cast<int>(h[i] / kBin)));
    }
  }
  if (points.size() < kMinPoints || side.q.size() < kMinPoints || x.height < 0.02) return x;
  // Centre the coordinates for a well-conditioned fit.
  const Eigen::Vector2d origin(e1.dot(x.visible_centroid), e2.dot(x.visible_centroid));
  for (auto& q : side.q) q -= origin;
  for (auto& q : all) q -= origin;

  // Revolution: the axis by search, then least squares on the points near the surface it
  // gives (3 robust sigmas, at least 4 mm: not the handle), kept only if it stays close.
  std::vector<double> r;
  CostBuffers scratch;
  side.groupByBin(bins);
  const Eigen::Vector2d axis = searchAxis(side, bins, scratch);
  const double rev_cost = revolutionCost(side, bins, axis, scratch, &r);
  std::vector<char> keep(side.q.size(), 1);
  std::vector<double> res(side.q.size());
  for (std::size_t i = 0; i < side.q.size(); ++i)
    res[i] = std::abs((side.q[i] - axis).norm() - std::max(0.0, r[static_cast<std::size_t>(side.bin[i])]));
  std::vector<double> tmp = res;
  std::nth_element(tmp.begin(), tmp.begin() + static_cast<long>(tmp.size() / 2), tmp.end());
  const double cut = std::max(0.004, 3 * 1.4826 * tmp[tmp.size() / 2]);
  for (std::size_t i = 0; i < side.q.size(); ++i) keep[i] = res[i] <= cut;
  Eigen::Vector2d c;
  std::vector<double> r_ls;
  fitRevolution(side, keep, bins, c, r_ls);
  if (c.allFinite() && (c - axis).norm() < 0.005) {
    r = r_ls;
  } else {
    c = axis;
  }
  // Empty bins (the table contact, the cap, gaps) take the nearest fitted radius.
  bool any = false;
  for (double v : r) any = any || v >= 0;
  bool rev_ok = any;
  if (rev_ok)
    for (int b = 0; b < bins; ++b) {
      if (r[static_cast<std::size_t>(b)] >= 0) continue;
      for (int d = 1; d < bins; ++d) {
        if (b - d >= 0 && r[static_cast<std::size_t>(b - d)] >= 0) {
          r[static_cast<std::size_t>(b)] = r[static_cast<std::size_t>(b - d)];
          break;
        }
        if (b + d < bins && r[static_cast<std::size_t>(b + d)] >= 0) {
          r[static_cast<std::size_t>(b)] = r[static_cast<std::size_t>(b + d)];
          break;
        }
      }
    }
  // The box is scored by the same truncated cost on the same points.
  const Rect rect = minAreaRect(convexHull(all), all);
  double box_cost = 0;
  for (const auto& q : side.q) box_cost += std::min(rectDistance(rect, q), kTruncate);
  box_cost /= static_cast<double>(side.q.size());
  // The side points of a body seen from outside wrap around its axis (half of it, less where a
  // neighbour hides some); a flat face fitted by a wide circle spans a narrow angle of it (a box
  // seen face on).
  if (rev_ok && spansLessThanMinimum(side.q, c)) rev_ok = false;

  if (rev_ok && rev_cost <= box_cost) {
    x.shape = "revolution";
    x.rms = rev_cost;
    x.radii = r;
    double num = 0, den = 0;
    for (int b = 0; b < bins; ++b) {
      const double z0 = b * kBin, z1 = std::min(x.height, (b + 1) * kBin);
      const double w = r[static_cast<std::size_t>(b)] * r[static_cast<std::size_t>(b)] * (z1 - z0);
      num += w * (z0 + z1) / 2;
      den += w;
    }
    const Eigen::Vector2d cc = c + origin;
    const double hc = den > 0 ? num / den : x.height / 2;
    x.centre = e1 * cc.x() + e2 * cc.y() + x.up * (hc - x.plane_offset);
  } else {
    x.shape = "box";
    x.rms = box_cost;
    const Eigen::Vector2d cc = rect.centre + origin, b(-rect.a.y(), rect.a.x());
    x.axis_a = e1 * rect.a.x() + e2 * rect.a.y();
    x.axis_b = e1 * b.x() + e2 * b.y();
    x.half_a = rect.ha;
    x.half_b = rect.hb;
    x.centre = e1 * cc.x() + e2 * cc.y() + x.up * (x.height / 2 - x.plane_offset);
  }
  return x;
}

}  // namespace ccvfh::grasp

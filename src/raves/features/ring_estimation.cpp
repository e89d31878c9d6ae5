#include "raves/features/ring_estimation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace raves {
namespace {

constexpr float kRadToDeg = 57.29577951f;

float elevationDeg(const Eigen::Vector3f& p) { return std::atan2(p.z(), std::hypot(p.x(), p.y())) * kRadToDeg; }

bool fromScanOrder(const PointCloud& cloud, std::vector<std::uint16_t>& ring) {
  const std::size_t n = cloud.size();
  if (n < 1000) return false;
  // Azimuth steps wrapped to (-180, 180]; the scan direction is the sign of most steps.
  std::vector<float> az(n);
  for (std::size_t i = 0; i < n; ++i) az[i] = std::atan2(cloud.points[i].y(), cloud.points[i].x()) * kRadToDeg;
  auto wrapped = [](float d) { return d > 180.0f ? d - 360.0f : d <= -180.0f ? d + 360.0f : d; };
  std::size_t forward = 0;
  for (std::size_t i = 1; i < n; ++i) forward += wrapped(az[i] - az[i - 1]) > 0.0f;
  const float dir = 2.0f * forward >= n ? 1.0f : -1.0f;
  // A new ring where the azimuth steps back by more than a degree (partial rings), at the seam, or where it
  // would pass a full turn.
  ring.assign(n, 0);
  int current = 0;
  float travelled = 0.0f;
  std::vector<std::size_t> starts = {0};
  for (std::size_t i = 1; i < n; ++i) {
    const float step = dir * wrapped(az[i] - az[i - 1]);
    // Rings of most drivers start at the +-180 degree seam: crossing it after most of a turn ends a ring.
    const bool seam = std::abs(az[i] - az[i - 1]) > 180.0f && travelled > 300.0f;
    if (step < -1.0f || step > 20.0f || seam || travelled + step > 360.5f) {
      ++current;
      starts.push_back(i);
      travelled = 0.0f;
      if (current > 1023) return false;
    } else {
      travelled += std::max(step, 0.0f);
    }
    ring[i] = std::uint16_t(current);
  }
  // Large forward gaps (sky, a partial ring followed by a full one) over-split: merge consecutive runs whose
  // far points share an elevation and whose azimuth spans fit in one turn.
  starts.push_back(n);
  auto medianElevation = [&](std::size_t b, std::size_t e) {
    std::vector<float> v;
    for (std::size_t i = b; i < e; ++i)
      if (cloud.points[i].head<2>().norm() > 5.0f) v.push_back(elevationDeg(cloud.points[i]));
    if (v.empty()) return std::numeric_limits<float>::quiet_NaN();
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  auto span = [&](std::size_t b, std::size_t e) {
    float t = 0.0f;
    for (std::size_t i = b + 1; i < e; ++i) t += std::max(0.0f, dir * wrapped(az[i] - az[i - 1]));
    return t;
  };
  std::vector<std::size_t> merged = {0};
  for (std::size_t r = 1; r + 1 < starts.size(); ++r) {
    const std::size_t pb = merged.back(), b = starts[r], e = starts[r + 1];
    const float e1 = medianElevation(pb, b), e2 = medianElevation(b, e);
    const bool same = !std::isnan(e1) && !std::isnan(e2) && std::abs(e1 - e2) < 0.1f;
    if (!(same && span(pb, e) <= 360.5f)) merged.push_back(b);
  }
  // A ring's first return can sit just before the seam and land in the previous run: hand the last few
  // points of each run to the next one when their elevation says so.
  for (std::size_t r = 1; r < merged.size(); ++r) {
    const std::size_t next = r + 1 < merged.size() ? merged[r + 1] : n;
    const float own = medianElevation(merged[r - 1], merged[r]), theirs = medianElevation(merged[r], next);
    if (std::isnan(own) || std::isnan(theirs)) continue;
    for (int k = 0; k < 3 && merged[r] > merged[r - 1] + 1; ++k) {
      const float e = elevationDeg(cloud.points[merged[r] - 1]);
      if (std::abs(e - theirs) >= std::abs(e - own)) break;
      --merged[r];
    }
  }
  current = int(merged.size()) - 1;
  for (std::size_t r = 0; r < merged.size(); ++r)
    for (std::size_t i = merged[r]; i < (r + 1 < merged.size() ? merged[r + 1] : n); ++i) ring[i] = std::uint16_t(r);
  starts = merged;
  const int count = current + 1;
  if (count < 4 || count > 256) return false;
  // Each run must be one beam: a narrow spread of elevation among its far points.
  starts.push_back(n);
  std::vector<float> spreads;
  std::size_t covered = 0;
  for (std::size_t r = 0; r + 1 < starts.size(); ++r) {
    std::vector<float> e;
    for (std::size_t i = starts[r]; i < starts[r + 1]; ++i)
      if (cloud.points[i].head<2>().norm() > 5.0f) e.push_back(elevationDeg(cloud.points[i]));
    if (e.size() < 20) continue;
    covered += starts[r + 1] - starts[r];
    std::sort(e.begin(), e.end());
    spreads.push_back(e[e.size() * 9 / 10] - e[e.size() / 10]);
  }
  if (spreads.size() < 4 || covered < n / 2) return false;
  std::nth_element(spreads.begin(), spreads.begin() + spreads.size() / 2, spreads.end());
  return spreads[spreads.size() / 2] < 0.5f;
}

}  // namespace

int orderRingsByElevation(const PointCloud& cloud, std::vector<std::uint16_t>& ring) {
  int maxRing = 0;
  for (auto r : ring) maxRing = std::max<int>(maxRing, r);
  std::vector<double> sum(maxRing + 1, 0.0);
  std::vector<std::size_t> cnt(maxRing + 1, 0);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    sum[ring[i]] += elevationDeg(cloud.points[i]);
    ++cnt[ring[i]];
  }
  std::vector<int> used;
  for (int r = 0; r <= maxRing; ++r)
    if (cnt[r]) used.push_back(r);
  std::stable_sort(used.begin(), used.end(), [&](int a, int b) { return sum[a] / cnt[a] < sum[b] / cnt[b]; });
  std::vector<std::uint16_t> rank(maxRing + 1, 0);
  for (std::size_t k = 0; k < used.size(); ++k) rank[used[k]] = std::uint16_t(k);
  for (auto& r : ring) r = rank[r];
  return int(used.size());
}

RingEstimate estimateRings(const PointCloud& cloud, const RingEstimationOptions& o) {
  RingEstimate out;
  if (cloud.empty()) return out;
  if (o.try_scan_order && fromScanOrder(cloud, out.ring)) {
    out.count = orderRingsByElevation(cloud, out.ring);
    out.method = "scan order";
    return out;
  }
  // Elevation histogram of the far points, lightly smoothed; ring centres are its peaks.
  const float lo = -90.0f, bin = std::max(o.bin_deg, 1e-3f);
  const int bins = int(180.0f / bin) + 1;
  std::vector<float> hist(bins, 0.0f);
  for (const auto& p : cloud.points)
    if (p.norm() >= o.min_range) hist[std::clamp(int((elevationDeg(p) - lo) / bin), 0, bins - 1)] += 1.0f;
  std::vector<float> smooth(bins, 0.0f);
  for (int b = 0; b < bins; ++b)
    for (int k = -2; k <= 2; ++k)
      if (b + k >= 0 && b + k < bins) smooth[b] += hist[b + k] * (k == 0 ? 0.4f : k == 1 || k == -1 ? 0.2f : 0.1f);
  const float top = *std::max_element(smooth.begin(), smooth.end());
  const int sep = std::max(1, int(std::lround(o.min_separation_deg / bin)));
  std::vector<int> peaks;
  for (int b = 0; b < bins; ++b) {
    if (smooth[b] < std::max(3.0f, 0.002f * top)) continue;
    bool isMax = true;
    for (int k = -sep; k <= sep && isMax; ++k)
      if (k != 0 && b + k >= 0 && b + k < bins && (smooth[b + k] > smooth[b] || (smooth[b + k] == smooth[b] && k < 0)))
        isMax = false;
    if (isMax) peaks.push_back(b);
  }
  if (peaks.empty()) peaks.push_back(0);
  if (int(peaks.size()) > o.max_rings) {  // keep the strongest
    std::stable_sort(peaks.begin(), peaks.end(), [&](int a, int b) { return smooth[a] > smooth[b]; });
    peaks.resize(o.max_rings);
    std::sort(peaks.begin(), peaks.end());
  }
  std::vector<float> centres;
  for (int b : peaks) centres.push_back(lo + (b + 0.5f) * bin);
  out.ring.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float e = elevationDeg(cloud.points[i]);
    auto it = std::lower_bound(centres.begin(), centres.end(), e);
    std::size_t k = std::size_t(it - centres.begin());
    if (k == centres.size() || (k > 0 && e - centres[k - 1] < centres[k] - e)) --k;
    out.ring[i] = std::uint16_t(k);
  }
  out.count = orderRingsByElevation(cloud, out.ring);
  out.method = "elevation clusters";
  return out;
}

}  // namespace raves

#include "ajar/perception/grid_clusters.hpp"

#include <algorithm>
#include <cmath>

namespace ajar::perception {

std::vector<GridCluster> grid_clusters(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& lo,
                                       const Eigen::Vector3d& hi, const Eigen::Vector3d& cell,
                                       const std::vector<double>& half_footprint_y) {
  std::vector<GridCluster> out;
  Eigen::Vector3i dims;
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell[a])));
  const long long total = static_cast<long long>(dims.x()) * dims.y() * dims.z();
  if (total <= 0 || total > 8'000'000) return out;  // a misconfigured grid, not a crash
  auto index = [&](int i, int j, int k) { return (static_cast<long long>(k) * dims.y() + j) * dims.x() + i; };
  std::vector<int> label(static_cast<std::size_t>(total), -1);  // -1 empty, -2 occupied unlabelled
  std::vector<long long> point_cell(pts.size(), -1);
  for (std::size_t n = 0; n < pts.size(); ++n) {
    const Eigen::Vector3d q = (pts[n] - lo).cwiseQuotient(cell);
    const int i = static_cast<int>(std::floor(q.x())), k = static_cast<int>(std::floor(q.z()));
    const int j = static_cast<int>(std::floor(q.y()));
    if (i < 0 || k < 0 || j < 0 || i >= dims.x() || j >= dims.y() || k >= dims.z()) continue;
    point_cell[n] = index(i, j, k);
    const double fp = n < half_footprint_y.size() ? half_footprint_y[n] / cell.y() : 0.0;
    const int j0 = std::max(0, static_cast<int>(std::floor(q.y() - fp)));
    const int j1 = std::min(dims.y() - 1, static_cast<int>(std::floor(q.y() + fp)));
    for (int jj = j0; jj <= j1; ++jj) label[static_cast<std::size_t>(index(i, jj, k))] = -2;
  }
  int next = 0;
  std::vector<long long> stack;
  std::vector<Eigen::Vector3i> lo_c, hi_c;
  for (long long c = 0; c < total; ++c) {
    if (label[static_cast<std::size_t>(c)] != -2) continue;
    const int id = next++;
    Eigen::Vector3i cmin(dims), cmax(-1, -1, -1);
    label[static_cast<std::size_t>(c)] = id;
    stack.assign(1, c);
    while (!stack.empty()) {
      const long long cur = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(cur % dims.x());
      const int j = static_cast<int>((cur / dims.x()) % dims.y());
      const int k = static_cast<int>(cur / (static_cast<long long>(dims.x()) * dims.y()));
      cmin = cmin.cwiseMin(Eigen::Vector3i(i, j, k));
      cmax = cmax.cwiseMax(Eigen::Vector3i(i, j, k));
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, b = j + dj, e = k + dk;
            if (a < 0 || b < 0 || e < 0 || a >= dims.x() || b >= dims.y() || e >= dims.z()) continue;
            const long long nb = index(a, b, e);
            if (label[static_cast<std::size_t>(nb)] == -2) {
              label[static_cast<std::size_t>(nb)] = id;
              stack.push_back(nb);
            }
          }
    }
    lo_c.push_back(cmin);
    hi_c.push_back(cmax);
  }
  out.resize(static_cast<std::size_t>(next));
  for (int id = 0; id < next; ++id) {
    out[static_cast<std::size_t>(id)].lo = lo + lo_c[static_cast<std::size_t>(id)].cast<double>().cwiseProduct(cell);
    out[static_cast<std::size_t>(id)].hi =
        lo + (hi_c[static_cast<std::size_t>(id)].cast<double>() + Eigen::Vector3d::Ones()).cwiseProduct(cell);
  }
  for (std::size_t n = 0; n < pts.size(); ++n)
    if (point_cell[n] >= 0) {
      const int id = label[static_cast<std::size_t>(point_cell[n])];
      if (id >= 0) out[static_cast<std::size_t>(id)].points.push_back(static_cast<int>(n));
    }
  out.erase(std::remove_if(out.begin(), out.end(), [](const GridCluster& c) { return c.points.empty(); }), out.end());
  std::sort(out.begin(), out.end(), [](const GridCluster& a, const GridCluster& b) { return a.points.size() > b.points.size(); });
  return out;
}

}  // namespace ajar::perception

// Seed 002 Table I on held-apart views: recognition rate and time per frame of VFH and CVFH.
//   build/bin/bench_perception_recognition [--kb FILE] [--views-per-object N]
// The library: every catalogue object (21: levers, knobs, pulls, cabinet bars, look-alikes)
// rendered from the template grid. The test views: random poses off that grid (door yaw +-35 deg,
// 1.0-1.8 m, camera 0.2-0.5 m above the handle, door position and width, handle height, click
// offset), other noise seeds. Recognised = the nearest template has the true type (a distractor
// must match a distractor); the object rate is reported too. Feature time = normals + descriptor;
// recognition time = nearest neighbour over the library. Times are CPU ms of one core. Rows
// 'hist only' match on the histogram distance alone (seed 002), the others add the size term.
#include <cstdio>
#include <map>

#include "ajar/perception/recognition.hpp"
#include "bench_perception_common.hpp"

using namespace ajar::perception;

int main(int argc, char** argv) {
  const auto lib = bench::library_from_args(argc, argv);
  const int per_object = bench::int_arg(argc, argv, "--views-per-object", 4);
  struct Row {
    int n = 0, type_ok = 0, object_ok = 0;
    std::vector<double> feature_ms, match_ms;
  };
  std::map<std::string, Row> rows;  // "VFH", "CVFH"
  std::map<std::string, std::pair<int, int>> per_type;  // VFH: type -> (ok, n)
  int extracted = 0, attempted = 0;
  std::uint32_t seed = 1;
  for (const auto& model : synthetic::handle_catalogue()) {
    for (const auto& v : held_out_views(per_object, seed++)) {
      ++attempted;
      const RenderedView rv = render_handle_view(model.name, v);
      DetectorInput in;
      in.frame = rv.frame.view();
      in.p_W_designated = rv.designated_W;
      std::string why;
      const auto hc = extract_handle_candidate(in, DetectorParams{}, why);
      if (!hc) {
        std::printf("  %s: not extracted (%s)\n", model.name.c_str(), why.c_str());
        continue;
      }
      ++extracted;
      const Eigen::Vector2d ext = cluster_extent(hc->cluster_W, hc->X_WD);
      // Descriptors once each (timed), then matched with and without the size term.
      double t0 = bench::thread_cpu_ms();
      const auto vfh = vfh_descriptor(hc->cluster_W, hc->viewpoint_W, lib->normal_radius());
      const double t_vfh = bench::thread_cpu_ms() - t0;
      t0 = bench::thread_cpu_ms();
      const auto cvfh = cvfh_descriptor(hc->cluster_W, hc->viewpoint_W, lib->normal_radius());
      const double t_cvfh = bench::thread_cpu_ms() - t0;
      for (const std::string method : {"VFH", "CVFH", "VFH hist only", "CVFH hist only"}) {
        Row& r = rows[method];
        const bool is_vfh = method.rfind("VFH", 0) == 0;
        const Eigen::Vector2d* e = method.find("only") == std::string::npos ? &ext : nullptr;
        r.feature_ms.push_back(is_vfh ? t_vfh : t_cvfh);
        const double t1 = bench::thread_cpu_ms();
        std::optional<TemplateMatch> m;
        if (is_vfh) { if (vfh) m = lib->match_vfh(*vfh, e); }
        else m = lib->match_cvfh(cvfh, e);
        r.match_ms.push_back(bench::thread_cpu_ms() - t1);
        ++r.n;
        const bool type_ok = m && m->handle_type == model.type;
        r.type_ok += type_ok;
        r.object_ok += m && m->object == model.name;
        if (method == "VFH") {
          per_type[model.type].second++;
          per_type[model.type].first += type_ok;
        }
        if (!type_ok && method.find("only") == std::string::npos)
          std::printf("  %s: %s recognised as %s (%s)\n", method.c_str(), model.name.c_str(), m ? m->object.c_str() : "-",
                      m ? m->handle_type.c_str() : "-");
      }
    }
  }
  std::printf("\nTABLE I  Recognition results of VFH and CVFH (seed 002 form), %zu objects, %zu library views,\n"
              "%d held-apart views (%d extracted); times per frame, median CPU ms on one core\n\n",
              lib->objects(), lib->views(), attempted, extracted);
  std::printf("%-15s %-18s %-18s %-26s %-26s\n", "Method", "Recognition rate", "(object rate)", "Feature calculation time",
              "Feature recognition time");
  for (const std::string method : {"VFH", "CVFH", "VFH hist only", "CVFH hist only"}) {
    const Row& r = rows[method];
    std::printf("%-15s %6.2f %% (%d/%d)   %6.2f %%           %8.2f ms (%.4f s)      %8.3f ms (%.5f s)\n", method.c_str(),
                100.0 * r.type_ok / std::max(r.n, 1), r.type_ok, r.n, 100.0 * r.object_ok / std::max(r.n, 1),
                bench::percentile(r.feature_ms, 0.5), bench::percentile(r.feature_ms, 0.5) / 1000,
                bench::percentile(r.match_ms, 0.5), bench::percentile(r.match_ms, 0.5) / 1000);
  }
  std::printf("VFH / CVFH: nearest neighbour with the size term and shape class (template_library.hpp);\n"
              "'hist only': the histogram distance alone, as seed 002.\n"
              "seed 002:  VFH 90.48 %%, 0.268 s + 0.084 s;  CVFH 85.71 %%, 0.292 s + 0.155 s\n\nVFH per type:");
  for (const auto& [type, c] : per_type) std::printf("  %s %d/%d", type.c_str(), c.first, c.second);
  std::printf("\n");
  const double vfh_rate = 100.0 * rows["VFH"].type_ok / std::max(rows["VFH"].n, 1);
  std::printf("target VFH >= 95 %%: %s\n", vfh_rate >= 95.0 ? "met" : "NOT met");
  return 0;
}

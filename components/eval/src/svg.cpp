#include "ajar/eval/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace ajar::eval::svg {
namespace {

constexpr int kLeft = 60, kRight = 150, kTop = 28, kBottom = 40;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}
std::string tick(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

struct Frame {
  double x0, x1, y0, y1;
  int w, h;
  double px(double x) const { return kLeft + (x - x0) / (x1 - x0) * (w - kLeft - kRight); }
  double py(double y) const { return h - kBottom - (y - y0) / (y1 - y0) * (h - kTop - kBottom); }
};

void axes(std::ostringstream& s, const Frame& f, const PlotOptions& o) {
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f.w << "\" height=\"" << f.h << "\" viewBox=\"0 0 " << f.w
    << ' ' << f.h << "\" class=\"plot\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << kLeft << "\" y=\"16\" font-size=\"13\" font-weight=\"bold\">" << escape(o.title) << "</text>\n";
  const double px0 = f.px(f.x0), px1 = f.px(f.x1), py0 = f.py(f.y0), py1 = f.py(f.y1);
  s << "<rect x=\"" << num(px0) << "\" y=\"" << num(py1) << "\" width=\"" << num(px1 - px0) << "\" height=\""
    << num(py0 - py1) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double x = f.x0 + (f.x1 - f.x0) * i / 4, y = f.y0 + (f.y1 - f.y0) * i / 4;
    s << "<text x=\"" << num(f.px(x)) << "\" y=\"" << num(py0 + 14) << "\" font-size=\"10\" text-anchor=\"middle\">"
      << tick(x) << "</text>\n";
    s << "<text x=\"" << num(px0 - 4) << "\" y=\"" << num(f.py(y) + 3) << "\" font-size=\"10\" text-anchor=\"end\">"
      << tick(y) << "</text>\n";
    s << "<line x1=\"" << num(px0) << "\" x2=\"" << num(px1) << "\" y1=\"" << num(f.py(y)) << "\" y2=\"" << num(f.py(y))
      << "\" stroke=\"#eee\"/>\n";
  }
  s << "<text x=\"" << num((px0 + px1) / 2) << "\" y=\"" << f.h - 6 << "\" font-size=\"11\" text-anchor=\"middle\">"
    << escape(o.x_label) << "</text>\n";
  s << "<text x=\"12\" y=\"" << num((py0 + py1) / 2) << "\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 12 "
    << num((py0 + py1) / 2) << ")\">" << escape(o.y_label) << "</text>\n";
}

}  // namespace

std::string escape(const std::string& t) {
  std::string o;
  for (char c : t) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string line_plot(const std::vector<Series>& series, const PlotOptions& o) {
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      x0 = std::min(x0, s.x[i]); x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]); y1 = std::max(y1, s.y[i]);
    }
  }
  for (double h : o.hlines) { y0 = std::min(y0, h); y1 = std::max(y1, h); }
  if (x0 > x1) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (x1 - x0 < 1e-9) x1 = x0 + 1;
  if (y1 - y0 < 1e-9) { y0 -= 0.5; y1 += 0.5; }
  const double pad = 0.05 * (y1 - y0);
  const Frame f{x0, x1, y0 - pad, y1 + pad, o.width, o.height};
  std::ostringstream s;
  axes(s, f, o);
  for (double h : o.hlines) {
    s << "<line x1=\"" << num(f.px(x0)) << "\" x2=\"" << num(f.px(x1)) << "\" y1=\"" << num(f.py(h)) << "\" y2=\""
      << num(f.py(h)) << "\" stroke=\"#c00\" stroke-dasharray=\"6 3\"/>\n";
  }
  int k = 0;
  for (const auto& m : o.markers) {
    if (m.x < x0 || m.x > x1) continue;
    s << "<line x1=\"" << num(f.px(m.x)) << "\" x2=\"" << num(f.px(m.x)) << "\" y1=\"" << num(f.py(f.y0)) << "\" y2=\""
      << num(f.py(f.y1)) << "\" stroke=\"" << m.colour << "\" stroke-dasharray=\"2 3\"/>\n";
    s << "<text x=\"" << num(f.px(m.x) + 2) << "\" y=\"" << num(f.py(f.y1) + 10 + 10 * (k++ % 3))
      << "\" font-size=\"9\" fill=\"" << m.colour << "\">" << escape(m.label) << "</text>\n";
  }
  int legend = 0;
  for (const auto& se : series) {
    if (se.x.empty()) continue;
    s << "<polyline fill=\"none\" stroke=\"" << se.colour << "\" stroke-width=\"1.3\" points=\"";
    for (size_t i = 0; i < se.x.size(); ++i) s << num(f.px(se.x[i])) << ',' << num(f.py(se.y[i])) << ' ';
    s << "\"/>\n";
    const int ly = kTop + 12 + 16 * legend++;
    s << "<line x1=\"" << o.width - kRight + 10 << "\" x2=\"" << o.width - kRight + 28 << "\" y1=\"" << ly << "\" y2=\"" << ly
      << "\" stroke=\"" << se.colour << "\" stroke-width=\"2\"/><text x=\"" << o.width - kRight + 32 << "\" y=\"" << ly + 4
      << "\" font-size=\"11\">" << escape(se.name) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string bar_chart(const std::vector<Bar>& bars, const PlotOptions& o, double y_max) {
  const Frame f{0, static_cast<double>(std::max<size_t>(bars.size(), 1)), 0, y_max > 0 ? y_max : 1, o.width, o.height};
  std::ostringstream s;
  axes(s, f, o);
  for (size_t i = 0; i < bars.size(); ++i) {
    const double xa = f.px(i + 0.15), xb = f.px(i + 0.85), y = f.py(std::min(bars[i].value, f.y1));
    s << "<rect x=\"" << num(xa) << "\" y=\"" << num(y) << "\" width=\"" << num(xb - xa) << "\" height=\""
      << num(f.py(0) - y) << "\" fill=\"#4a7fb5\"/>\n";
    s << "<text x=\"" << num((xa + xb) / 2) << "\" y=\"" << num(y - 3) << "\" font-size=\"10\" text-anchor=\"middle\">"
      << escape(bars[i].note) << "</text>\n";
    s << "<text x=\"" << num((xa + xb) / 2) << "\" y=\"" << num(f.py(0) + 26) << "\" font-size=\"9\" text-anchor=\"middle\">"
      << escape(bars[i].label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string histogram(const std::vector<double>& values, double lo, double hi, int bins, const PlotOptions& o) {
  std::vector<Bar> bars(static_cast<size_t>(bins));
  if (hi <= lo) hi = lo + 1;
  for (int b = 0; b < bins; ++b) bars[b].label = tick(lo + (hi - lo) * b / bins) + "-" + tick(lo + (hi - lo) * (b + 1) / bins);
  for (double v : values) {
    const int b = std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1);
    bars[b].value += 1;
  }
  double top = 1;
  for (auto& b : bars) {
    b.note = b.value > 0 ? std::to_string(static_cast<int>(b.value)) : "";
    top = std::max(top, b.value);
  }
  return bar_chart(bars, o, top);
}

std::string heat_map(const std::vector<float>& v, int rows, int columns, double max, const std::string& title) {
  const int cell = 12;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << columns * cell + 2 << "\" height=\"" << rows * cell + 18
    << "\" class=\"heat\"><text x=\"0\" y=\"11\" font-size=\"10\">" << escape(title) << "</text>\n";
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const size_t i = static_cast<size_t>(r * columns + c);
      const double u = i < v.size() && max > 0 ? std::clamp(v[i] / max, 0.0, 1.0) : 0.0;
      const int g = static_cast<int>(255 * (1 - u));
      s << "<rect x=\"" << c * cell + 1 << "\" y=\"" << r * cell + 15 << "\" width=\"" << cell - 1 << "\" height=\"" << cell - 1
        << "\" fill=\"rgb(" << 255 - static_cast<int>(90 * u) << ',' << g << ',' << g << ")\" stroke=\"#ccc\"/>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace ajar::eval::svg

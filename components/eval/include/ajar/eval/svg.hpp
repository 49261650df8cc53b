// Inline SVG plots for the self-contained HTML pages of `ajar report` and `ajar eval --report`
// (no script, no network): line plots of series against a shared x axis, bar charts, histograms,
// and a heat map of tactile cells. Coordinates are in the data's units; the plot scales them.
#pragma once

#include <string>
#include <vector>

namespace ajar::eval::svg {

struct Series {
  std::string name;
  std::string colour;              // CSS colour
  std::vector<double> x, y;        // same length
};

struct Marker {                    // a vertical line with a label (phase changes, events)
  double x = 0;
  std::string label;
  std::string colour = "#888";
};

struct PlotOptions {
  std::string title, x_label, y_label;
  int width = 900, height = 260;
  std::vector<Marker> markers;
  std::vector<double> hlines;      // horizontal reference lines (limits, thresholds)
};

std::string line_plot(const std::vector<Series>& series, const PlotOptions& options);

struct Bar {
  std::string label;
  double value = 0;                // the bar's height
  std::string note;                // printed above it ("3/4")
};
std::string bar_chart(const std::vector<Bar>& bars, const PlotOptions& options, double y_max);

/// Histogram of `values` in `bins` equal bins from lo to hi (values outside go to the end bins).
std::string histogram(const std::vector<double>& values, double lo, double hi, int bins, const PlotOptions& options);

/// A rows x columns grid of cells coloured by value / max (white 0 to dark red max).
std::string heat_map(const std::vector<float>& values, int rows, int columns, double max, const std::string& title);

/// Text escaped for HTML and SVG.
std::string escape(const std::string& text);

}  // namespace ajar::eval::svg

#include "sim/scenario/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vireloc::sim {
namespace {

std::string Fmt(const char* format, double a) {
  char text[64];
  std::snprintf(text, sizeof(text), format, a);
  return text;
}

std::string Num(double value) { return Fmt("%.2f", value); }

// Plot area inside the SVG, pixels.
struct Frame {
  double left = 60, top = 30, width = 520, height = 300;
  double X(double share) const { return left + share * width; }
  double Y(double share) const { return top + (1.0 - share) * height; }
};

std::string Axes(const Frame& frame, double x_max, const std::string& x_label,
                 const std::string& y_label = "CDF") {
  std::string svg;
  svg += "<rect x=\"" + Num(frame.left) + "\" y=\"" + Num(frame.top) + "\" width=\"" +
         Num(frame.width) + "\" height=\"" + Num(frame.height) +
         "\" fill=\"#fff\" stroke=\"#444\"/>\n";
  for (int i = 0; i <= 5; ++i) {
    const double share = i / 5.0;
    const double x = frame.X(share), y = frame.Y(share);
    svg += "<line x1=\"" + Num(frame.left) + "\" y1=\"" + Num(y) + "\" x2=\"" +
           Num(frame.left + frame.width) + "\" y2=\"" + Num(y) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + Num(frame.left - 6) + "\" y=\"" + Num(y + 4) +
           "\" text-anchor=\"end\" font-size=\"11\">" + Fmt("%.1f", share) + "</text>\n";
    svg += "<line x1=\"" + Num(x) + "\" y1=\"" + Num(frame.top) + "\" x2=\"" + Num(x) + "\" y2=\"" +
           Num(frame.top + frame.height) + "\" stroke=\"#eee\"/>\n";
    svg += "<text x=\"" + Num(x) + "\" y=\"" + Num(frame.top + frame.height + 15) +
           "\" text-anchor=\"middle\" font-size=\"11\">" + Fmt("%g", share * x_max) + "</text>\n";
  }
  svg += "<text x=\"" + Num(frame.left + frame.width / 2) + "\" y=\"" +
         Num(frame.top + frame.height + 32) + "\" text-anchor=\"middle\" font-size=\"12\">" +
         XmlEscape(x_label) + "</text>\n";
  svg += "<text x=\"14\" y=\"" + Num(frame.top + frame.height / 2) +
         "\" font-size=\"12\" transform=\"rotate(-90 14 " + Num(frame.top + frame.height / 2) +
         ")\" text-anchor=\"middle\">" + XmlEscape(y_label) + "</text>\n";
  return svg;
}

// A step curve through the sorted finite values, clipped at x_max.
std::string CdfPath(const Frame& frame, const CdfSeries& series, double x_max) {
  std::vector<double> finite;
  for (double value : series.values) {
    if (std::isfinite(value)) finite.push_back(std::max(0.0, value));
  }
  std::sort(finite.begin(), finite.end());
  const double n = static_cast<double>(series.values.size());
  std::string d = "M" + Num(frame.X(0)) + "," + Num(frame.Y(0));
  double share = 0.0;
  for (std::size_t i = 0; i < finite.size() && finite[i] <= x_max; ++i) {
    const double x = frame.X(finite[i] / x_max);
    d += " L" + Num(x) + "," + Num(frame.Y(share));
    share = (i + 1) / n;
    d += " L" + Num(x) + "," + Num(frame.Y(share));
  }
  d += " L" + Num(frame.X(1.0)) + "," + Num(frame.Y(share));
  return "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + XmlEscape(series.color) +
         "\" stroke-width=\"2\"" + (series.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
}

}  // namespace

std::string XmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string CdfSvg(const std::string& title, const std::string& x_label,
                   const std::vector<CdfSeries>& series, double x_max) {
  const Frame frame;
  x_max = x_max > 0 ? x_max : 1.0;
  const int legend_rows = static_cast<int>(series.size());
  const double height = frame.top + frame.height + 45 + 16 * legend_rows;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"" +
                    Num(height) + "\" viewBox=\"0 0 640 " + Num(height) +
                    "\" font-family=\"sans-serif\">\n";
  svg += "<text x=\"" + Num(frame.left) + "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" +
         XmlEscape(title) + "</text>\n";
  svg += Axes(frame, x_max, x_label);
  for (const CdfSeries& one : series) svg += CdfPath(frame, one, x_max);
  double y = frame.top + frame.height + 50;
  for (const CdfSeries& one : series) {
    svg += "<line x1=\"" + Num(frame.left) + "\" y1=\"" + Num(y - 4) + "\" x2=\"" +
           Num(frame.left + 24) + "\" y2=\"" + Num(y - 4) + "\" stroke=\"" + XmlEscape(one.color) +
           "\" stroke-width=\"2\"" + (one.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
    svg += "<text x=\"" + Num(frame.left + 30) + "\" y=\"" + Num(y) + "\" font-size=\"11\">" +
           XmlEscape(one.label) + "</text>\n";
    y += 16;
  }
  svg += "</svg>\n";
  return svg;
}

std::string ReliabilitySvg(const std::string& title, const std::vector<ReliabilitySeries>& series) {
  const Frame frame;
  const double height = frame.top + frame.height + 45 + 16 * static_cast<double>(series.size());
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"" +
                    Num(height) + "\" viewBox=\"0 0 640 " + Num(height) +
                    "\" font-family=\"sans-serif\">\n";
  svg += "<text x=\"" + Num(frame.left) + "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" +
         XmlEscape(title) + "</text>\n";
  svg += Axes(frame, 1.0, "predicted probability (credibility)", "observed frequency");
  svg += "<line x1=\"" + Num(frame.X(0)) + "\" y1=\"" + Num(frame.Y(0)) + "\" x2=\"" +
         Num(frame.X(1)) + "\" y2=\"" + Num(frame.Y(1)) +
         "\" stroke=\"#999\" stroke-dasharray=\"4,4\"/>\n";
  int total = 0;
  for (const ReliabilitySeries& one : series)
    for (const ReliabilityPoint& point : one.points) total = std::max(total, point.count);
  for (const ReliabilitySeries& one : series) {
    const std::string color = XmlEscape(one.color);
    std::string line;
    for (const ReliabilityPoint& point : one.points) {
      const double x = frame.X(point.predicted), y = frame.Y(point.observed);
      line += (line.empty() ? "M" : " L") + Num(x) + "," + Num(y);
      svg += "<line x1=\"" + Num(x) + "\" y1=\"" + Num(frame.Y(point.observed_low)) + "\" x2=\"" +
             Num(x) + "\" y2=\"" + Num(frame.Y(point.observed_high)) + "\" stroke=\"" + color +
             "\" stroke-opacity=\"0.5\"/>\n";
      const double radius =
          2.0 + 6.0 * std::sqrt(static_cast<double>(point.count) / std::max(1, total));
      svg += "<circle cx=\"" + Num(x) + "\" cy=\"" + Num(y) + "\" r=\"" + Num(radius) +
             "\" fill=\"" + color + "\"><title>" + std::to_string(point.count) +
             " guesses: predicted " + Fmt("%.2f", point.predicted) + ", observed " +
             Fmt("%.2f", point.observed) + "</title></circle>\n";
    }
    if (!line.empty())
      svg += "<path d=\"" + line + "\" fill=\"none\" stroke=\"" + color +
             "\" stroke-width=\"1.5\"/>\n";
  }
  double y = frame.top + frame.height + 50;
  for (const ReliabilitySeries& one : series) {
    svg += "<circle cx=\"" + Num(frame.left + 12) + "\" cy=\"" + Num(y - 4) + "\" r=\"4\" fill=\"" +
           XmlEscape(one.color) + "\"/>\n";
    svg += "<text x=\"" + Num(frame.left + 30) + "\" y=\"" + Num(y) + "\" font-size=\"11\">" +
           XmlEscape(one.label) + "</text>\n";
    y += 16;
  }
  return svg + "</svg>\n";
}

std::string ErrorColor(double error_m) {
  if (!std::isfinite(error_m) || error_m > 5.0) return "#d73027";
  if (error_m <= 0.25) return "#1a9850";
  if (error_m <= 0.5) return "#91cf60";
  return "#fdae61";
}

std::string TopViewSvg(const TopView& view, int width_px) {
  const Eigen::Vector2d size_m =
      (view.bounds.max_W - view.bounds.min_W).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
  const double scale = width_px / size_m.x();  // pixels per metre
  const double height_px = std::max(60.0, size_m.y() * scale);
  // Page coordinates of a point of W; y flips: W's y axis points up on the page.
  const auto page = [&](const Eigen::Vector2d& p_W) {
    return Eigen::Vector2d((p_W.x() - view.bounds.min_W.x()) * scale,
                           (view.bounds.max_W.y() - p_W.y()) * scale);
  };
  const auto px = [&](const Eigen::Vector2d& p_W) {
    const Eigen::Vector2d p = page(p_W);
    return Num(p.x()) + "," + Num(p.y());
  };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    std::to_string(width_px) + "\" height=\"" + Num(height_px) +
                    "\" viewBox=\"0 0 " + std::to_string(width_px) + " " + Num(height_px) +
                    "\" font-family=\"sans-serif\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#f4f4f4\"/>\n";
  if (view.grid) {
    // Occupied cells as horizontal runs, one path: far smaller than one rect per cell.
    const OccupancyImage& grid = *view.grid;
    std::string d;
    for (int row = 0; row < grid.height_cells; ++row) {
      for (int col = 0; col < grid.width_cells;) {
        const auto occupied = [&](int c) {
          return grid.values[static_cast<std::size_t>(row) * grid.width_cells + c] >= 50;
        };
        if (!occupied(col)) {
          ++col;
          continue;
        }
        int end = col;
        while (end < grid.width_cells && occupied(end)) ++end;
        const Eigen::Vector2d low_W =
            grid.origin_W + grid.resolution_m * Eigen::Vector2d(col, row + 1);
        d += "M" + px(low_W) + " h" + Num((end - col) * grid.resolution_m * scale) + " v" +
             Num(grid.resolution_m * scale) + " h-" + Num((end - col) * grid.resolution_m * scale) +
             "z";
        col = end;
      }
    }
    if (!d.empty()) svg += "<path d=\"" + d + "\" fill=\"#333\"/>\n";
  }
  for (const TopViewObject& object : view.objects) {
    const Eigen::Vector2d c = page(object.center_W);
    svg += "<circle cx=\"" + Num(c.x()) + "\" cy=\"" + Num(c.y()) + "\" r=\"" +
           Num(std::max(2.0, object.radius_m * scale)) +
           "\" fill=\"#9ecae1\" stroke=\"#3182bd\"><title>" + XmlEscape(object.label) +
           "</title></circle>\n";
  }
  for (const TopViewTruth& truth : view.true_objects) {
    const std::string color = truth.within ? "#2ca02c" : truth.matched_W ? "#ff7f0e" : "#d62728";
    if (truth.matched_W && !truth.within) {
      svg += "<polyline points=\"" + px(truth.center_W) + " " + px(*truth.matched_W) +
             "\" stroke=\"" + color + "\" stroke-width=\"1.5\" fill=\"none\"/>\n";
    }
    const Eigen::Vector2d c = page(truth.center_W);
    svg += "<path d=\"M" + Num(c.x() - 4) + "," + Num(c.y()) + " h8 M" + Num(c.x()) + "," +
           Num(c.y() - 4) + " v8\" stroke=\"" + color + "\" stroke-width=\"2\"><title>" +
           XmlEscape(truth.caption) + "</title></path>\n";
  }
  if (view.mapping_path_W.size() >= 2) {
    std::string points;
    for (const Eigen::Vector2d& p_W : view.mapping_path_W) points += px(p_W) + " ";
    svg += "<polyline points=\"" + points +
           "\" fill=\"none\" stroke=\"#2166ac\" stroke-width=\"2\"/>\n";
  }
  for (const TopViewAttempt& attempt : view.attempts) {
    const std::string color = ErrorColor(attempt.error_m);
    const Eigen::Vector2d at = page(attempt.true_W);
    if (attempt.guess_W) {
      const Eigen::Vector2d guess = page(*attempt.guess_W);
      svg += "<line x1=\"" + Num(at.x()) + "\" y1=\"" + Num(at.y()) + "\" x2=\"" + Num(guess.x()) +
             "\" y2=\"" + Num(guess.y()) + "\" stroke=\"" + color + "\" stroke-width=\"1\"/>\n";
    }
    svg += "<circle cx=\"" + Num(at.x()) + "\" cy=\"" + Num(at.y()) + "\" r=\"4\" fill=\"" + color +
           "\" stroke=\"" + (attempt.success ? "#000" : "#fff") + "\"><title>guess error " +
           (std::isfinite(attempt.error_m) ? Fmt("%.2f m", attempt.error_m) : std::string("none")) +
           (attempt.success ? ", localized" : ", not localized") + "</title></circle>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace vireloc::sim

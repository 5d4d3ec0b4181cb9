#include "reports/figures.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "reports/tables.hpp"
#include "stats/descriptive.hpp"

namespace pdr::reports {

namespace {

// Matplotlib's tab10, then ten more picked greedily for the largest CIE76 distance to those
// before them (pale ones and black, the truth's colour, excluded): at least 26 apart pairwise.
constexpr std::array<const char*, kSeriesColors> kPalette = {
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22",
    "#ff00ff", "#f99379", "#c2b280", "#008856", "#a1caf1", "#b3446c", "#800000", "#9a6324", "#4363d8", "#808000"};
const char* color(std::size_t i) { return kPalette[i % kPalette.size()]; }

/// One log10 axis when the positive values spread over more than a decade (and none is <= 0).
bool wants_log_axis(const std::vector<double>& v) {
  if (v.empty()) return false;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *lo > 0.0 && *hi / *lo > 10.0;
}

std::string f1(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}

/// Appends x with one decimal (pixels: 0.1 px is finer than any screen).
void append_fixed1(std::string& out, double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, 1);
  out.append(buf, res.ptr);
}

std::string tick_text(double x, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(x) < step * 1e-6 ? 0.0 : x);
  return buf;
}

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

/// A step of 1, 2 or 5 times a power of ten giving about `n` intervals over `span`.
double nice_step(double span, int n) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

/// Maps data coordinates to a plot rectangle of the SVG.
struct Frame {
  double x0, y0, w, h;            // pixels: top-left corner and size
  double xmin, xmax, ymin, ymax;  // data
  double px(double x) const { return x0 + (x - xmin) / (xmax - xmin) * w; }
  double py(double y) const { return y0 + h - (y - ymin) / (ymax - ymin) * h; }
};

std::string text(double x, double y, const std::string& s, const char* anchor = "middle", int size = 12,
                 const std::string& extra = "") {
  return "<text x=\"" + f1(x) + "\" y=\"" + f1(y) + "\" text-anchor=\"" + anchor + "\" font-size=\"" +
         std::to_string(size) + "\"" + extra + ">" + esc(s) + "</text>\n";
}

std::string line(double x1, double y1, double x2, double y2, const char* stroke = "#000", double width = 1.0,
                 const std::string& extra = "") {
  return "<line x1=\"" + f1(x1) + "\" y1=\"" + f1(y1) + "\" x2=\"" + f1(x2) + "\" y2=\"" + f1(y2) + "\" stroke=\"" +
         stroke + "\" stroke-width=\"" + f1(width) + "\"" + extra + "/>\n";
}

/// Frame, grid, ticks and axis titles; `log_y`: the y data are log10 of the values, ticked at
/// 1, 2 and 5 times each power of ten.
std::string axes(const Frame& f, const std::string& xlabel, const std::string& ylabel, bool xticks = true,
                 bool log_y = false) {
  std::string s = "<rect x=\"" + f1(f.x0) + "\" y=\"" + f1(f.y0) + "\" width=\"" + f1(f.w) + "\" height=\"" + f1(f.h) +
                  "\" fill=\"#fff\" stroke=\"#444\"/>\n";
  if (log_y) {
    for (double decade = std::floor(f.ymin); decade <= f.ymax; decade += 1.0)
      for (double m : {1.0, 2.0, 5.0}) {
        const double y = decade + std::log10(m);
        if (y < f.ymin || y > f.ymax) continue;
        const double value = std::pow(10.0, y);
        s += line(f.x0, f.py(y), f.x0 + f.w, f.py(y), m == 1.0 ? "#cfcfcf" : "#ededed");
        s += text(f.x0 - 5, f.py(y) + 4, tick_text(value, std::pow(10.0, decade)), "end", 11);
      }
  } else {
    const double ys = nice_step(f.ymax - f.ymin, 5);
    for (double y = std::ceil(f.ymin / ys) * ys; y <= f.ymax + ys * 1e-9; y += ys) {
      s += line(f.x0, f.py(y), f.x0 + f.w, f.py(y), "#e4e4e4");
      s += text(f.x0 - 5, f.py(y) + 4, tick_text(y, ys), "end", 11);
    }
  }
  if (xticks) {
    const double xs = nice_step(f.xmax - f.xmin, 5);
    for (double x = std::ceil(f.xmin / xs) * xs; x <= f.xmax + xs * 1e-9; x += xs) {
      s += line(f.px(x), f.y0, f.px(x), f.y0 + f.h, "#e4e4e4");
      s += text(f.px(x), f.y0 + f.h + 15, tick_text(x, xs), "middle", 11);
    }
  }
  if (!xlabel.empty()) s += text(f.x0 + f.w / 2, f.y0 + f.h + 32, xlabel);
  const double cy = f.y0 + f.h / 2;
  s += text(f.x0 - 42, cy, ylabel, "middle", 12, " transform=\"rotate(-90 " + f1(f.x0 - 42) + " " + f1(cy) + ")\"");
  return s;
}

std::string svg_document(double w, double h, const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + f1(w) + "\" height=\"" + f1(h) + "\" viewBox=\"0 0 " +
         f1(w) + " " + f1(h) +
         "\" font-family=\"Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n" +
         body + "</svg>\n";
}

Figure trajectory_figure(const SweepResults& r, const std::string& conf) {
  // One square data window shared by every panel, so the panels compare at a glance.
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  std::size_t walks = 0;
  for (const auto& w : r.walks) {
    if (w.config != conf || w.trajectory.empty()) continue;
    ++walks;
    for (const auto& p : w.trajectory) {
      xmin = std::min(xmin, double(p[0]));
      xmax = std::max(xmax, double(p[0]));
      ymin = std::min(ymin, double(p[1]));
      ymax = std::max(ymax, double(p[1]));
    }
  }
  if (walks == 0) xmin = ymin = -1.0, xmax = ymax = 1.0;
  const double span = std::max(xmax - xmin, ymax - ymin) * 1.08 + 1e-6;
  const double cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
  const std::size_t n = r.algorithms.size();
  const std::size_t cols = n <= 1 ? 1 : n <= 4 ? 2 : 3;
  const std::size_t rows = (n + cols - 1) / cols;
  const double side = 340, left = 60, top = 50, gap_x = 80, gap_y = 75;
  const double nc = static_cast<double>(cols), nr = static_cast<double>(rows);
  const double W = left + nc * side + (nc - 1) * gap_x + 30;
  const double H = top + nr * side + (nr - 1) * gap_y + 75;
  std::string body = text(W / 2, 24, "Trajectories, " + conf + ": all walks overlaid (o start, x end)", "middle", 16,
                          " font-weight=\"bold\"");
  for (std::size_t a = 0; a < n; ++a) {
    const auto& label = r.algorithms[a].label;
    Frame f{left + double(a % cols) * (side + gap_x),
            top + double(a / cols) * (side + gap_y),
            side,
            side,
            cx - span / 2,
            cx + span / 2,
            cy - span / 2,
            cy + span / 2};
    body += axes(f, "x [m]", "y [m]");
    std::size_t shown = 0;
    std::string ends;
    for (const auto& w : r.walks) {
      if (w.config != conf || w.algorithm != label || w.trajectory.empty()) continue;
      body += "<polyline fill=\"none\" stroke=\"" + std::string(color(a)) +
              "\" stroke-opacity=\"0.45\" stroke-width=\"1\" points=\"";
      for (const auto& p : w.trajectory) {  // the bulk of the figure: formatted without temporaries
        append_fixed1(body, f.px(p[0]));
        body += ',';
        append_fixed1(body, f.py(p[1]));
        body += ' ';
      }
      body += "\"/>\n";
      const auto& s = w.trajectory.front();
      const auto& e = w.trajectory.back();
      ends += "<circle cx=\"" + f1(f.px(s[0])) + "\" cy=\"" + f1(f.py(s[1])) +
              "\" r=\"4\" fill=\"none\" stroke=\"#080\" stroke-width=\"1.5\"/>\n";
      const double ex = f.px(e[0]), ey = f.py(e[1]);
      ends += line(ex - 3, ey - 3, ex + 3, ey + 3, "#000", 1.5) + line(ex - 3, ey + 3, ex + 3, ey - 3, "#000", 1.5);
      ++shown;
    }
    body += ends;
    body += text(f.x0 + f.w / 2, f.y0 - 8, label + " (" + std::to_string(shown) + " walks)", "middle", 13,
                 " font-weight=\"bold\"");
  }
  return {"trajectories_" + conf + ".svg",
          "Trajectories of every walk in " + conf + ", one panel per algorithm (cf. the paper's Figs. 4-7).",
          svg_document(W, H, body)};
}

struct Group {
  std::string label;
  std::vector<double> values;
  const char* fill;
};

Figure box_figure(const std::string& file, const std::string& title, const std::string& ylabel,
                  const std::vector<Group>& groups, const std::vector<std::pair<std::string, const char*>>& legend) {
  const double slot = groups.size() > 8 ? 44 : 80;
  const double left = 70, top = 50, plot_h = 360;
  const double W = std::max(520.0, left + slot * double(groups.size()) + 40);
  const bool rotate = groups.size() > 8;
  const double H = top + plot_h + (rotate ? 120 : 60) + (legend.empty() ? 0 : 20);
  std::vector<double> all;
  for (const auto& g : groups) all.insert(all.end(), g.values.begin(), g.values.end());
  // Heavy-tailed errors on a linear axis show one flat box and a cloud of outliers.
  const bool log_y = wants_log_axis(all);
  const auto y_of = [&](double v) { return log_y ? std::log10(v) : v; };
  double ymin = 0.0, ymax = 1.0;
  if (log_y) {
    const auto [lo, hi] = std::minmax_element(all.begin(), all.end());
    ymin = std::log10(*lo) - 0.05, ymax = std::log10(*hi) + 0.05;
  } else if (const double vmax = all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()); vmax > 0) {
    ymax = vmax * 1.05;
  }
  Frame f{left, top, slot * double(groups.size()), plot_h, 0.0, double(groups.size()), ymin, ymax};
  std::string body = text(W / 2, 24, title, "middle", 16, " font-weight=\"bold\"");
  body += axes(f, "", log_y ? ylabel + " (log scale)" : ylabel, false, log_y);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto& g = groups[i];
    const double xc = f.px(double(i) + 0.5), half = slot * 0.3;
    const double ly = top + plot_h + 16;
    if (rotate)
      body += text(xc, ly, g.label, "end", 11, " transform=\"rotate(-45 " + f1(xc) + " " + f1(ly) + ")\"");
    else
      body += text(xc, ly, g.label, "middle", 12);
    if (g.values.empty()) continue;
    std::vector<double> v = g.values;
    std::sort(v.begin(), v.end());
    // Quartiles and whiskers of the values themselves; a log axis only moves them on the page.
    const double q1 = stats::quantile_sorted(v, 0.25), med = stats::quantile_sorted(v, 0.5),
                 q3 = stats::quantile_sorted(v, 0.75);
    const double lo_fence = q1 - 1.5 * (q3 - q1), hi_fence = q3 + 1.5 * (q3 - q1);
    const double wlo = *std::find_if(v.begin(), v.end(), [&](double x) { return x >= lo_fence; });
    const double whi = *std::find_if(v.rbegin(), v.rend(), [&](double x) { return x <= hi_fence; });
    const auto py = [&](double x) { return f.py(y_of(x)); };
    body += line(xc, py(wlo), xc, py(q1)) + line(xc, py(q3), xc, py(whi));
    body += line(xc - half / 2, py(wlo), xc + half / 2, py(wlo)) + line(xc - half / 2, py(whi), xc + half / 2, py(whi));
    body += "<rect x=\"" + f1(xc - half) + "\" y=\"" + f1(py(q3)) + "\" width=\"" + f1(2 * half) + "\" height=\"" +
            f1(std::max(0.5, py(q1) - py(q3))) + "\" fill=\"" + g.fill + "\" fill-opacity=\"0.55\" stroke=\"#222\"/>\n";
    body += line(xc - half, py(med), xc + half, py(med), "#000", 2.0);
    for (double x : v)
      if (x < wlo || x > whi)
        body += "<circle cx=\"" + f1(xc) + "\" cy=\"" + f1(py(x)) + "\" r=\"2.5\" fill=\"none\" stroke=\"#222\"/>\n";
  }
  double lx = left;
  for (const auto& [name, fill] : legend) {
    const double ly = H - 14;
    body += "<rect x=\"" + f1(lx) + "\" y=\"" + f1(ly - 10) + "\" width=\"12\" height=\"12\" fill=\"" + fill +
            "\" fill-opacity=\"0.55\" stroke=\"#222\"/>\n" + text(lx + 16, ly, name, "start", 12);
    lx += 30 + 7.5 * double(name.size());
  }
  return {file,
          title + " (all successful walks; whiskers at 1.5 IQR" +
              (log_y ? "; log axis: the values span more than a decade)" : ")"),
          svg_document(W, H, body)};
}

/// One walk of a dataset (its first), the truth in black and each algorithm's estimate in the
/// truth's frame (footsteps: the measured footsteps turned onto the estimate), each start (o) and
/// end (x); on a closed loop the final displacement, end to start, dashed.
Figure catalog_trajectory_figure(const SweepResults& r, const CatalogDataset& d) {
  const WalkRecord* first = nullptr;
  for (const auto& w : r.walks)
    if (w.config == d.name && w.ok() && !w.trajectory.empty()) {
      first = &w;
      break;
    }
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  const auto path_of = [&](const WalkRecord& w) -> const std::vector<Point2>& {
    return w.aligned_path.empty() ? w.trajectory : w.aligned_path;
  };
  std::vector<const WalkRecord*> runs;
  if (first)
    for (const auto& w : r.walks)
      if (w.config == d.name && w.walk == first->walk && w.ok()) runs.push_back(&w);
  const auto grow = [&](const std::vector<Point2>& pts) {
    for (const auto& p : pts) {
      xmin = std::min(xmin, double(p[0]));
      xmax = std::max(xmax, double(p[0]));
      ymin = std::min(ymin, double(p[1]));
      ymax = std::max(ymax, double(p[1]));
    }
  };
  for (const auto* w : runs) grow(path_of(*w));
  if (first) grow(first->truth_path);
  if (runs.empty()) xmin = ymin = -1.0, xmax = ymax = 1.0;
  const double span = std::max(xmax - xmin, ymax - ymin) * 1.08 + 1e-6;
  const double cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
  const double side = 520, left = 60, top = 50;
  Frame f{left, top, side, side, cx - span / 2, cx + span / 2, cy - span / 2, cy + span / 2};
  const std::string walk = first ? first->walk : "no successful walk";
  std::string body = text(left + side / 2, 24, d.name + ": " + walk + " against its ground truth", "middle", 15,
                          " font-weight=\"bold\"");
  body += axes(f, "x [m]", "y [m]");
  const auto polyline = [&](const std::vector<Point2>& pts, const char* stroke, double width, double opacity) {
    std::string out = "<polyline fill=\"none\" stroke=\"" + std::string(stroke) + "\" stroke-opacity=\"" + f1(opacity) +
                      "\" stroke-width=\"" + f1(width) + "\" points=\"";
    for (const auto& p : pts) {
      append_fixed1(out, f.px(p[0]));
      out += ',';
      append_fixed1(out, f.py(p[1]));
      out += ' ';
    }
    return out + "\"/>\n";
  };
  std::vector<std::pair<std::string, const char*>> legend;
  if (first && !first->truth_path.empty()) {
    if (d.truth_kind == "footsteps") {
      for (const auto& p : first->truth_path)
        body += "<circle cx=\"" + f1(f.px(p[0])) + "\" cy=\"" + f1(f.py(p[1])) + "\" r=\"3\" fill=\"#000\"/>\n";
    } else {
      body += polyline(first->truth_path, "#000", 2.0, 0.9);
    }
    legend.emplace_back("ground truth", "#000");
  }
  const bool loop = d.truth_kind == "closed_loop" || (first && first->truth_value("final_displacement_2d_m"));
  std::string ends;
  for (const auto* w : runs) {
    std::size_t a = 0;
    while (a < r.algorithms.size() && r.algorithms[a].label != w->algorithm) ++a;
    const auto& path = path_of(*w);
    body += polyline(path, color(a), 1.2, 0.8);
    // On a loop the legend gives the figure it is scored by: the end's distance from the start.
    const auto shift = w->truth_value("final_displacement_2d_m");
    legend.emplace_back(w->algorithm + (loop && shift ? ": end " + fixed(*shift, 3) + " m from start" : ""), color(a));
    if (path.empty()) continue;
    const double sx = f.px(path.front()[0]), sy = f.py(path.front()[1]);
    const double ex = f.px(path.back()[0]), ey = f.py(path.back()[1]);
    ends += "<circle cx=\"" + f1(sx) + "\" cy=\"" + f1(sy) + "\" r=\"4\" fill=\"none\" stroke=\"" + color(a) +
            "\" stroke-width=\"1.5\"/>\n";
    ends += line(ex - 4, ey - 4, ex + 4, ey + 4, color(a), 2.0) + line(ex - 4, ey + 4, ex + 4, ey - 4, color(a), 2.0);
    if (loop) ends += line(sx, sy, ex, ey, color(a), 1.2, " stroke-dasharray=\"4 3\"");
  }
  body += ends;
  double ly = top + 14;
  for (const auto& [name, fill] : legend) {
    body += "<rect x=\"" + f1(left + side + 20) + "\" y=\"" + f1(ly - 10) + "\" width=\"12\" height=\"12\" fill=\"" +
            fill + "\"/>\n" + text(left + side + 36, ly, name, "start", 12);
    ly += 20;
  }
  const double H = std::max(top + side + 60, ly + 10);
  return {"trajectory_" + d.name + ".svg",
          d.name + ": the first walk, each algorithm against the ground truth (" + d.truth_kind +
              (d.truth_kind == "trajectory" ? ", estimate moved onto the truth by the ATE alignment" : "") +
              (loop ? "; dashed: end to start, the final displacement" : "") + "; o start, x end)",
          svg_document(left + side + 300, H, body)};
}

std::vector<double> values(const SweepResults& r, Metric m, const std::string* alg, const std::string* conf,
                           const std::vector<std::string>& columns) {
  std::vector<double> v;
  for (const auto& w : r.walks)
    if (const auto x = metric_of(w, m); x && w.ok() && (!alg || w.algorithm == *alg) && (!conf || w.config == *conf) &&
                                        std::find(columns.begin(), columns.end(), w.config) != columns.end())
      v.push_back(*x);
  return v;
}

}  // namespace

const char* series_color(std::size_t i) { return color(i); }

std::vector<Figure> make_figures(const SweepResults& r) {
  std::vector<Figure> out;
  for (const auto& d : report_datasets(r)) {
    out.push_back(catalog_trajectory_figure(r, d));
    // The box plot shows the dataset's headline figure (the owners' published one, else by its truth).
    const std::string key = headline_metric(r, d.name);
    if (key.empty()) continue;
    std::vector<Group> groups;
    for (std::size_t a = 0; a < r.algorithms.size(); ++a) {
      std::vector<double> v;
      for (const auto& w : r.walks)
        if (w.config == d.name && w.algorithm == r.algorithms[a].label && w.ok())
          if (const auto x = walk_figure(w, key); x && std::isfinite(*x)) v.push_back(*x);
      groups.push_back({r.algorithms[a].label, v, color(a)});
    }
    out.push_back(
        box_figure("box_" + d.name + "_" + key + ".svg", d.name + ": " + key + " by algorithm", key, groups, {}));
  }
  const auto paper = paper_columns(r);
  if (paper.empty()) return out;
  for (const auto& conf : paper) out.push_back(trajectory_figure(r, conf));
  for (Metric m : kMetrics) {
    const std::string key = metric_key(m), title = metric_title(m);
    std::vector<Group> by_alg, by_conf, by_both;
    for (std::size_t a = 0; a < r.algorithms.size(); ++a)
      by_alg.push_back({r.algorithms[a].label, values(r, m, &r.algorithms[a].label, nullptr, paper), color(a)});
    std::vector<std::pair<std::string, const char*>> legend;
    for (std::size_t c = 0; c < paper.size(); ++c) {
      by_conf.push_back({paper[c], values(r, m, nullptr, &paper[c], paper), color(c)});
      legend.emplace_back(paper[c], color(c));
    }
    for (const auto& a : r.algorithms)
      for (std::size_t c = 0; c < paper.size(); ++c)
        by_both.push_back({a.label + " " + paper[c], values(r, m, &a.label, &paper[c], paper), color(c)});
    out.push_back(box_figure("box_" + key + "_by_algorithm.svg", title + " by algorithm", title, by_alg, {}));
    out.push_back(box_figure("box_" + key + "_by_configuration.svg", title + " by configuration", title, by_conf, {}));
    out.push_back(box_figure("box_" + key + "_by_algorithm_configuration.svg",
                             title + " by algorithm and configuration", title, by_both, legend));
  }
  return out;
}

}  // namespace pdr::reports

// The SVG figure writer: document frame, series and legends, nice ticks, y mapping, NaN gaps, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "eomc/svg_plot.hpp"

namespace {

using eomc::rt::Figure;
using eomc::rt::Panel;
using eomc::rt::Series;

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = hay.find(needle); pos != std::string::npos; pos = hay.find(needle, pos + needle.size())) ++n;
  return n;
}

// The d attributes of the series paths, in document order.
std::vector<std::string> series_paths(const std::string& svg) {
  std::vector<std::string> out;
  const std::string key = "class=\"series\" d=\"";
  for (std::size_t pos = svg.find(key); pos != std::string::npos; pos = svg.find(key, pos + 1)) {
    const std::size_t b = pos + key.size();
    out.push_back(svg.substr(b, svg.find('"', b) - b));
  }
  return out;
}

// The (x, y) points of a path's "Mx,y Lx,y ..." commands.
std::vector<std::pair<double, double>> points(const std::string& d) {
  std::vector<std::pair<double, double>> pts;
  std::size_t pos = 0;
  while (pos < d.size()) {
    const std::size_t end = std::min(d.find(' ', pos), d.size());
    const std::string tok = d.substr(pos + 1, end - pos - 1);  // drop the M/L letter
    const std::size_t comma = tok.find(',');
    pts.emplace_back(std::stod(tok.substr(0, comma)), std::stod(tok.substr(comma + 1)));
    pos = end + 1;
  }
  return pts;
}

Series line(std::string label, std::vector<double> x, std::vector<double> y, std::string dash = "") {
  return Series{std::move(label), std::move(x), std::move(y), std::move(dash)};
}

// Two coordinates, soft vs stiff, like the thesis's wheel-displacement figures.
Figure thesis_like() {
  std::vector<double> t, a, b, c, e;
  for (int i = 0; i <= 200; ++i) {
    const double ti = i * 0.05;
    t.push_back(ti);
    a.push_back(0.4 * std::sin(2.0 * ti) * std::exp(-0.2 * ti));
    b.push_back(0.3 * std::sin(3.1 * ti) * std::exp(-0.3 * ti));
    c.push_back(0.05 * std::cos(1.5 * ti));
    e.push_back(-0.04 * std::cos(2.5 * ti));
  }
  Figure f;
  f.title = "Wheel response";
  Panel p1{"x10", "t (s)", "x10 (ft, down +)", {line("soft & EI<10", t, a), line("stiff", t, b, "6,3")}, true};
  Panel p2{"x11", "t (s)", "x11 (rad)", {line("soft", t, c), line("\"stiff\" 'case'", t, e, "6,3")}, false};
  f.panels = {p1, p2};
  return f;
}

TEST(SvgPlot, DocumentFrameAndSize) {
  const Figure f = thesis_like();
  const std::string svg = eomc::rt::render_svg(f);
  const std::string decl = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ";
  ASSERT_EQ(svg.compare(0, decl.size(), decl), 0) << svg.substr(0, 120);
  // Height = 40 px title band + 2 panels * 360.
  EXPECT_EQ(eomc::rt::kTitleBand, 40);
  EXPECT_NE(svg.find("width=\"900\" height=\"760\" viewBox=\"0 0 900 760\""), std::string::npos);
  const std::string tail = "</svg>\n";
  ASSERT_GE(svg.size(), tail.size());
  EXPECT_EQ(svg.substr(svg.size() - tail.size()), tail);
  EXPECT_EQ(count(svg, "<svg"), 1u);

  Figure g;
  g.width = 640;
  g.panel_height = 300;
  g.panels.resize(3);
  EXPECT_NE(eomc::rt::render_svg(g).find("width=\"640\" height=\"940\""), std::string::npos);
}

TEST(SvgPlot, OnePathPerSeriesAndEscapedLegend) {
  const std::string svg = eomc::rt::render_svg(thesis_like());
  EXPECT_EQ(count(svg, "<path"), 4u);
  EXPECT_EQ(series_paths(svg).size(), 4u);
  EXPECT_EQ(count(svg, "<g class=\"legend\">"), 2u);
  EXPECT_NE(svg.find(">soft &amp; EI&lt;10</text>"), std::string::npos);
  EXPECT_NE(svg.find(">&quot;stiff&quot; &apos;case&apos;</text>"), std::string::npos);
  EXPECT_EQ(svg.find("EI<10"), std::string::npos);
  EXPECT_NE(svg.find(">x10 (ft, down +)</text>"), std::string::npos);
  // Colours by series index, and the dash is carried to both the line and its legend sample.
  EXPECT_EQ(count(svg, "stroke=\"#1f77b4\""), 4u);  // 2 paths + 2 legend samples
  EXPECT_EQ(count(svg, "stroke=\"#d62728\""), 4u);
  EXPECT_EQ(count(svg, "stroke-dasharray=\"6,3\""), 4u);
}

TEST(SvgPlot, XmlEscapeCoversAllFive) {
  EXPECT_EQ(eomc::rt::xml_escape("a&b<c>d\"e'f"), "a&amp;b&lt;c&gt;d&quot;e&apos;f");
  EXPECT_EQ(eomc::rt::xml_escape(std::string("x\x01y", 3)), "xy");
}

TEST(SvgPlot, NiceTicks) {
  const auto t = eomc::rt::nice_ticks(0, 0.93, 6);
  const std::vector<std::string> want = {"0", "0.2", "0.4", "0.6", "0.8"};
  EXPECT_EQ(eomc::rt::tick_labels(t), want);

  const auto u = eomc::rt::nice_ticks(-0.47, 0.12, 6);
  ASSERT_GE(u.size(), 3u);
  ASSERT_LE(u.size(), 8u);
  for (double v : u) {
    EXPECT_NEAR(v / 0.1, std::round(v / 0.1), 1e-9) << v;
    EXPECT_GE(v, -0.47);
    EXPECT_LE(v, 0.12);
  }
  const std::vector<std::string> want_u = {"-0.4", "-0.3", "-0.2", "-0.1", "0", "0.1"};
  EXPECT_EQ(eomc::rt::tick_labels(u), want_u);

  // Steps of 0.05 keep two decimals; whole steps none; a big range uses 1-2-5 too.
  EXPECT_EQ(eomc::rt::tick_labels(eomc::rt::nice_ticks(-0.1, 0.1, 5)),
            (std::vector<std::string>{"-0.1", "-0.05", "0", "0.05", "0.1"}));
  EXPECT_EQ(eomc::rt::tick_labels(eomc::rt::nice_ticks(0, 10, 6)),
            (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
  EXPECT_EQ(eomc::rt::tick_labels(eomc::rt::nice_ticks(0, 3e-5, 4)),
            (std::vector<std::string>{"0", "1e-05", "2e-05", "3e-05"}));
  EXPECT_TRUE(eomc::rt::nice_ticks(0, std::numeric_limits<double>::quiet_NaN(), 6).empty());
  EXPECT_EQ(eomc::rt::nice_ticks(2, 2, 6), std::vector<double>{2});
}

TEST(SvgPlot, InvertYFlipsTheMapping) {
  for (bool invert : {false, true}) {
    Figure f;
    f.panels.push_back(Panel{"p", "t", "z", {line("s", {0, 1}, {0, 1})}, invert});
    const auto paths = series_paths(eomc::rt::render_svg(f));
    ASSERT_EQ(paths.size(), 1u);
    const auto pts = points(paths[0]);
    ASSERT_EQ(pts.size(), 2u) << paths[0];
    EXPECT_LT(pts[0].first, pts[1].first);
    if (invert) {
      EXPECT_GT(pts[1].second, pts[0].second) << paths[0];
    } else {
      EXPECT_LT(pts[1].second, pts[0].second) << paths[0];
    }
    // Points lie inside the panel (below the title band, above the panel's bottom).
    for (const auto& [x, y] : pts) {
      EXPECT_GT(x, 0);
      EXPECT_LT(x, 900);
      EXPECT_GT(y, eomc::rt::kTitleBand);
      EXPECT_LT(y, eomc::rt::kTitleBand + 360);
    }
  }
}

TEST(SvgPlot, NonFiniteBreaksTheLineAndDegenerateDataRenders) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Figure f;
  f.panels.push_back(Panel{"gaps", "t", "y",
                           {line("gappy", {0, 1, 2, 3, 4, 5}, {0, 1, nan, 3, inf, 5}),
                            line("constant", {0, 1, 2}, {0.25, 0.25, 0.25})},
                           false});
  f.panels.push_back(Panel{"flat", "t", "y", {line("c", {0, 1, 2}, {0.25, 0.25, 0.25})}, false});
  f.panels.push_back(Panel{"one point", "t", "y", {line("p", {1}, {1})}, false});
  f.panels.push_back(Panel{"empty", "t", "y", {line("none", {}, {}), line("no finite data", {nan}, {nan})}, true});
  const std::string svg = eomc::rt::render_svg(f);
  for (const char* bad : {"nan", "NaN", "inf", "Inf"}) EXPECT_EQ(svg.find(bad), std::string::npos) << bad;

  const auto paths = series_paths(svg);
  ASSERT_EQ(paths.size(), 6u);
  EXPECT_EQ(count(paths[0], "M"), 3u) << paths[0];  // [0,1] | 3 alone | 5 alone
  EXPECT_EQ(points(paths[0]).size(), 6u);            // two points, plus a short dash for each lone point
  // The constant series is a horizontal line across the plot, with tick labels around 0.25.
  const auto flat = points(paths[2]);
  ASSERT_EQ(flat.size(), 3u);
  EXPECT_DOUBLE_EQ(flat[0].second, flat[2].second);
  EXPECT_LT(flat[0].first, flat[2].first);
  EXPECT_NE(svg.find(">0.25</text>"), std::string::npos);
  EXPECT_EQ(points(paths[3]).size(), 2u);  // the single point as a short dash
  EXPECT_TRUE(paths[4].empty());
  EXPECT_TRUE(paths[5].empty());
}

TEST(SvgPlot, Deterministic) {
  const Figure f = thesis_like();
  const std::string a = eomc::rt::render_svg(f);
  const std::string b = eomc::rt::render_svg(thesis_like());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, eomc::rt::render_svg(f));
}

}  // namespace

// A minimal SVG writer: escaped text and attributes, coordinates printed with two decimals and
// never as NaN or Inf. Plots (scatter_plot.hpp, stacked_bar_chart.hpp) are built on it; data
// points carry class="data" and data-series="NAME" so a reader can find and count them.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fixdec::app::report {

using SvgAttributes = std::vector<std::pair<std::string, std::string>>;

// Text safe inside XML text and attribute values; control characters other than tab and line
// breaks become spaces.
std::string xml_escape(std::string_view s);

// A coordinate: two decimals; a non-finite value (a caller's bug) becomes 0 rather than leaking.
std::string svg_number(double v);

class SvgDocument {
public:
    SvgDocument(double width, double height, const std::string& title, const std::string& description);

    void line(double x1, double y1, double x2, double y2, const SvgAttributes& a);
    void rect(double x, double y, double w, double h, const SvgAttributes& a);
    void circle(double cx, double cy, double r, const SvgAttributes& a);
    void path(const std::string& d, const SvgAttributes& a) { element("path", {{"d", d}}, a); }
    void text(double x, double y, const std::string& s, const SvgAttributes& a);
    // Opens and closes a group (<g>), for a legend entry or a series.
    void open_group(const SvgAttributes& a) { m_body += "<g" + attributes(a) + ">\n"; }
    void close_group() { m_body += "</g>\n"; }

    std::string str() const;

private:
    static std::string attributes(const SvgAttributes& a);
    void element(const char* name, const SvgAttributes& geometry, const SvgAttributes& a);

    double m_width, m_height;
    std::string m_body;
};

// A path through points ("M x y L x y ..."), for series lines and bar segments.
std::string svg_polyline_path(const std::vector<std::pair<double, double>>& pts);

// Distinct colours (Okabe-Ito, then Tableau) for series, by index.
std::string series_colour(std::size_t i);

}  // namespace fixdec::app::report

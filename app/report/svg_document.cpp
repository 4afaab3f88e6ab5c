#include "app/report/svg_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fixdec::app::report {

std::string xml_escape(std::string_view s)
{
    std::string o;
    o.reserve(s.size());
    for (char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        case '\'': o += "&apos;"; break;
        default:
            // Control characters are not allowed in XML 1.0 text; tabs and newlines are.
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r')
                o += ' ';
            else
                o += c;
        }
    }
    return o;
}

std::string svg_number(double v)
{
    if (!std::isfinite(v)) v = 0.0;
    char b[48];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

SvgDocument::SvgDocument(double width, double height, const std::string& title, const std::string& description)
    : m_width(width), m_height(height)
{
    m_body += "<title>" + xml_escape(title) + "</title>\n";
    m_body += "<desc>" + xml_escape(description) + "</desc>\n";
    m_body += "<style>text{font-family:DejaVu Sans,Arial,sans-serif;fill:#222}"
              ".title{font-size:16px;font-weight:bold}.axis-label{font-size:13px}.tick-label{font-size:11px}"
              ".legend-text{font-size:12px}.note{font-size:11px;fill:#555}"
              ".grid{stroke:#ddd;stroke-width:1}.frame{fill:none;stroke:#444;stroke-width:1}</style>\n";
    m_body += "<rect x=\"0\" y=\"0\" width=\"" + svg_number(width) + "\" height=\"" + svg_number(height) +
              "\" fill=\"#ffffff\"/>\n";
}

void SvgDocument::line(double x1, double y1, double x2, double y2, const SvgAttributes& a)
{
    element("line", {{"x1", svg_number(x1)}, {"y1", svg_number(y1)}, {"x2", svg_number(x2)}, {"y2", svg_number(y2)}},
            a);
}

void SvgDocument::rect(double x, double y, double w, double h, const SvgAttributes& a)
{
    element("rect",
            {{"x", svg_number(x)},
             {"y", svg_number(y)},
             {"width", svg_number(std::max(0.0, w))},
             {"height", svg_number(std::max(0.0, h))}},
            a);
}

void SvgDocument::circle(double cx, double cy, double r, const SvgAttributes& a)
{
    element("circle", {{"cx", svg_number(cx)}, {"cy", svg_number(cy)}, {"r", svg_number(r)}}, a);
}

void SvgDocument::text(double x, double y, const std::string& s, const SvgAttributes& a)
{
    std::string o = "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\"" + attributes(a) + ">";
    o += xml_escape(s) + "</text>\n";
    m_body += o;
}

std::string SvgDocument::str() const
{
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
           svg_number(m_width) + "\" height=\"" + svg_number(m_height) + "\" viewBox=\"0 0 " + svg_number(m_width) +
           " " + svg_number(m_height) + "\">\n" + m_body + "</svg>\n";
}

std::string SvgDocument::attributes(const SvgAttributes& a)
{
    std::string o;
    for (const auto& [k, v] : a) o += " " + k + "=\"" + xml_escape(v) + "\"";
    return o;
}

void SvgDocument::element(const char* name, const SvgAttributes& geometry, const SvgAttributes& a)
{
    m_body += std::string("<") + name + attributes(geometry) + attributes(a) + "/>\n";
}

std::string svg_polyline_path(const std::vector<std::pair<double, double>>& pts)
{
    std::string d;
    for (std::size_t i = 0; i < pts.size(); ++i)
        d += (i ? " L " : "M ") + svg_number(pts[i].first) + " " + svg_number(pts[i].second);
    return d;
}

std::string series_colour(std::size_t i)
{
    static const char* palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9",
                                    "#F0E442", "#000000", "#8C564B", "#7F7F7F", "#BCBD22", "#17BECF"};
    return palette[i % (sizeof palette / sizeof palette[0])];
}

}  // namespace fixdec::app::report

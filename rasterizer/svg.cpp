// SVG output: the drawing as two groups of polylines (conv. §6).
#include <linework/linework.hpp>

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace lw {
namespace {

// A number with at most 3 decimals, trailing zeros trimmed, never "-0";
// locale-independent.
std::string fmt_num(double v) {
    if (!std::isfinite(v)) throw Error("svg: non-finite number in the drawing");
    char buf[400];
    auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    if (res.ec != std::errc()) throw Error("svg: number out of range");
    std::string s(buf, res.ptr);
    // Trim the zeros after the point, then the point itself.
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

// "#rrggbb" in lower case.
std::string fmt_rgb(Color c) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string s = "#";
    for (uint8_t v : {c.r, c.g, c.b}) {
        s += kHex[v >> 4];
        s += kHex[v & 15];
    }
    return s;
}

// The alpha of a colour as an opacity value.
std::string fmt_alpha(Color c) { return fmt_num(c.a / 255.0); }

// The dash array as SVG reads it: empty when the stroke is solid (no
// entries, a negative or non-finite entry, or all zero); odd counts doubled.
std::vector<double> effective_dash(const std::vector<double>& dash) {
    double sum = 0.0;
    for (double v : dash) {
        if (!std::isfinite(v) || v < 0.0) return {};
        sum += v;
    }
    if (!(sum > 0.0) || !std::isfinite(sum)) return {};
    std::vector<double> out = dash;
    if (out.size() % 2 == 1) out.insert(out.end(), dash.begin(), dash.end());
    return out;
}

// The opening tag of one layer group.
std::string group_open(const char* id, Color color, double width,
                       const std::vector<double>& dash) {
    std::string s = "<g id=\"";
    s += id;
    s += "\" fill=\"none\" stroke=\"" + fmt_rgb(color) + "\" stroke-width=\"" + fmt_num(width) +
         "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    // Dashes, when there are any.
    if (!dash.empty()) {
        s += " stroke-dasharray=\"";
        for (size_t i = 0; i < dash.size(); ++i) {
            if (i) s += ' ';
            s += fmt_num(dash[i]);
        }
        s += "\"";
    }
    // Group opacity, so that overlapping strokes of a layer blend as one
    // union, exactly as the PNG does (stroke-opacity would blend each
    // polyline on its own).
    if (color.a != 255) s += " opacity=\"" + fmt_alpha(color) + "\"";
    s += ">\n";
    return s;
}

// One <polyline> element.
void append_polyline(std::string& out, const Polyline& p) {
    out += "<polyline class=\"";
    out += kind_name(p.kind);
    out += "\" points=\"";
    for (size_t i = 0; i < p.points.size(); ++i) {
        if (i) out += ' ';
        out += fmt_num(p.points[i].x);
        out += ',';
        out += fmt_num(p.points[i].y);
    }
    out += "\"/>\n";
}

// One layer: the group and every polyline of that visibility, in order.
void append_layer(std::string& out, const Drawing& d, bool visible, const char* id,
                  Color color, double width, const std::vector<double>& dash) {
    out += group_open(id, color, width, dash);
    for (const Polyline& p : d.lines)
        if (p.visible == visible && p.points.size() >= 2) append_polyline(out, p);
    out += "</g>\n";
}

}  // namespace

std::string svg_document(const Drawing& d, const Style& s) {
    const std::string w = std::to_string(d.camera.width), h = std::to_string(d.camera.height);
    std::string out;
    // Header: size and viewBox in pixels.
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
    out += "<!-- Generator: linework " + std::string(kVersion) + " -->\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w +
           "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
    // Background, unless transparent.
    if (s.background && s.background->a != 0) {
        out += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"" +
               fmt_rgb(*s.background) + "\"";
        if (s.background->a != 255) out += " fill-opacity=\"" + fmt_alpha(*s.background) + "\"";
        out += "/>\n";
    }
    // Hidden layer first, underneath; only when there is something hidden.
    bool any_hidden = false;
    for (const Polyline& p : d.lines) any_hidden = any_hidden || (!p.visible && p.points.size() >= 2);
    if (any_hidden)
        append_layer(out, d, false, "hidden", s.hidden, s.hidden_stroke_px,
                     effective_dash(s.hidden_dash));
    // Visible layer on top, always present.
    append_layer(out, d, true, "visible", s.visible, s.stroke_px, {});
    out += "</svg>\n";
    return out;
}

}  // namespace lw

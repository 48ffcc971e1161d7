// Drawing against drawing (linework diff on JSON or SVG): reading our own
// files back, and a geometric comparison of the polylines by kind and
// visibility that does not care how lines are split into polylines.
#include <linework/linework.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/common.hpp>

#include "drawing_io.hpp"

namespace lw {
namespace {

constexpr double kStep = 0.5;  // sample spacing along every polyline, px

// A segment of one drawing, with its group (2 kind + visible).
struct Seg {
    dvec2 a, b;
    unsigned group;
};

unsigned group_of(const Polyline& p) { return 2u * static_cast<unsigned>(p.kind) + (p.visible ? 1u : 0u); }

double seg_distance(dvec2 p, dvec2 a, dvec2 b) {
    const dvec2 d = b - a, q = p - a;
    const double len2 = d.x * d.x + d.y * d.y;
    double t = len2 > 0.0 ? (q.x * d.x + q.y * d.y) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const dvec2 e = q - d * t;
    return std::sqrt(e.x * e.x + e.y * e.y);
}

// The segments of a drawing in a uniform grid: a cell lists every segment
// that passes within one cell of it, so that every segment within `reach`
// of a point is listed in the point's cell (cell >= 2 reach, segments
// walked in steps of half a cell; indices clamped, which keeps that true).
class SegmentGrid {
public:
    SegmentGrid(const Drawing& d, dvec2 lo, dvec2 hi, double reach) : lo_(lo) {
        cell_ = std::max(2.0 * reach, 2.0);
        // At most about 4M cells, whatever the extent.
        while ((hi.x - lo.x) / cell_ * ((hi.y - lo.y) / cell_) > 4e6) cell_ *= 2.0;
        nx_ = static_cast<int>((hi.x - lo.x) / cell_) + 1;
        ny_ = static_cast<int>((hi.y - lo.y) / cell_) + 1;
        cells_.resize(static_cast<size_t>(nx_) * ny_);
        for (const Polyline& p : d.lines) {
            if (p.points.size() == 1) add(Seg{p.points[0], p.points[0], group_of(p)});
            for (size_t k = 0; k + 1 < p.points.size(); ++k) add(Seg{p.points[k], p.points[k + 1], group_of(p)});
        }
    }

    // Distance from p to the nearest segment of `group`, or `cap` when
    // there is none nearer; stops at the first one within `enough`.
    double nearest(dvec2 p, unsigned group, double enough, double cap) const {
        double best = cap;
        for (uint32_t s : cells_[index(cx(p.x), cy(p.y))]) {
            if (segs_[s].group != group) continue;
            best = std::min(best, seg_distance(p, segs_[s].a, segs_[s].b));
            if (best <= enough) break;
        }
        return best;
    }

private:
    int cx(double x) const { return std::clamp(static_cast<int>(std::floor((x - lo_.x) / cell_)), 0, nx_ - 1); }
    int cy(double y) const { return std::clamp(static_cast<int>(std::floor((y - lo_.y) / cell_)), 0, ny_ - 1); }
    size_t index(int x, int y) const { return static_cast<size_t>(y) * nx_ + x; }

    void add(const Seg& s) {
        const uint32_t id = static_cast<uint32_t>(segs_.size());
        segs_.push_back(s);
        const double len = std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
        const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * cell_))));
        for (int i = 0; i <= n; ++i) {
            const dvec2 q = s.a + (s.b - s.a) * (static_cast<double>(i) / n);
            const int x = cx(q.x), y = cy(q.y);
            for (int yy = std::max(y - 1, 0); yy <= std::min(y + 1, ny_ - 1); ++yy)
                for (int xx = std::max(x - 1, 0); xx <= std::min(x + 1, nx_ - 1); ++xx) {
                    std::vector<uint32_t>& c = cells_[index(xx, yy)];
                    if (c.empty() || c.back() != id) c.push_back(id);
                }
        }
    }

    dvec2 lo_;
    double cell_ = 1.0;
    int nx_ = 1, ny_ = 1;
    std::vector<Seg> segs_;
    std::vector<std::vector<uint32_t>> cells_;
};

// Points every kStep px along a polyline, both ends included.
std::vector<dvec2> samples(const Polyline& p) {
    std::vector<dvec2> out;
    for (size_t k = 0; k + 1 < p.points.size(); ++k) {
        const dvec2 a = p.points[k], b = p.points[k + 1];
        const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / kStep)));
        for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
    }
    if (!p.points.empty()) out.push_back(p.points.back());
    return out;
}

double length(const Polyline& p) {
    double s = 0.0;
    for (size_t k = 0; k + 1 < p.points.size(); ++k)
        s += std::hypot(p.points[k + 1].x - p.points[k].x, p.points[k + 1].y - p.points[k].y);
    return s;
}

// Judges every line of `from` against the segments of `other`; appends
// the lines that are not ok to `issues`.
void judge(const Drawing& from, const SegmentGrid& other, bool in_expected, const LineDiffOptions& opt,
           std::vector<LineIssue>& issues) {
    const double t = opt.tolerance_px, far = opt.tolerance_px * opt.moved_factor;
    for (size_t i = 0; i < from.lines.size(); ++i) {
        const Polyline& p = from.lines[i];
        const std::vector<dvec2> pts = samples(p);
        size_t near = 0, within_far = 0;
        for (dvec2 q : pts) {
            const double dist = other.nearest(q, group_of(p), t, std::nextafter(far, INFINITY));
            near += dist <= t;
            within_far += dist <= far;
        }
        if (pts.empty() || near == pts.size()) continue;
        LineIssue is;
        const double n = static_cast<double>(pts.size());
        if (near * 2 > pts.size()) is.what = LineIssue::What::partial;
        else if (within_far * 2 > pts.size()) is.what = LineIssue::What::moved;
        else is.what = in_expected ? LineIssue::What::missing : LineIssue::What::extra;
        is.in_expected = in_expected;
        is.index = i;
        is.kind = p.kind;
        is.visible = p.visible;
        is.length_px = length(p);
        is.unmatched_px = is.length_px * (n - static_cast<double>(near)) / n;
        is.first = p.points.front();
        issues.push_back(is);
    }
}

}  // namespace

Drawing read_drawing(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error("cannot read " + path);
    return parse_drawing(text.str(), path);
}

Drawing parse_drawing(const std::string& text, const std::string& name) {
    const size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '{') return parse_json_drawing(text, name);
    if (first != std::string::npos && text[first] == '<') return parse_svg_drawing(text, name);
    throw Error(name + ": neither a linework JSON nor an SVG file");
}

LineDiff diff_drawings(const Drawing& expected, const Drawing& actual, const LineDiffOptions& opt) {
    if (!(opt.tolerance_px > 0.0) || !std::isfinite(opt.tolerance_px) || !(opt.moved_factor >= 1.0) ||
        !std::isfinite(opt.moved_factor))
        throw Error("diff: tolerance must be > 0 px and the moved factor >= 1");
    LineDiff r;
    r.size_mismatch = expected.camera.width != actual.camera.width ||
                      expected.camera.height != actual.camera.height;
    // One extent for both grids: every point of either drawing.
    dvec2 lo(0.0), hi(1.0);
    for (const Drawing* d : {&expected, &actual})
        for (const Polyline& p : d->lines)
            for (dvec2 q : p.points) {
                if (!std::isfinite(q.x) || !std::isfinite(q.y)) throw Error("diff: non-finite point");
                lo = glm::min(lo, q), hi = glm::max(hi, q);
            }
    const double reach = opt.tolerance_px * opt.moved_factor;
    const SegmentGrid grid_e(expected, lo, hi, reach), grid_a(actual, lo, hi, reach);
    judge(expected, grid_a, true, opt, r.issues);
    judge(actual, grid_e, false, opt, r.issues);
    // Counts by group, in kind order, visible first.
    for (int k = 0; k < 7; ++k)
        for (bool vis : {true, false}) {
            LineGroup g;
            g.kind = static_cast<EdgeKind>(k);
            g.visible = vis;
            for (const Polyline& p : expected.lines) g.expected += p.kind == g.kind && p.visible == vis;
            for (const Polyline& p : actual.lines) g.actual += p.kind == g.kind && p.visible == vis;
            if (g.expected + g.actual == 0) continue;
            for (const LineIssue& is : r.issues) {
                if (is.kind != g.kind || is.visible != vis) continue;
                using W = LineIssue::What;
                g.missing += is.what == W::missing;
                g.extra += is.what == W::extra;
                (is.in_expected ? g.moved : g.moved_actual) += is.what == W::moved;
                (is.in_expected ? g.partial : g.partial_actual) += is.what == W::partial;
            }
            r.missing += g.missing;
            r.extra += g.extra;
            r.moved += std::max(g.moved, g.moved_actual);
            r.partial += std::max(g.partial, g.partial_actual);
            r.groups.push_back(g);
        }
    return r;
}

}  // namespace lw

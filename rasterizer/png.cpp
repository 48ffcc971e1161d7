// PNG output: our own antialiased stroke rasterizer drawing what the SVG
// says (round caps and joins, dashed hidden layer), encoded with zlib.
//
// A layer (hidden, then visible) is drawn as sublayers, one a style, in
// the SVG's order (sublayers.hpp). A sublayer is the union of capsules: one
// around every drawn piece of every segment (a whole segment when solid,
// each dash's share of it when dashed). Coverage is area coverage by 4x4
// supersampling, samples at ((i+0.5)/4, (j+0.5)/4) in each pixel; a
// pixel's coverage is the fraction of its 16 samples inside ANY capsule of
// the sublayer, kept as a 16-bit mask per pixel. Capsules are
// scan-converted exactly: for each sample row the capsule's cross-section
// is an interval (it is convex), and the samples inside it are set as runs
// of bits.
#include <linework/linework.hpp>

#include "parallel.hpp"
#include "sublayers.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/common.hpp>

#include <zlib.h>

namespace lw {
namespace {

constexpr int kSub = 4;  // samples per pixel along each axis

// One layer's sample masks for the pixel rows [y0, y1) of a w x h image
// (a band: bands are drawn side by side): bit (4*j + i) of a pixel is
// sample (i, j). Drawing sets only samples in the band's rows; a sample's
// value never depends on the band.
struct MaskLayer {
    int w = 0, h = 0;
    int y0 = 0, y1 = 0;
    std::vector<uint16_t> bits;  // (y1 - y0) rows of w
    uint16_t* row(int y) { return bits.data() + static_cast<size_t>(y - y0) * static_cast<size_t>(w); }
};

// A closed interval of x, empty when lo > hi.
struct Span {
    double lo = INFINITY, hi = -INFINITY;
    void add(double a, double b) {
        lo = std::min(lo, a);
        hi = std::max(hi, b);
    }
};

// x-range of the disk (c, r) on the line y = ys.
void disk_span(dvec2 c, double r2, double ys, Span& s) {
    const double dy = ys - c.y, q = r2 - dy * dy;
    if (q < 0.0) return;
    const double half = std::sqrt(q);
    s.add(c.x - half, c.x + half);
}

// The body of a capsule (points whose projection falls on the segment,
// within r of its line) as two x-intervals whose ends are linear in the
// row: x in [lo_k + slope_k y, hi_k + slope_k y], y = ys - a.y, for rows
// y in [ymin, ymax]. Precomputed once, so that a row costs no division.
struct Body {
    bool empty = true;
    double ymin = -INFINITY, ymax = INFINITY;
    double slope[2] = {0.0, 0.0};
    double lo[2] = {-INFINITY, -INFINITY}, hi[2] = {INFINITY, INFINITY};
};

// One constraint m <= coef x + k y <= M (x, y relative to a) of the body:
// an x-interval when coef != 0, else a range of rows.
void body_constraint(Body& b, int i, double coef, double k, double m, double M) {
    if (coef == 0.0) {
        double y0 = m / k, y1 = M / k;  // k != 0: the segment is not a point
        if (y0 > y1) std::swap(y0, y1);
        b.ymin = std::max(b.ymin, y0);
        b.ymax = std::min(b.ymax, y1);
        return;
    }
    b.slope[i] = -k / coef;
    b.lo[i] = m / coef;
    b.hi[i] = M / coef;
    if (coef < 0.0) std::swap(b.lo[i], b.hi[i]);
}

// The body of capsule (a, b, r).
Body make_body(dvec2 a, dvec2 b, double r) {
    Body body;
    const dvec2 d = b - a;
    const double len2 = d.x * d.x + d.y * d.y;
    if (!(len2 > 0.0)) return body;
    const double len = std::sqrt(len2);
    body.empty = false;
    // Along the segment: 0 <= (P - a).d <= |d|^2.
    body_constraint(body, 0, d.x, d.y, 0.0, len2);
    // Across it: |(P - a) x d| <= r |d|.
    body_constraint(body, 1, -d.y, d.x, -r * len, r * len);
    return body;
}

// Adds the body's x-range on row y (relative to a.y), offset by ax.
void body_span(const Body& b, double ax, double y, Span& s) {
    if (b.empty || y < b.ymin || y > b.ymax) return;
    const double lo = std::max(b.lo[0] + b.slope[0] * y, b.lo[1] + b.slope[1] * y);
    const double hi = std::min(b.hi[0] + b.slope[0] * y, b.hi[1] + b.slope[1] * y);
    if (lo <= hi) s.add(ax + lo, ax + hi);
}

// Sets the bits of sample row `sy` (in sample units) for sample columns
// c0..c1 (inclusive, already inside the image).
void fill_run(MaskLayer& m, int sy, int c0, int c1) {
    uint16_t* row = m.row(sy / kSub);
    const int shift = (sy % kSub) * kSub;
    const int p0 = c0 / kSub, p1 = c1 / kSub;
    // Low bits from column c0%4, high bits up to column c1%4.
    const unsigned first = (0xFu << (c0 % kSub)) & 0xFu;
    const unsigned last = 0xFu >> (kSub - 1 - c1 % kSub);
    if (p0 == p1) {
        row[p0] |= static_cast<uint16_t>((first & last) << shift);
        return;
    }
    row[p0] |= static_cast<uint16_t>(first << shift);
    const uint16_t full = static_cast<uint16_t>(0xFu << shift);
    for (int p = p0 + 1; p < p1; ++p) row[p] |= full;
    row[p1] |= static_cast<uint16_t>(last << shift);
}

// ceil(v) clamped to [lo, hi + 1] (hi + 1: nothing; also for NaN), lo >= 0.
// Integer arithmetic: std::ceil is a library call on baseline x86-64.
int ceil_clamped(double v, int lo, int hi) {
    if (v != v || v > hi) return hi + 1;
    if (v <= lo) return lo;
    const int i = static_cast<int>(v);
    return i < v ? i + 1 : i;
}

// floor(v) clamped to [lo - 1, hi] (lo - 1: nothing; also for NaN), lo >= 0.
int floor_clamped(double v, int lo, int hi) {
    if (v != v || v < lo) return lo - 1;
    if (v >= hi) return hi;
    return static_cast<int>(v);
}

// Sets every sample within r of segment ab. a and b must be moderate
// (clipped near the image) so that the arithmetic stays exact enough.
void draw_capsule(MaskLayer& m, dvec2 a, dvec2 b, double r) {
    const int max_col = m.w * kSub - 1, min_row = m.y0 * kSub, max_row = m.y1 * kSub - 1;
    // Sample rows the capsule can reach in the band: (sy + 0.5)/4 in [ymin, ymax].
    const double ymin = std::min(a.y, b.y) - r, ymax = std::max(a.y, b.y) + r;
    const int r0 = ceil_clamped(ymin * kSub - 0.5, min_row, max_row);
    const int r1 = floor_clamped(ymax * kSub - 0.5, min_row, max_row);
    if (r0 > r1) return;
    const Body body = make_body(a, b, r);
    const double r2 = r * r;
    for (int sy = r0; sy <= r1; ++sy) {
        const double ys = (sy + 0.5) / kSub;
        // Cross-section: union of the two end disks and the body.
        Span s;
        disk_span(a, r2, ys, s);
        disk_span(b, r2, ys, s);
        body_span(body, a.x, ys - a.y, s);
        // Sample columns with (sx + 0.5)/4 in [lo, hi], clipped.
        const int c0 = ceil_clamped(s.lo * kSub - 0.5, 0, max_col);
        const int c1 = floor_clamped(s.hi * kSub - 0.5, 0, max_col);
        if (c0 <= c1) fill_run(m, sy, c0, c1);
    }
}

// Liang-Barsky: the parameter range [t0, t1] of a + t (b - a) inside the
// rectangle [lo, hi]; false when the segment misses it.
bool clip_segment(dvec2 a, dvec2 b, dvec2 lo, dvec2 hi, double& t0, double& t1) {
    const dvec2 d = b - a;
    if (!std::isfinite(d.x) || !std::isfinite(d.y)) return false;
    t0 = 0.0;
    t1 = 1.0;
    const double p[4] = {-d.x, d.x, -d.y, d.y};
    const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
    }
    return t0 <= t1;
}

// What one layer draws: the stroke radius and its dashes (empty: solid).
struct Pen {
    double r = 0.0;
    std::vector<double> dash;
    double period = 0.0;
};

// A dashed piece needing more dashes than this is drawn solid: its period
// is then far below a sample spacing (or the input is absurd), and the
// round caps close the gaps anyway.
constexpr double kMaxDashes = 1e5;

// Draws the dashes of the straight piece p0 p1, along which the pattern
// stands at arc length `phase` (from the polyline's first point) at p0.
void draw_dashed_piece(MaskLayer& m, dvec2 p0, dvec2 p1, double phase, const Pen& pen) {
    const double len = std::hypot(p1.x - p0.x, p1.y - p0.y);
    if (len / pen.period > kMaxDashes) {
        draw_capsule(m, p0, p1, pen.r);
        return;
    }
    const dvec2 dir = len > 0.0 ? (p1 - p0) / len : dvec2(0.0);
    // Where the pattern stands at p0: entry i, `rem` of it left.
    double q = std::fmod(phase, pen.period);
    if (!std::isfinite(q)) q = 0.0;
    size_t i = 0;
    while (i + 1 < pen.dash.size() && q > pen.dash[i]) q -= pen.dash[i++];
    double rem = std::max(pen.dash[i] - q, 0.0);
    // Walk the pattern along the piece; even entries are dashes.
    for (double pos = 0.0; pos <= len;) {
        if (i % 2 == 0) draw_capsule(m, p0 + dir * pos, p0 + dir * std::min(pos + rem, len), pen.r);
        pos += rem;
        i = (i + 1) % pen.dash.size();
        rem = pen.dash[i];
    }
}

// Draws one polyline: a capsule per (clipped) segment or per dash piece.
// The dash pattern runs on across vertices, from the first point.
void draw_polyline(MaskLayer& m, const std::vector<dvec2>& pts, const Pen& pen) {
    // Pieces further than r outside the image cannot touch it.
    const double margin = pen.r + 1.0;
    const dvec2 lo(-margin), hi(m.w + margin, m.h + margin);
    double s = 0.0;  // arc length at the start of the current segment
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
        const dvec2 a = pts[k], b = pts[k + 1];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        double t0 = 0.0, t1 = 1.0;
        if (clip_segment(a, b, lo, hi, t0, t1)) {
            // The part near the image, clamped into the rectangle against
            // rounding (and against nonsense from enormous coordinates).
            const dvec2 p0 = glm::clamp(a + (b - a) * t0, lo, hi);
            const dvec2 p1 = glm::clamp(a + (b - a) * t1, lo, hi);
            if (pen.dash.empty()) draw_capsule(m, p0, p1, pen.r);
            else draw_dashed_piece(m, p0, p1, s + t0 * len, pen);
        }
        s += len;
    }
}

// Rounds a channel value to the nearest byte.
uint8_t to_byte(double v) {
    return static_cast<uint8_t>(std::clamp(v + 0.5, 0.0, 255.0));
}

// Number of samples set in a mask (portable: no popcnt instruction needed).
int sample_count(uint16_t bits) {
    unsigned v = bits;
    v = v - ((v >> 1) & 0x5555u);
    v = (v & 0x3333u) + ((v >> 2) & 0x3333u);
    v = (v + (v >> 4)) & 0x0F0Fu;
    return static_cast<int>((v + (v >> 8)) & 0x1Fu);
}

// Composites a colour with coverage mask/16 over straight-alpha RGBA8 (the
// mask's band of it).
void composite(std::vector<uint8_t>& rgba, const MaskLayer& m, Color c) {
    const double cs[3] = {double(c.r), double(c.g), double(c.b)};
    // Source alpha per sample count: colour alpha times coverage.
    double alpha[kSub * kSub + 1];
    for (int n = 0; n <= kSub * kSub; ++n) alpha[n] = (c.a / 255.0) * (n / 16.0);
    const size_t first = static_cast<size_t>(m.y0) * static_cast<size_t>(m.w);
    for (size_t p = 0; p < m.bits.size(); ++p) {
        if (!m.bits[p]) continue;
        uint8_t* px = &rgba[(first + p) * 4];
        const double as = alpha[sample_count(m.bits[p])];
        const double ad = px[3] / 255.0;
        const double ao = as + ad * (1.0 - as);
        if (ao <= 0.0) continue;
        // Source-over in premultiplied terms, back to straight alpha.
        const double inv = 1.0 / ao, keep = ad * (1.0 - as);
        for (int ch = 0; ch < 3; ++ch) px[ch] = to_byte((cs[ch] * as + px[ch] * keep) * inv);
        px[3] = to_byte(ao * 255.0);
    }
}

// Composites a straight-alpha image of the picture's size over the
// picture, source-over (Style::shade).
void draw_shade(std::vector<uint8_t>& rgba, int w, int h, const Image& shade) {
    if (shade.width != w || shade.height != h || shade.rgba.size() != rgba.size())
        throw Error("png: shade image is " + std::to_string(shade.width) + "x" + std::to_string(shade.height) +
                    ", the drawing " + std::to_string(w) + "x" + std::to_string(h));
    for (size_t p = 0; p < rgba.size(); p += 4) {
        const uint8_t* src = &shade.rgba[p];
        uint8_t* px = &rgba[p];
        if (src[3] == 0) continue;
        const double as = src[3] / 255.0, ad = px[3] / 255.0, ao = as + ad * (1.0 - as);
        const double inv = 1.0 / ao, keep = ad * (1.0 - as);
        for (int ch = 0; ch < 3; ++ch) px[ch] = to_byte((src[ch] * as + px[ch] * keep) * inv);
        px[3] = to_byte(ao * 255.0);
    }
}

// Rasterizes and composites the polylines of one visibility, sublayer by
// sublayer (the same sublayers, in the same order, as the SVG's groups).
void draw_layer(std::vector<uint8_t>& rgba, MaskLayer& m, const Drawing& d, bool visible,
                const Style& s) {
    // On paper the style's lengths are mm: in pixels, divided by mm per pixel.
    const double px_per_unit = s.paper ? 1.0 / fit_to_paper(*s.paper, d.camera.width, d.camera.height).mm_per_px : 1.0;
    for (const Sublayer& sub : sublayers(s, visible)) {
        Pen pen;
        pen.dash = effective_dash(sub.dash);
        for (double& v : pen.dash) pen.period += (v *= px_per_unit);
        pen.r = sub.width * px_per_unit / 2.0;
        if (!(pen.r > 0.0) || !std::isfinite(pen.r) || sub.color.a == 0) continue;
        std::fill(m.bits.begin(), m.bits.end(), uint16_t{0});
        bool any = false;
        for (const Polyline& p : d.lines) {
            if (p.visible != visible || p.points.size() < 2 || !sub.has(p.kind)) continue;
            draw_polyline(m, p.points, pen);
            any = true;
        }
        if (any) composite(rgba, m, sub.color);
    }
}

// One PNG chunk: length, type, data, CRC of type and data.
void put_chunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t n) {
    auto be32 = [&](uint32_t v) { for (int k = 3; k >= 0; --k) out.push_back(uint8_t(v >> (8 * k))); };
    be32(uint32_t(n));
    const size_t at = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + n);
    be32(uint32_t(crc32(0L, out.data() + at, uInt(n + 4))));
}

// The PNG colour type that holds every pixel of an RGBA8 image exactly,
// with the fewest bytes a pixel: grey (R = G = B everywhere) or not, with
// alpha (some pixel not opaque) or without. A line drawing on a white
// background is grey: a quarter of the bytes to filter and deflate.
struct Layout {
    uint8_t color_type;  // 0 grey, 4 grey + alpha, 2 RGB, 6 RGBA
    int channels;        // bytes a pixel
};
Layout smallest_layout(const std::vector<uint8_t>& rgba, int threads) {
    constexpr size_t kPixels = size_t(1) << 16;
    const size_t n = rgba.size() / 4, chunks = (n + kPixels - 1) / kPixels;
    std::vector<uint8_t> colour(chunks, 0), translucent(chunks, 0);
    parallel_chunks(n, threads, kPixels, [&](int, size_t k, size_t lo, size_t hi) {
        unsigned c = 0, a = 255;  // (a loop without branches, which vectorizes)
        for (size_t i = lo; i < hi; ++i) {
            const uint8_t* p = rgba.data() + 4 * i;
            c |= unsigned(p[0] ^ p[1]) | unsigned(p[1] ^ p[2]);
            a &= p[3];
        }
        colour[k] = c != 0;
        translucent[k] = a != 255;
    });
    const bool grey = std::find(colour.begin(), colour.end(), 1) == colour.end();
    const bool opaque = std::find(translucent.begin(), translucent.end(), 1) == translucent.end();
    if (grey) return opaque ? Layout{0, 1} : Layout{4, 2};
    return opaque ? Layout{2, 3} : Layout{6, 4};
}

// One row in the layout, filtered with "Up" (src - up; up null: "None"):
// the channels kept of each RGBA pixel, in order.
template <int C>
void filter_row(uint8_t* __restrict out, const uint8_t* __restrict src, const uint8_t* __restrict up, size_t w) {
    constexpr int keep[4][4] = {{0}, {0, 3}, {0, 1, 2}, {0, 1, 2, 3}};  // grey: R; grey + alpha: R, A
    if (!up) {
        for (size_t x = 0; x < w; ++x)
            for (int c = 0; c < C; ++c) out[C * x + size_t(c)] = src[4 * x + size_t(keep[C - 1][c])];
        return;
    }
    for (size_t x = 0; x < w; ++x)
        for (int c = 0; c < C; ++c)
            out[C * x + size_t(c)] = uint8_t(src[4 * x + size_t(keep[C - 1][c])] - up[4 * x + size_t(keep[C - 1][c])]);
}

// RGBA8 to PNG in the smallest exact layout: every row filtered with "Up"
// (the first with "None"), then deflated at zlib's level 3 in pieces of 64
// rows side by side: each piece a raw deflate stream of its own (closed by
// a sync flush, the last one final), the pieces in order one zlib stream
// with the whole's Adler-32. The pieces depend on the height alone: the
// same bytes for the same pixels on any number of workers.
std::vector<uint8_t> encode_rgba(const std::vector<uint8_t>& rgba, int w, int h, int threads) {
    const Layout layout = smallest_layout(rgba, threads);
    const size_t stride = size_t(w) * 4, row_bytes = size_t(w) * size_t(layout.channels) + 1;
    constexpr size_t kRows = 64;
    const size_t pieces = (size_t(h) + kRows - 1) / kRows;
    std::vector<std::vector<uint8_t>> z(pieces);
    std::vector<uLong> adler(pieces), length(pieces);
    parallel_chunks(size_t(h), threads, kRows, [&](int, size_t k, size_t y0, size_t y1) {
        std::vector<uint8_t> raw((y1 - y0) * row_bytes);
        for (size_t y = y0; y < y1; ++y) {
            uint8_t* row = raw.data() + (y - y0) * row_bytes;
            const uint8_t* src = rgba.data() + y * stride;
            const uint8_t* up = y == 0 ? nullptr : src - stride;
            row[0] = y == 0 ? 0 : 2;
            switch (layout.channels) {
                case 1: filter_row<1>(row + 1, src, up, size_t(w)); break;
                case 2: filter_row<2>(row + 1, src, up, size_t(w)); break;
                case 3: filter_row<3>(row + 1, src, up, size_t(w)); break;
                default: filter_row<4>(row + 1, src, up, size_t(w)); break;
            }
        }
        length[k] = uLong(raw.size());
        adler[k] = adler32(adler32(0L, Z_NULL, 0), raw.data(), uInt(raw.size()));
        z_stream st{};
        if (deflateInit2(&st, 3, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw Error("png: compression failed");
        z[k].resize(deflateBound(&st, uLong(raw.size())) + 16);  // (and the sync flush's empty block)
        st.next_in = raw.data();
        st.avail_in = uInt(raw.size());
        st.next_out = z[k].data();
        st.avail_out = uInt(z[k].size());
        const bool last = k + 1 == pieces;
        const int rc = deflate(&st, last ? Z_FINISH : Z_SYNC_FLUSH);
        const bool done = last ? rc == Z_STREAM_END : rc == Z_OK && st.avail_in == 0 && st.avail_out > 0;
        z[k].resize(st.total_out);
        deflateEnd(&st);
        if (!done) throw Error("png: compression failed");
    });
    std::vector<uint8_t> idat = {0x78, 0x5e};  // zlib header: deflate, 32 KiB window, level 2-5, no dictionary
    uLong sum = adler[0];
    for (size_t k = 0; k < pieces; ++k) {
        idat.insert(idat.end(), z[k].begin(), z[k].end());
        if (k > 0) sum = adler32_combine(sum, adler[k], z_off_t(length[k]));
    }
    for (int b = 3; b >= 0; --b) idat.push_back(uint8_t(sum >> (8 * b)));
    std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const uint8_t ihdr[13] = {uint8_t(w >> 24), uint8_t(w >> 16), uint8_t(w >> 8), uint8_t(w),
                              uint8_t(h >> 24), uint8_t(h >> 16), uint8_t(h >> 8), uint8_t(h),
                              8, layout.color_type, 0, 0, 0};  // 8 bits, the layout, deflate, adaptive filters, no interlace
    put_chunk(out, "IHDR", ihdr, sizeof ihdr);
    put_chunk(out, "IDAT", idat.data(), idat.size());
    put_chunk(out, "IEND", nullptr, 0);
    return out;
}

// The --annotate layers (annotate.cpp): each group one union of its lines and dots.
void draw_overlays(std::vector<uint8_t>& rgba, MaskLayer& m, const std::vector<OverlayLayer>& overlays) {
    for (const OverlayLayer& layer : overlays)
        for (const OverlayGroup& g : layer.groups) {
            if (g.lines.empty() && g.dots.empty()) continue;
            std::fill(m.bits.begin(), m.bits.end(), uint16_t{0});
            for (const auto& line : g.lines) draw_polyline(m, line, Pen{g.width_px / 2.0, {}, 0.0});
            for (dvec2 p : g.dots)
                if (p.x > -g.dot_px && p.y > -g.dot_px && p.x < m.w + g.dot_px && p.y < m.h + g.dot_px)
                    draw_capsule(m, p, p, g.dot_px / 2.0);
            composite(rgba, m, g.color);
        }
}

}  // namespace

std::vector<uint8_t> png_image(const Drawing& d, const Style& s) { return png_image(d, s, {}); }

std::vector<uint8_t> png_image(const Drawing& d, const Style& s, const std::vector<OverlayLayer>& overlays, int threads) {
    const int w = d.camera.width, h = d.camera.height;
    // Sizes zlib (one call) and the sample grid can handle.
    if (w <= 0 || h <= 0 || (static_cast<long long>(w) * 4 + 1) * h > INT_MAX / 2)
        throw Error("png: invalid image size " + std::to_string(w) + "x" + std::to_string(h));
    // Background, or transparent black.
    std::vector<uint8_t> rgba(static_cast<size_t>(w) * h * 4, 0);
    if (s.background && s.background->a != 0) {
        const uint8_t px[4] = {s.background->r, s.background->g, s.background->b, s.background->a};
        for (size_t p = 0; p < 4; ++p) rgba[p] = px[p];
        for (size_t done = 4; done < rgba.size(); done *= 2)  // (doubling copies: memcpy speed)
            std::memcpy(rgba.data() + done, rgba.data(), std::min(done, rgba.size() - done));
    }
    if (s.shade) draw_shade(rgba, w, h, *s.shade);  // --shade: the faces over the background
    // Hidden layer (dashed) underneath, then the visible layer, then the
    // overlays: in bands of rows side by side, each band all of them.
    constexpr size_t kBand = 128;
    parallel_chunks(size_t(h), threads, kBand, [&](int, size_t, size_t y0, size_t y1) {
        MaskLayer m{w, h, int(y0), int(y1), std::vector<uint16_t>((y1 - y0) * size_t(w))};
        draw_layer(rgba, m, d, false, s);
        draw_layer(rgba, m, d, true, s);
        draw_overlays(rgba, m, overlays);
    });
    return encode_rgba(rgba, w, h, threads);
}

std::vector<uint8_t> encode_png(const Image& img, int threads) {
    if (img.width <= 0 || img.height <= 0 ||
        (static_cast<long long>(img.width) * 4 + 1) * img.height > INT_MAX / 2 ||
        img.rgba.size() != static_cast<size_t>(img.width) * img.height * 4)
        throw Error("png: invalid image " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                    " with " + std::to_string(img.rgba.size()) + " bytes");
    return encode_rgba(img.rgba, img.width, img.height, threads);
}

}  // namespace lw

// PNG against PNG (linework diff): decoding with stb_image, and a
// per-pixel perceptual comparison after pixelmatch's method (YIQ colour
// distance, antialiasing detection by neighbour brightness).
#include <linework/linework.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

// The one stb_image implementation of the project (the tests use
// lw::decode_png). Static, so it cannot clash with a user's own copy.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#endif
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace lw {
namespace {

// 35215: the largest possible YIQ delta (pixelmatch), so that d is in [0, 1].
constexpr double kMaxDelta = 35215.0;

// A pixel's colour blended over white, as doubles.
struct Rgb {
    double r, g, b;
};
Rgb over_white(const uint8_t* p) {
    if (p[3] == 255) return {double(p[0]), double(p[1]), double(p[2])};
    const double a = p[3] / 255.0;
    return {255.0 + (p[0] - 255.0) * a, 255.0 + (p[1] - 255.0) * a, 255.0 + (p[2] - 255.0) * a};
}
double luma(Rgb c) { return c.r * 0.29889531 + c.g * 0.58662247 + c.b * 0.11448223; }
double in_phase(Rgb c) { return c.r * 0.59597799 - c.g * 0.27417610 - c.b * 0.32180189; }
double quadrature(Rgb c) { return c.r * 0.21147017 - c.g * 0.52261711 + c.b * 0.31114694; }

bool same(const uint8_t* a, const uint8_t* b) { return std::memcmp(a, b, 4) == 0; }

// Squared YIQ distance of two pixels (0 for equal bytes).
double yiq_delta(const uint8_t* a, const uint8_t* b) {
    if (same(a, b)) return 0.0;
    const Rgb p = over_white(a), q = over_white(b);
    const double y = luma(p) - luma(q), i = in_phase(p) - in_phase(q), k = quadrature(p) - quadrature(q);
    return 0.5053 * y * y + 0.299 * i * i + 0.1957 * k * k;
}

// Brightness difference a - b (0 for equal bytes).
double luma_delta(const uint8_t* a, const uint8_t* b) {
    return same(a, b) ? 0.0 : luma(over_white(a)) - luma(over_white(b));
}

// One image with bounds-clamped neighbourhoods.
struct View {
    const Image& img;
    const uint8_t* at(int x, int y) const {
        return img.rgba.data() + (static_cast<size_t>(y) * img.width + x) * 4;
    }
    int x0(int x) const { return std::max(x - 1, 0); }
    int x2(int x) const { return std::min(x + 1, img.width - 1); }
    int y0(int y) const { return std::max(y - 1, 0); }
    int y2(int y) const { return std::min(y + 1, img.height - 1); }
    // On the border a missing neighbour counts as one equal one (pixelmatch).
    int border(int x, int y) const {
        return x == 0 || y == 0 || x == img.width - 1 || y == img.height - 1 ? 1 : 0;
    }
};

// Three or more of the 8 neighbours of (x, y) have exactly its colour.
bool many_siblings(const View& v, int x, int y) {
    int equal = v.border(x, y);
    for (int yy = v.y0(y); yy <= v.y2(y); ++yy)
        for (int xx = v.x0(x); xx <= v.x2(x); ++xx)
            if ((xx != x || yy != y) && same(v.at(x, y), v.at(xx, yy)) && ++equal > 2) return true;
    return false;
}

// (x, y) of `v` looks like antialiasing: at most two equal neighbours, a
// darker and a brighter one, and the darkest or the brightest of them is
// inside a flat area in both images (after Vysniauskas 2009, as pixelmatch).
bool antialiased(const View& v, const View& other, int x, int y) {
    int equal = v.border(x, y);
    double lo = 0.0, hi = 0.0;
    int lx = 0, ly = 0, hx = 0, hy = 0;
    for (int yy = v.y0(y); yy <= v.y2(y); ++yy)
        for (int xx = v.x0(x); xx <= v.x2(x); ++xx) {
            if (xx == x && yy == y) continue;
            const double dl = luma_delta(v.at(x, y), v.at(xx, yy));
            if (dl == 0.0) {
                if (++equal > 2) return false;
            } else if (dl < lo) {
                lo = dl, lx = xx, ly = yy;
            } else if (dl > hi) {
                hi = dl, hx = xx, hy = yy;
            }
        }
    if (lo == 0.0 || hi == 0.0) return false;
    return (many_siblings(v, lx, ly) && many_siblings(other, lx, ly)) ||
           (many_siblings(v, hx, hy) && many_siblings(other, hx, hy));
}

// Some pixel of `in` at most `radius` away from (x, y) has a colour within
// `limit` (squared YIQ) of `px`.
bool near_match(const View& in, const uint8_t* px, int x, int y, double radius, double limit) {
    const int r = static_cast<int>(radius);
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (dx * dx + dy * dy > radius * radius || xx < 0 || yy < 0 || xx >= in.img.width ||
                yy >= in.img.height)
                continue;
            if (yiq_delta(px, in.at(xx, yy)) <= limit) return true;
        }
    return false;
}

// The most frequent pixel value (bytes as one word) of an image.
uint32_t background_of(const Image& img) {
    const size_t n = static_cast<size_t>(img.width) * img.height;
    std::vector<uint32_t> px(n);
    std::memcpy(px.data(), img.rgba.data(), n * 4);
    // Usually the first pixel's colour covers most of a drawing.
    if (std::count(px.begin(), px.end(), px[0]) * 2 > static_cast<std::ptrdiff_t>(n)) return px[0];
    std::sort(px.begin(), px.end());
    uint32_t best = px[0];
    size_t best_n = 0;
    for (size_t i = 0; i < n;) {
        size_t j = i;
        while (j < n && px[j] == px[i]) ++j;
        if (j - i > best_n) best = px[i], best_n = j - i;
        i = j;
    }
    return best;
}

void put(Image& img, size_t p, uint8_t r, uint8_t g, uint8_t b) {
    uint8_t* o = &img.rgba[p * 4];
    o[0] = r, o[1] = g, o[2] = b, o[3] = 255;
}

}  // namespace

Image decode_png(const std::vector<uint8_t>& bytes, const std::string& name) {
    Image img;
    int channels = 0;
    if (bytes.size() > static_cast<size_t>(INT32_MAX)) throw Error(name + ": file too large");
    unsigned char* data = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()),
                                                &img.width, &img.height, &channels, 4);
    if (!data) throw Error(name + ": not a readable PNG (" + stbi_failure_reason() + ")");
    img.rgba.assign(data, data + static_cast<size_t>(img.width) * img.height * 4);
    stbi_image_free(data);
    return img;
}

Image read_png(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read " + path);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw Error("cannot read " + path);
    return decode_png(bytes, path);
}

ImageDiff diff_images(const Image& expected, const Image& actual, const ImageDiffOptions& opt) {
    ImageDiff r;
    r.width = expected.width, r.height = expected.height;
    r.actual_width = actual.width, r.actual_height = actual.height;
    for (const Image* im : {&expected, &actual})
        if (im->width <= 0 || im->height <= 0 ||
            im->rgba.size() != static_cast<size_t>(im->width) * im->height * 4)
            throw Error("diff: malformed image");
    if (!(opt.threshold >= 0.0 && opt.threshold <= 1.0) || !(opt.tolerance_px >= 0.0 && opt.tolerance_px <= 64.0))
        throw Error("diff: threshold must be in [0, 1] and tolerance in [0, 64] px");
    if (expected.width != actual.width || expected.height != actual.height) {
        r.size_mismatch = true;
        return r;
    }
    const View e{expected}, a{actual};
    const int w = expected.width, h = expected.height;
    const double limit = kMaxDelta * opt.threshold * opt.threshold;
    const uint32_t bg = background_of(expected);
    const uint8_t* bgp = reinterpret_cast<const uint8_t*>(&bg);
    r.image = Image{w, h, std::vector<uint8_t>(expected.rgba.size())};
    std::vector<float> dist;
    double sum = 0.0;
    r.x0 = w, r.y0 = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t p = static_cast<size_t>(y) * w + x;
            const uint8_t *pe = e.at(x, y), *pa = a.at(x, y);
            // Statistics over the pixels that look drawn in either image
            // (transparent and white look the same, both over white).
            const double delta = yiq_delta(pe, pa);
            if (yiq_delta(pe, bgp) > 0.0 || yiq_delta(pa, bgp) > 0.0) {
                const double d = std::sqrt(delta / kMaxDelta);
                dist.push_back(static_cast<float>(d));
                sum += d;
                r.max = std::max(r.max, d);
            }
            // Classification.
            if (delta <= limit) {
                const uint8_t v = static_cast<uint8_t>(
                    std::clamp(255.0 + (luma({double(pe[0]), double(pe[1]), double(pe[2])}) - 255.0) * 0.1 * pe[3] / 255.0,
                               0.0, 255.0) + 0.5);
                put(r.image, p, v, v, v);
            } else if (!opt.include_aa && (antialiased(e, a, x, y) || antialiased(a, e, x, y))) {
                ++r.antialiased;
                put(r.image, p, 255, 255, 0);
            } else if (opt.tolerance_px >= 1.0 && near_match(a, pe, x, y, opt.tolerance_px, limit) &&
                       near_match(e, pa, x, y, opt.tolerance_px, limit)) {
                ++r.forgiven;
                put(r.image, p, 255, 160, 0);
            } else {
                ++r.different;
                put(r.image, p, 255, 0, 0);
                r.x0 = std::min(r.x0, x), r.y0 = std::min(r.y0, y);
                r.x1 = std::max(r.x1, x + 1), r.y1 = std::max(r.y1, y + 1);
            }
        }
    if (r.different == 0) r.x0 = r.y0 = 0;
    r.ink = dist.size();
    if (!dist.empty()) {
        r.mean = sum / static_cast<double>(dist.size());
        const size_t k = std::min(dist.size() - 1, static_cast<size_t>(std::ceil(0.99 * dist.size())) - 1);
        std::nth_element(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(k), dist.end());
        r.p99 = dist[k];
    }
    return r;
}

}  // namespace lw

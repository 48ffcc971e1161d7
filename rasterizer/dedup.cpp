// No stroke drawn twice: where drawn lines coincide in the image (two parts
// sharing a face, duplicated triangles, a hidden edge right behind a
// visible one in an orthographic view), the drawing keeps one.
#include "dedup.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <bit>

#include <glm/geometric.hpp>

namespace lw {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-3;          // px: the SVG's resolution
constexpr double kAngleBin = 2e-5;     // rad
constexpr double kOffsetBin = 1e-2;    // px

// A straight piece of a line: its ends, unit direction, angle in [0, pi)
// and offset rho = n.p of its carrier line (n the left normal).
struct Piece {
    dvec2 a, b, u;
    double theta, rho;
    size_t line;
};

Piece make_piece(dvec2 a, dvec2 b, size_t line) {
    dvec2 u = glm::normalize(b - a);
    if (u.y < 0 || (u.y == 0 && u.x < 0)) u = -u;  // direction up to sign: angle in [0, pi)
    const double theta = std::atan2(u.y, u.x);
    return {a, b, u, theta >= kPi ? 0.0 : theta, -u.y * a.x + u.x * a.y, line};
}

// Visible before hidden (a lower occlusion level first), then the kinds in
// the table's order (conv. 4), then edge id.
bool first_priority(const Polyline& p, const Polyline& q) {
    if (p.visible != q.visible) return p.visible;
    if (p.level != q.level) return p.level < q.level;
    if (p.kind != q.kind) return p.kind < q.kind;
    return p.edge < q.edge;
}

uint64_t key(int64_t t, int64_t r) { return (uint64_t(t) << 32) ^ uint64_t(uint32_t(r)); }

// (angle bin, offset bin) -> the kept pieces in it, in the order kept: an
// open-addressing table of bins, each a list threaded through `next` (no
// allocation a bin or a piece).
struct Bins {
    static constexpr uint32_t kNone = 0xffffffffu;
    struct Slot {
        uint64_t key = 0;
        uint32_t first = kNone, last = kNone;  // first == kNone: empty
    };
    std::vector<Slot> slots;
    std::vector<uint32_t> next;  // per kept piece: the next in its bin
    size_t used = 0;             // bins
    explicit Bins(size_t pieces) : slots(std::bit_ceil(std::max<size_t>(2 * pieces, 16))) {}
    size_t find_slot(uint64_t k) const {
        const size_t mask = slots.size() - 1;
        size_t i = size_t((k * 0x9E3779B97F4A7C15ull) >> 20) & mask;
        while (slots[i].first != kNone && slots[i].key != k) i = (i + 1) & mask;
        return i;
    }
    uint32_t first(uint64_t k) const { return slots[find_slot(k)].first; }
    void add(uint64_t k, uint32_t piece) {  // pieces are added as 0, 1, 2, ...
        next.push_back(kNone);
        if (2 * (used + 1) > slots.size()) grow();  // at most half full
        Slot& s = slots[find_slot(k)];
        if (s.first == kNone) s = {k, piece, piece}, ++used;
        else next[s.last] = piece, s.last = piece;
    }
    void grow() {
        std::vector<Slot> old(slots.size() * 2);
        old.swap(slots);
        for (const Slot& s : old)
            if (s.first != kNone) slots[find_slot(s.key)] = s;
    }
};

}  // namespace

size_t drop_duplicate_strokes(std::vector<Polyline>& lines) {
    // Each line's pieces, each a candidate to be covered by pieces kept before it.
    std::vector<size_t> order(lines.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return first_priority(lines[i], lines[j]); });
    std::vector<Piece> kept;
    size_t pieces = 0;  // about as many are kept as there are segments
    for (const Polyline& line : lines) pieces += line.points.size();
    Bins bins(pieces);
    std::vector<std::vector<std::pair<double, double>>> keep_of(lines.size());  // per line: its kept parameter runs
    size_t dropped = 0;
    std::vector<std::pair<double, double>> cover;
    for (size_t li : order) {
        const Polyline& line = lines[li];
        const size_t m = line.points.size();
        std::vector<std::pair<double, double>>& runs = keep_of[li];  // in arc parameter along the polyline
        double s0 = 0.0;
        for (size_t k = 0; k + 1 < m; ++k) {
            const dvec2 a = line.points[k], b = line.points[k + 1];
            const double len = glm::length(b - a);
            if (!(len > 0.0)) continue;
            const Piece P = make_piece(a, b, li);
            // Coverage of P by kept pieces on the same carrier line, as [t0, t1] in [0, len].
            cover.clear();
            const int64_t tb = int64_t(std::floor(P.theta / kAngleBin)), rb = int64_t(std::floor(P.rho / kOffsetBin));
            const int64_t n_theta = int64_t(std::ceil(kPi / kAngleBin));
            for (int64_t dt = -1; dt <= 1; ++dt)
                for (int64_t dr = -1; dr <= 1; ++dr) {
                    int64_t t = tb + dt, r = rb + dr;
                    if (t < 0 || t >= n_theta) {  // angles near 0 and pi are one line, with rho of opposite sign
                        t = (t + n_theta) % n_theta;
                        r = int64_t(std::floor(-P.rho / kOffsetBin)) + dr;
                    }
                    for (uint32_t q = bins.first(key(t, r)); q != Bins::kNone; q = bins.next[q]) {
                        const Piece& Q = kept[q];
                        // Both of Q's ends on P's line, within the tolerance.
                        const dvec2 n{-P.u.y, P.u.x};
                        if (std::abs(glm::dot(Q.a - a, n)) > kTol || std::abs(glm::dot(Q.b - a, n)) > kTol) continue;
                        const dvec2 d = (b - a) / len;
                        double t0 = glm::dot(Q.a - a, d), t1 = glm::dot(Q.b - a, d);
                        if (t0 > t1) std::swap(t0, t1);
                        t0 = std::max(t0, 0.0), t1 = std::min(t1, len);
                        if (t1 - t0 > kTol) cover.push_back({t0, t1});
                    }
                }
            // The uncovered runs of P are kept, and become kept pieces themselves.
            std::sort(cover.begin(), cover.end());
            double at = 0.0;
            auto keep = [&](double t0, double t1) {
                if (t1 - t0 < kTol) return;
                runs.push_back({s0 + t0, s0 + t1});
                const dvec2 d = (b - a) / len;
                const Piece K = make_piece(a + t0 * d, a + t1 * d, li);
                kept.push_back(K);
                bins.add(key(int64_t(std::floor(K.theta / kAngleBin)), int64_t(std::floor(K.rho / kOffsetBin))),
                         uint32_t(kept.size() - 1));
            };
            for (const auto& [c0, c1] : cover) {
                if (c0 > at) keep(at, c0);
                at = std::max(at, c1);
            }
            if (len > at) keep(at, len);
            s0 += len;
        }
    }
    // The lines rebuilt from their kept runs, in their original order.
    std::vector<Polyline> out;
    out.reserve(lines.size());
    for (size_t li = 0; li < lines.size(); ++li) {
        const Polyline& line = lines[li];
        std::vector<std::pair<double, double>>& runs = keep_of[li];
        std::sort(runs.begin(), runs.end());
        // Adjacent runs (across the polyline's corners) join again.
        std::vector<std::pair<double, double>> joined;
        for (const auto& r : runs)
            if (!joined.empty() && r.first <= joined.back().second + 1e-12) joined.back().second = r.second;
            else joined.push_back(r);
        double total = 0.0;
        for (size_t k = 0; k + 1 < line.points.size(); ++k) total += glm::length(line.points[k + 1] - line.points[k]);
        if (joined.size() == 1 && joined[0].first <= 1e-12 && joined[0].second >= total - 1e-12) {
            out.push_back(std::move(lines[li]));  // untouched
            continue;
        }
        ++dropped;
        for (const auto& [r0, r1] : joined) {
            Polyline p{{}, line.visible, line.kind, line.edge, line.level};
            double s = 0.0;
            for (size_t k = 0; k + 1 < line.points.size(); ++k) {
                const dvec2 a = line.points[k], b = line.points[k + 1];
                const double len = glm::length(b - a);
                const double t0 = std::max(r0, s), t1 = std::min(r1, s + len);
                if (len > 0 && t1 > t0) {
                    const dvec2 A = a + (t0 - s) / len * (b - a), B = a + (t1 - s) / len * (b - a);
                    if (p.points.empty() || glm::length(p.points.back() - A) > 0) p.points.push_back(t0 == s ? a : A);
                    p.points.push_back(t1 == s + len ? b : B);
                }
                s += len;
            }
            if (p.points.size() >= 2) out.push_back(std::move(p));
        }
    }
    lines = std::move(out);
    return dropped;
}

}  // namespace lw

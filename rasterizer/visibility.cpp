// Stage 6: visibility (CONVENTIONS.md section 5) by the ray-triangle test
// of the notes, problem 4.
#include <cmath>

#include <glm/geometric.hpp>

#include "stages.hpp"

namespace lw {

dvec3 triangle_normal(dvec3 Q1, dvec3 Q2, dvec3 Q3) {
    const dvec3 v2 = glm::normalize(Q2 - Q1);  // v2 = (Q2 - Q1)/|Q2 - Q1|
    const dvec3 v3 = glm::normalize(Q3 - Q1);  // v3 = (Q3 - Q1)/|Q3 - Q1|
    return glm::cross(v2, v3);                 // n = v2 x v3 (may face either way)
}

RayHit ray_triangle(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3) {
    return ray_triangle_within(R, d, Q1, Q2, Q3, triangle_normal(Q1, Q2, Q3), -HUGE_VAL, HUGE_VAL);
}

RayHit ray_triangle_within(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3, dvec3 n, double lo, double hi) {
    RayHit out;
    const double Delta = glm::dot(Q1 - R, n);        // Delta = (Q1 - R).n
    const double delta = glm::dot(d, n);             // delta = d.n
    if (delta == 0.0) return out;                    // ray parallel to the plane
    out.lambda = Delta / delta;
    if (!(out.lambda > lo && out.lambda < hi)) return out;  // plane met outside the range asked about
    const dvec3 Q = R + out.lambda * d;              // Q = R + (Delta/delta) d
    const dvec3 v2 = glm::normalize(Q2 - Q1), v3 = glm::normalize(Q3 - Q1);
    // alpha3 = h/H: heights off Q1Q2 of Q and of Q3 (signed along n).
    const double h3 = glm::dot(glm::cross(v2, Q - Q1), n), H3 = glm::dot(glm::cross(v2, Q3 - Q1), n);
    // alpha2: the same with the roles of Q2 and Q3 reversed.
    const double h2 = glm::dot(glm::cross(v3, Q - Q1), n), H2 = glm::dot(glm::cross(v3, Q2 - Q1), n);
    out.alpha3 = h3 / H3;
    out.alpha2 = h2 / H2;
    out.alpha1 = 1.0 - out.alpha2 - out.alpha3;      // alpha1 = 1 - alpha2 - alpha3
    constexpr double kEdge = -1e-12;                 // a ray through a shared side hits both
    out.hit = out.alpha1 >= kEdge && out.alpha2 >= kEdge && out.alpha3 >= kEdge;
    return out;
}

}  // namespace lw

#include <algorithm>
#include <cmath>

namespace lw {
namespace {

// Cell size for n items spread over the image: a few items per cell.
double cell_size_for(const Camera& cam, size_t n) {
    const double area = double(cam.width) * cam.height;
    return std::clamp(std::sqrt(area / double(std::max<size_t>(n, 1))) * 2.0, 2.0, 64.0);
}

}  // namespace

Occluders build_occluders(const Scene& scene, const Camera& cam, double diagonal, bool brute) {
    Occluders occ;
    occ.scene = &scene;
    occ.cam = cam;
    occ.near_touch = 1e-5 * diagonal;
    occ.brute = brute;
    const double s_eps = 1e-9 * std::max(diagonal, 1e-300);
    std::vector<dvec2> lo, hi;
    for (uint32_t t = 0; t < scene.triangles.size(); ++t) {
        const Triangle& T = scene.triangles[t];
        double s[3];
        for (int k = 0; k < 3; ++k) s[k] = view_distance(cam.frame, scene.positions[T.v[k]]);
        if (s[0] <= 0 && s[1] <= 0 && s[2] <= 0) continue;  // wholly behind: hides nothing
        if (!cam.orthographic && (s[0] <= s_eps || s[1] <= s_eps || s[2] <= s_eps)) {
            occ.global.push_back(t);  // its image is unbounded
            occ.global_normals.push_back(
                triangle_normal(scene.positions[T.v[0]], scene.positions[T.v[1]], scene.positions[T.v[2]]));
            continue;
        }
        dvec2 a = to_pixel(cam, scene.positions[T.v[0]]), b = a;
        for (int k = 1; k < 3; ++k) {
            const dvec2 p = to_pixel(cam, scene.positions[T.v[k]]);
            a = glm::min(a, p);
            b = glm::max(b, p);
        }
        if (b.x < 0 || b.y < 0 || a.x > cam.width || a.y > cam.height) continue;  // off the image
        occ.tris.push_back(t);
        occ.normals.push_back(triangle_normal(scene.positions[T.v[0]], scene.positions[T.v[1]], scene.positions[T.v[2]]));
        lo.push_back(a);
        hi.push_back(b);
    }
    if (brute) return occ;
    occ.grid = ImageGrid(cam.width, cam.height, cell_size_for(cam, occ.tris.size()));
    occ.cells.build(occ.grid.cells(), occ.tris.size(),
                    [&](size_t i, auto emit) { occ.grid.for_box(lo[i], hi[i], emit); });
    return occ;
}

namespace {

// Does triangle t (normal n) meet the open segment R -> R + d, away from P? (conv. 5)
bool hides(const Occluders& occ, uint32_t t, dvec3 n, dvec3 R, dvec3 d) {
    const Scene& sc = *occ.scene;
    const Triangle& T = sc.triangles[t];
    constexpr double kEnd = 1e-9;  // met within a relative 1e-9 of either end: no
    const RayHit h = ray_triangle_within(R, d, sc.positions[T.v[0]], sc.positions[T.v[1]], sc.positions[T.v[2]], n,
                                         kEnd, 1.0 - kEnd);
    return h.hit && (1.0 - h.lambda) * glm::length(d) > occ.near_touch;  // met at P itself: no
}

}  // namespace

bool is_hidden(const Occluders& occ, dvec3 P, dvec2 px, const uint32_t* incident, uint32_t n_incident) {
    const Frame& f = occ.cam.frame;
    // The segment from the eye to P (orthographic: from P's foot on s = 0).
    const dvec3 R = occ.cam.orthographic ? P - view_distance(f, P) * f.t_hat : f.C;
    const dvec3 d = P - R;
    auto test = [&](uint32_t t, dvec3 n) {
        if (std::find(incident, incident + n_incident, t) != incident + n_incident) return false;
        return hides(occ, t, n, R, d);
    };
    for (size_t i = 0; i < occ.global.size(); ++i)
        if (test(occ.global[i], occ.global_normals[i])) return true;
    if (occ.brute) {
        for (size_t i = 0; i < occ.tris.size(); ++i)
            if (test(occ.tris[i], occ.normals[i])) return true;
        return false;
    }
    const size_t c = occ.grid.cell_of(px);
    for (const uint32_t* it = occ.cells.begin(c); it != occ.cells.end(c); ++it)
        if (test(occ.tris[*it], occ.normals[*it])) return true;  // any hit: stop at the first
    return false;
}

}  // namespace lw

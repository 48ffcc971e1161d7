// Stage 2b: depth and paper coordinates (notes, problem 2; CONVENTIONS.md
// sections 2 and 3), and the scene's bounds that camera defaults need.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "linework/linework.hpp"

namespace lw {

Camera make_camera(const Frame& frame, bool orthographic, double yfov_deg,
                   double ymag, double near, int width, int height) {
    if (width <= 0 || height <= 0) throw Error("image size must be positive");
    if (!(near > 0.0) || !std::isfinite(near)) throw Error("near plane must be a positive number");
    Camera c;
    c.frame = frame;
    c.orthographic = orthographic;
    c.yfov_deg = yfov_deg;
    c.ymag = ymag;
    c.near = near;
    c.width = width;
    c.height = height;
    if (orthographic) {
        if (!(ymag > 0.0) || !std::isfinite(ymag)) throw Error("orthographic half-height must be positive");
        c.k = (height / 2.0) / ymag;  // k = (H/2)/m                  (conv. 3)
    } else {
        if (!(yfov_deg > 0.0 && yfov_deg < 180.0)) throw Error("field of view must be in (0, 180) degrees");
        const double theta = yfov_deg * (M_PI / 180.0);
        c.k = (height / 2.0) / std::tan(theta / 2.0);  // k = (H/2)/tan(theta/2)
    }
    return c;
}

double depth(const Frame& f, dvec3 P) { return glm::dot(P - f.C, f.e3); }  // d = (P - C).e3 (problem 2)

double view_distance(const Frame& f, dvec3 P) { return glm::dot(P - f.C, f.t_hat); }  // s = (P - C).t^

dvec2 paper(const Camera& cam, dvec3 P) {
    const Frame& f = cam.frame;
    if (cam.orthographic)  // x = (P - C).e1, y = (P - C).e2       (conv. 2)
        return {glm::dot(P - f.C, f.e1), glm::dot(P - f.C, f.e2)};
    const double s = view_distance(f, P);
    const dvec3 P_ = f.C + (P - f.C) / s;  // P' = C + (P - C)/s   (problem 2, conv. 2)
    const dvec3 O = f.C + f.t_hat;         // O = C + t^
    return {glm::dot(P_ - O, f.e1), glm::dot(P_ - O, f.e2)};  // x = (P' - O).e1, y = (P' - O).e2
}

dvec2 to_pixel(const Camera& cam, dvec3 P) {
    const dvec2 xy = paper(cam, P);
    return {cam.width / 2.0 + cam.k * xy.x, cam.height / 2.0 - cam.k * xy.y};  // conv. 3
}

double Bounds::diagonal() const { return empty() ? 0.0 : glm::length(hi - lo); }

namespace {
void grow(Bounds& b, dvec3 p) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
}
}  // namespace

Bounds scene_bounds(const Scene& scene) {
    Bounds b;  // every vertex is used by a triangle or a line (Scene::positions)
    for (const dvec3& p : scene.positions) grow(b, p);
    return b;
}

Bounds instance_bounds(const Scene& scene, const Instance& inst) {
    Bounds b;
    for (uint32_t i = 0; i < inst.vertex_count; ++i) grow(b, scene.positions[inst.first_vertex + i]);
    return b;
}

}  // namespace lw

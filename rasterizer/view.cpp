// Choosing the camera of a render (CONVENTIONS.md sections 2 and 3).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "linework/linework.hpp"

namespace lw {
namespace {

constexpr double kMargin = 1.02;  // the automatic view leaves 2% around the bounding sphere

// The scene's bounding sphere (centre and radius), never of radius 0.
void sphere(const Scene& scene, dvec3& centre, double& radius) {
    const Bounds b = scene_bounds(scene);
    centre = b.empty() ? dvec3(0.0) : b.center();
    radius = b.empty() || b.diagonal() == 0.0 ? 1.0 : 0.5 * b.diagonal();
}

}  // namespace

Camera choose_camera(const Scene& scene, const ViewRequest& req, std::vector<std::string>* notes) {
    dvec3 centre;
    double radius;
    sphere(scene, centre, radius);
    const double near_default = 1e-4 * 2.0 * radius;  // 1e-4 of the diagonal (conv. 2)
    int width = req.width.value_or(1024), height = req.height.value_or(768);
    auto note = [&](std::string s) { if (notes) notes->push_back(std::move(s)); };

    if (!req.eye && !scene.cameras.empty()) {  // the file's camera
        const int n = req.camera.value_or(0);
        if (n < 0 || size_t(n) >= scene.cameras.size())
            throw Error("--camera " + std::to_string(n) + ": the scene has " + std::to_string(scene.cameras.size()) +
                        " camera" + (scene.cameras.size() == 1 ? "" : "s") + " (numbered from 0)");
        const SceneCamera& sc = scene.cameras[size_t(n)];
        if (req.target || req.up) note("--target and --up apply only with --eye; using the glTF camera");
        if (!req.width && !req.height && !sc.orthographic && sc.aspect_ratio > 0) {
            width = std::max(1, int(std::lround(768.0 * sc.aspect_ratio)));
            height = 768;
        }
        const bool ortho = req.ortho.has_value() || (sc.orthographic && !req.fov_deg);
        const double near = req.near.value_or(sc.znear > 0 ? sc.znear : near_default);
        const Frame f = make_frame(sc.eye, sc.forward, sc.up, req.left_handed);
        return make_camera(f, ortho, req.fov_deg.value_or(sc.yfov_rad * (180.0 / M_PI)),
                           req.ortho.value_or(sc.ymag), near, width, height);
    }
    if (req.camera && scene.cameras.empty()) throw Error("--camera: the scene has no cameras");

    const dvec3 target = req.target.value_or(centre);
    const dvec3 up = req.up.value_or(dvec3(0, 1, 0));
    const double fov = req.fov_deg.value_or(45.0);
    dvec3 eye;
    double ymag = req.ortho.value_or(radius * kMargin);
    if (req.eye) {
        eye = *req.eye;
    } else {  // three-quarter view from the front right, above
        const dvec3 dir = glm::normalize(dvec3(1.0, 0.8, 1.3));
        const double dist_to_target = glm::length(target - centre);
        double dist;
        if (req.ortho) {
            dist = 2.0 * radius + dist_to_target;
        } else {
            const double half_v = fov * (M_PI / 360.0);
            const double half = std::min(half_v, std::atan(std::tan(half_v) * width / height));
            dist = (radius + dist_to_target) * kMargin / std::sin(half);
        }
        eye = target + dir * dist;
        if (!req.ortho) ymag = radius * kMargin;
    }
    const Frame f = make_frame(eye, target - eye, up, req.left_handed);
    return make_camera(f, req.ortho.has_value(), fov, ymag, req.near.value_or(near_default), width, height);
}

}  // namespace lw

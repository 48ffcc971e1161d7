// Stage 2a: the camera frame (notes, problem 1; CONVENTIONS.md section 1).
#include <cmath>

#include <glm/geometric.hpp>

#include "linework/linework.hpp"

namespace lw {
namespace {

// Lengths below this (relative to the vectors' own size) count as zero.
constexpr double kTiny = 1e-12;

std::string vec_text(dvec3 v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
    return buf;
}

}  // namespace

Frame make_frame(dvec3 C, dvec3 t, dvec3 u, bool left_handed) {
    const double t_len = glm::length(t), u_len = glm::length(u);
    if (!std::isfinite(t_len) || !(t_len > 0.0) || !std::isfinite(glm::length(C)))
        throw Error("camera frame undefined: view direction " + vec_text(t) +
                    " is zero or not finite (eye equals target?)");
    if (!std::isfinite(u_len) || !(u_len > 0.0))
        throw Error("camera frame undefined: up vector " + vec_text(u) + " is zero or not finite");
    Frame f;
    f.C = C;
    f.left_handed = left_handed;
    f.t_hat = t / t_len;  // t^ = t/|t|                          (problem 1)
    f.u_hat = u / u_len;  // u^ = u/|u|                          (problem 1)
    const dvec3 t_x_u = glm::cross(f.t_hat, f.u_hat);
    const double n = glm::length(t_x_u);
    if (!(n > kTiny))
        throw Error("camera frame undefined: up vector " + vec_text(u) +
                    " is parallel to the view direction " + vec_text(t));
    f.e1 = t_x_u / n;                        // e1 = normalize(t^ x u^)  (problem 1)
    f.e2 = glm::cross(f.e1, f.t_hat);        // e2 = e1 x t^             (problem 1)
    f.e3 = left_handed ? f.t_hat : -f.t_hat; // e3 = -t^ (right) or +t^ (left)
    return f;
}

}  // namespace lw

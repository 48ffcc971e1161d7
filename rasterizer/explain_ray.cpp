// `linework explain ray`: problem 4 of the notes step by step. The verdict
// is ray_triangle's (visibility.cpp), the renderer's own; the steps
// recompute its intermediate values with the same expressions.
#include <cmath>

#include <glm/geometric.hpp>

#include "explain.hpp"

namespace lw::explain {
namespace {

// visibility.cpp's kEdge: a point on a shared side counts for both triangles.
constexpr double kEdge = -1e-12;

bool usable(double x) { return std::isfinite(x) && x > 0.0; }

void verdict(Report& r, dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3) {
    const RayHit h = ray_triangle(R, d, Q1, Q2, Q3);  // the renderer's answer (problem 4)
    r.section("verdict", "Verdict (ray_triangle, the renderer's own)");
    r.value("inside", "Q in the triangle", "", Val::flag(h.hit), "α1, α2, α3 ≥ −1e-12");
    r.value("lambda", "λ", "", Val::num(h.lambda));
    r.value("alphas", "(α1, α2, α3)", "", Val::vec(dvec3(h.alpha1, h.alpha2, h.alpha3)));
    const bool met = h.hit && h.lambda > 0.0;
    r.value("ray_meets", "the ray meets it", "", Val::flag(met),
            met ? (h.lambda < 1.0 ? "between R and R + d" : "beyond R + d")
                : (h.hit ? "the line meets it behind R (λ ≤ 0), the ray does not" : "Q is outside"));
    if (h.hit || !std::isfinite(h.alpha1)) return;
    if (h.alpha1 < kEdge) r.note("α1 < 0: Q is beyond the side Q2Q3, away from Q1.");
    if (h.alpha2 < kEdge) r.note("α2 < 0: Q is beyond the side Q1Q3, away from Q2.");
    if (h.alpha3 < kEdge) r.note("α3 < 0: Q is beyond the side Q1Q2, away from Q3.");
}

}  // namespace

Report ray_report(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3) {
    Report r;
    r.title = "linework explain ray: problem 4, does the ray from R along d meet triangle Q1Q2Q3?";
    r.section("input", "The ray and the triangle (3-D)");
    r.value("R", "R", "", Val::vec(R));
    r.value("d", "d", "", Val::vec(d));
    r.value("Q1", "Q1", "", Val::vec(Q1));
    r.value("Q2", "Q2", "", Val::vec(Q2));
    r.value("Q3", "Q3", "", Val::vec(Q3));

    r.section("normal", "Step 1: the directions from Q1 and the normal");
    const double l2 = glm::length(Q2 - Q1), l3 = glm::length(Q3 - Q1);
    const dvec3 v2 = (Q2 - Q1) / l2, v3 = (Q3 - Q1) / l3;  // v2, v3 (problem 4)
    const dvec3 n = triangle_normal(Q1, Q2, Q3);            // n = v2 x v3, the renderer's
    r.value("v2", "v2", "(Q2 − Q1)/‖Q2 − Q1‖", Val::vec(v2));
    r.value("v3", "v3", "(Q3 − Q1)/‖Q3 − Q1‖", Val::vec(v3));
    r.value("n", "n", "v2 × v3", Val::vec(n));
    r.value("n_length", "‖n‖", "sin ∠Q1", Val::num(glm::length(n)), "n need not be unit: its length cancels below");
    if (!usable(l2) || !usable(l3) || !usable(glm::length(n))) {
        r.note(!usable(l2) || !usable(l3) ? "Q2 = Q1 or Q3 = Q1: v2 or v3 is 0/0; this is no triangle."
                                          : "v2 × v3 = 0: Q1, Q2 and Q3 are on one line; this is no triangle and has no plane.");
        r.note("(The loader drops such triangles, CONVENTIONS.md section 4, so the renderer never asks this.)");
        verdict(r, R, d, Q1, Q2, Q3);
        return r;
    }

    r.section("plane", "Step 2: where the ray meets the plane of the triangle");
    const double Delta = glm::dot(Q1 - R, n), delta = glm::dot(d, n);  // Delta, delta (problem 4)
    r.value("Delta", "Δ", "(Q1 − R)·n", Val::num(Delta));
    r.value("delta", "δ", "d·n", Val::num(delta));
    if (Delta > 0.0) {
        r.value("n_faces_R", "n faces R", "", Val::flag(false), "Δ > 0: n points away from R");
        r.note("The notes' 'the normal might face the opposite direction': it does not matter. With −n instead,\n"
               "Δ' = " + num_text(-Delta) + " and δ' = " + num_text(-delta) +
               ": both change sign, Δ'/δ' = Δ/δ, and Q is the same point; the\n"
               "heights h3, H3, h2, H2 below change sign together too, so α3 and α2 do not change.");
    } else {
        r.value("n_faces_R", "n faces R", "", Val::flag(Delta < 0.0),
                Delta < 0.0 ? "Δ < 0: R is on the side n points to" : "Δ = 0: R is on the plane");
    }
    if (delta == 0.0) {
        r.note(Delta == 0.0 ? "δ = 0 and Δ = 0: the ray lies in the plane; it meets no single point of it: no hit."
                            : "δ = 0: d is parallel to the plane (d ⟂ n), the ray never meets it: no hit.");
        verdict(r, R, d, Q1, Q2, Q3);
        return r;
    }
    const double lambda = Delta / delta;
    const dvec3 Q = R + lambda * d;  // Q = R + (Delta/delta) d
    r.value("lambda", "λ", "Δ/δ", Val::num(lambda),
            lambda > 0.0 ? (lambda < 1.0 ? "0 < λ < 1: between R and R + d" : "λ ≥ 1: beyond R + d")
                         : "λ ≤ 0: behind R, the ray itself does not get there");
    r.value("Q", "Q", "R + (Δ/δ)d", Val::vec(Q));

    r.section("alpha3", "Step 3: α3 = h/H, from the heights off Q1Q2");
    const double lq = glm::length(Q - Q1);
    r.value("v", "v", "(Q − Q1)/‖Q − Q1‖", Val::vec((Q - Q1) / lq), lq > 0 ? "" : "Q = Q1: v is 0/0, the heights are 0");
    r.value("h", "h", "‖v2 × v‖", Val::num(glm::length(glm::cross(v2, (Q - Q1) / lq))));
    r.value("H", "H", "‖v2 × v3‖", Val::num(glm::length(glm::cross(v2, v3))), "0 ≤ h ≤ H: Q within the cone at Q1");
    r.note("h and H compare directions only; the heights of Q and Q3 themselves are h‖Q − Q1‖ and H‖Q3 − Q1‖.\n"
           "The renderer measures them signed along n, so a Q beyond the side Q1Q2 gets α3 < 0:");
    const double h3 = glm::dot(glm::cross(v2, Q - Q1), n), H3 = glm::dot(glm::cross(v2, Q3 - Q1), n);
    r.value("h3", "h3", "(v2 × (Q − Q1))·n", Val::num(h3));
    r.value("H3", "H3", "(v2 × (Q3 − Q1))·n", Val::num(H3));
    r.value("alpha3", "α3", "h3/H3", Val::num(h3 / H3));

    r.section("alpha2", "Step 4: α2, the roles of Q2 and Q3 reversed");
    const double h2 = glm::dot(glm::cross(v3, Q - Q1), n), H2 = glm::dot(glm::cross(v3, Q2 - Q1), n);
    r.value("h2", "h2", "(v3 × (Q − Q1))·n", Val::num(h2));
    r.value("H2", "H2", "(v3 × (Q2 − Q1))·n", Val::num(H2));
    r.value("alpha2", "α2", "h2/H2", Val::num(h2 / H2));

    r.section("alpha1", "Step 5: α1 and the check");
    const double a3 = h3 / H3, a2 = h2 / H2, a1 = 1.0 - a2 - a3;
    r.value("alpha1", "α1", "1 − α2 − α3", Val::num(a1));
    r.value("Q_again", "α1Q1 + α2Q2 + α3Q3", "", Val::vec(a1 * Q1 + a2 * Q2 + a3 * Q3), "equals Q");
    verdict(r, R, d, Q1, Q2, Q3);
    return r;
}

}  // namespace lw::explain

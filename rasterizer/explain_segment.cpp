// `linework explain segment`: problem 3 of the notes step by step. The
// answer is segment_crossings' (split.cpp), the renderer's own; the steps
// recompute its intermediate values with the same expressions.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "explain.hpp"

namespace lw::explain {
namespace {

// split.cpp's kOnLine: |y| at most this many pixels counts as on the line P1P2.
constexpr double kOnLine = 1e-9;

int sgn(double y) { return std::abs(y) <= kOnLine ? 0 : (y > 0 ? 1 : -1); }

std::string sign_text(int s) { return s > 0 ? "+" : s < 0 ? "−" : "0"; }

}  // namespace

CrossingTrace trace_crossing(const SegmentFrame& f, dvec2 Q1, dvec2 Q2) {
    CrossingTrace t;
    t.f = f;
    segment_crossings(f, Q1, Q2, t.betas);  // the renderer's answer (problem 3)
    if (!(f.L > 0.0)) return t;             // P1 = P2: no segment
    t.x1 = glm::dot(Q1 - f.O, f.u);         // x1 = (Q1 - O).u
    t.y1 = glm::dot(Q1 - f.O, f.v);         // y1 = (Q1 - O).v
    t.x2 = glm::dot(Q2 - f.O, f.u);
    t.y2 = glm::dot(Q2 - f.O, f.v);
    t.sgn1 = sgn(t.y1);
    t.sgn2 = sgn(t.y2);
    auto at = [&](dvec2 I) {
        t.I = I;
        t.beta = glm::dot(I - f.O, f.u) / f.L;       // signed along u
        t.beta_abs = glm::length(I - f.O) / f.L;     // beta = |I - P1|/|P2 - P1|
    };
    if (t.sgn1 == t.sgn2 && t.sgn1 != 0) {
        t.c = CrossingTrace::Case::same_side;
    } else if (t.sgn1 == 0 && t.sgn2 == 0) {
        t.c = CrossingTrace::Case::collinear;
        t.lo = std::max(0.0, std::min(t.x1, t.x2));
        t.hi = std::min(f.L, std::max(t.x1, t.x2));
    } else if (t.sgn1 == 0) {
        t.c = CrossingTrace::Case::touch_q1;
        t.alpha = 0.0;
        at(Q1);
        t.beta = t.x1 / f.L;  // as segment_crossings keeps it
    } else if (t.sgn2 == 0) {
        t.c = CrossingTrace::Case::touch_q2;
        t.alpha = 1.0;
        at(Q2);
        t.beta = t.x2 / f.L;
    } else {
        t.c = CrossingTrace::Case::crossing;
        t.alpha = t.y1 / (t.y1 - t.y2);               // alpha = y1/(y1 - y2)
        at((1.0 - t.alpha) * Q1 + t.alpha * Q2);      // I = (1 - alpha)Q1 + alpha Q2
    }
    return t;
}

Report segment_report(dvec2 P1, dvec2 P2, dvec2 Q1, dvec2 Q2) {
    Report r;
    r.title = "linework explain segment: problem 3, does Q1Q2 cross P1P2?";
    r.section("input", "The segments (2-D)");
    r.value("P1", "P1", "", Val::vec(P1));
    r.value("P2", "P2", "", Val::vec(P2));
    r.value("Q1", "Q1", "", Val::vec(Q1));
    r.value("Q2", "Q2", "", Val::vec(Q2));
    const SegmentFrame f = segment_frame(P1, P2);
    const CrossingTrace t = trace_crossing(f, Q1, Q2);
    using C = CrossingTrace::Case;

    r.section("frame", "Step 1: a frame along P1P2");
    r.value("L", "‖P2 − P1‖", "", Val::num(f.L));
    if (!(f.L > 0.0)) {
        r.note("P1 = P2: there is no segment P1P2 and no direction u = (P2 − P1)/‖P2 − P1‖ (0/0).\n"
               "Nothing can cross a point: the renderer reports no crossing.");
    } else {
        r.value("u", "u", "(P2 − P1)/‖P2 − P1‖", Val::vec(f.u));
        r.value("v", "v", "u⊥ = (−u_y, u_x)", Val::vec(f.v), "u turned a quarter counterclockwise");
        r.value("O", "O", "P1", Val::vec(f.O));

        r.section("coordinates", "Step 2: Q1 and Q2 in that frame");
        r.value("x1", "x1", "(Q1 − O)·u", Val::num(t.x1));
        r.value("y1", "y1", "(Q1 − O)·v", Val::num(t.y1));
        r.value("x2", "x2", "(Q2 − O)·u", Val::num(t.x2));
        r.value("y2", "y2", "(Q2 − O)·v", Val::num(t.y2));

        r.section("sign_test", "Step 3: the sign test sgn(y1) ≠ sgn(y2)");
        r.value("sgn_y1", "sgn(y1)", "", Val::str(sign_text(t.sgn1)));
        r.value("sgn_y2", "sgn(y2)", "", Val::str(sign_text(t.sgn2)));
        r.note("(|y| ≤ 1e-9 counts as 0: that end is on the line of P1P2.)");
        switch (t.c) {
            case C::same_side:
                r.note("sgn(y1) = sgn(y2): Q1 and Q2 are on the same side of the line P1P2, so Q1Q2 cannot cross it.");
                if (std::abs(t.y1 - t.y2) <= kOnLine)
                    r.note("y1 = y2: Q1Q2 is parallel to P1P2, at distance " + num_text(std::abs(t.y1)) +
                           "; α = y1/(y1 − y2) would divide by 0. The lines never meet.");
                break;
            case C::collinear:
                r.note("y1 = y2 = 0: Q1Q2 lies on the line of P1P2 (collinear); α = y1/(y1 − y2) = 0/0 says nothing.\n"
                       "What they share is the overlap of [0, L] and [min(x1, x2), max(x1, x2)] along u.");
                r.value("overlap_lo", "lo", "max(0, min(x1, x2))", Val::num(t.lo));
                r.value("overlap_hi", "hi", "min(L, max(x1, x2))", Val::num(t.hi));
                r.note(t.lo <= t.hi ? "lo ≤ hi: they overlap; both ends of the overlap cut P1P2: β = lo/L and hi/L."
                                    : "lo > hi: they do not overlap: no crossing.");
                break;
            case C::touch_q1:
            case C::touch_q2: {
                const bool q1 = t.c == C::touch_q1;
                r.note(std::string(q1 ? "y1 = 0: Q1" : "y2 = 0: Q2") + " lies on the line of P1P2: Q1Q2 touches it at its endpoint " +
                       (q1 ? "Q1" : "Q2") + ".\nα = y1/(y1 − y2) = " + (q1 ? "0" : "1") + ", so I = " + (q1 ? "Q1" : "Q2") +
                       "; on P1P2 its parameter is β = " + (q1 ? "x1" : "x2") + "/L.");
                break;
            }
            case C::crossing:
                r.note("sgn(y1) ≠ sgn(y2): Q1 and Q2 are on opposite sides of the line P1P2.");
                break;
            case C::no_segment: break;
        }
        if (t.c == C::crossing || t.c == C::touch_q1 || t.c == C::touch_q2) {
            r.section("intersection", "Step 4: the point I on the line P1P2");
            r.value("alpha", "α", "y1/(y1 − y2)", Val::num(t.alpha), "along Q1Q2");
            r.value("I", "I", "(1 − α)Q1 + αQ2", Val::vec(t.I));
            r.value("beta_abs", "β", "|I − P1|/‖P2 − P1‖", Val::num(t.beta_abs), "the notes' β");
            r.value("beta", "β (signed)", "(I − O)·u/L", Val::num(t.beta),
                    t.beta < 0.0 ? "< 0: I is before P1, off the segment"
                    : t.beta > 1.0 ? "> 1: I is beyond P2, off the segment"
                    : t.beta == 0.0 || t.beta == 1.0 ? "I is an end of P1P2" : "I is on P1P2");
            r.note("0 < β < 1 puts I strictly inside P1P2 (the notes). The renderer keeps 0 ≤ β ≤ 1: β = 0 or 1 is a\n"
                   "touch at P1 or P2, and a cut at an end of a segment changes nothing.");
        }
    }
    r.section("verdict", "Verdict (segment_crossings, the renderer's own)");
    r.value("betas", "β on P1P2", "", Val::list(t.betas));
    for (size_t k = 0; k < t.betas.size(); ++k)  // I = (1 - beta)P1 + beta P2
        r.value(std::string("point_").append(std::to_string(k + 1)), std::string("I").append(std::to_string(k + 1)),
                "(1 − β)P1 + βP2",
                Val::vec((1.0 - t.betas[k]) * P1 + t.betas[k] * P2));
    r.value("crosses", "Q1Q2 meets P1P2", "", Val::flag(!t.betas.empty()),
            t.betas.empty() ? "no cut" : t.betas.size() == 1 ? "one cut" : "cut at both ends of the overlap");
    return r;
}

}  // namespace lw::explain

// `linework explain` and `render --annotate`: the printed numbers against
// values worked by hand (problems 1-4 of the notes), and explain edge and
// the overlays against what render draws.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "explain.hpp"
#include "scenes.hpp"

namespace fs = std::filesystem;
namespace ex = lw::explain;
using lw::dvec2;
using lw::dvec3;
using nlohmann::json;

namespace {

const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0);

json as_json(const ex::Report& r) { return json::parse(ex::print(r, ex::Format::json)); }

void expect_vec(const json& j, dvec3 v, double tol = 1e-15) {
    ASSERT_EQ(j.size(), 3u) << j;
    EXPECT_NEAR(j[0].get<double>(), v.x, tol) << j;
    EXPECT_NEAR(j[1].get<double>(), v.y, tol) << j;
    EXPECT_NEAR(j[2].get<double>(), v.z, tol) << j;
}

// Three vertices seen from C = (1,2,3) looking down -Z (t = (0,0,-4)) with the
// up hint u = (1,1,1), not perpendicular to t, 90 degrees on 200x100 pixels.
struct HandScene {
    lw::Scene scene;
    HandScene() { scene.positions = {{2, 3, -1}, {3, 2, 1}, {1, 2, 5}}; }
    lw::Camera camera(bool left, bool ortho = false) const {
        const lw::Frame f = lw::make_frame({1, 2, 3}, {0, 0, -4}, {1, 1, 1}, left);
        return lw::make_camera(f, ortho, 90.0, 2.0, 0.1, 200, 100);
    }
};

TEST(ExplainFrame, NonPerpendicularUpWorkedByHand) {
    for (bool left : {false, true}) {
        const HandScene h;
        const json j = as_json(ex::frame_report(h.scene, h.camera(left), "test"));
        const json& c = j["camera"];
        // t^ = (0,0,-1), u^ = (1,1,1)/sqrt3; t^ x u^ = (1,-1,0)/sqrt3, of length sqrt(2/3).
        expect_vec(c["t_hat"], {0, 0, -1});
        expect_vec(c["u_hat"], {1 / r3, 1 / r3, 1 / r3});
        expect_vec(c["t_x_u"], {1 / r3, -1 / r3, 0});
        EXPECT_NEAR(c["t_x_u_length"].get<double>(), r2 / r3, 1e-15);
        expect_vec(c["e1"], {1 / r2, -1 / r2, 0});  // normalized
        expect_vec(c["e2"], {1 / r2, 1 / r2, 0});   // e1 x t^
        expect_vec(c["e3"], {0, 0, left ? -1.0 : 1.0});
        EXPECT_EQ(c["handedness"], left ? "left" : "right");
        EXPECT_NEAR(c["e1_x_e2_dot_e3"].get<double>(), left ? -1.0 : 1.0, 1e-15);
        EXPECT_NEAR(j["projection"]["k"].get<double>(), 50.0, 1e-13);  // (H/2)/tan(45 deg)
        expect_vec(j["projection"]["O"], {1, 2, 2});           // C + t^
        const json& v = j["vertices"];
        ASSERT_EQ(v.size(), 3u);
        // P = (2,3,-1): P - C = (1,1,-4), s = 4, d = -+4, P' = (1.25, 2.25, 2), P' - O = (.25,.25,0).
        EXPECT_EQ(v[0]["s"].get<double>(), 4.0);
        EXPECT_EQ(v[0]["d"].get<double>(), left ? 4.0 : -4.0);
        expect_vec(v[0]["P_prime"], {1.25, 2.25, 2});
        EXPECT_NEAR(v[0]["x"].get<double>(), 0.0, 1e-15);
        EXPECT_NEAR(v[0]["y"].get<double>(), 0.5 / r2, 1e-15);
        EXPECT_NEAR(v[0]["pixel"][0].get<double>(), 100.0, 1e-12);
        EXPECT_NEAR(v[0]["pixel"][1].get<double>(), 50.0 - 25.0 / r2, 1e-12);
        // P = (3,2,1): P - C = (2,0,-2), s = 2, P' = (2,2,2), x = y = 1/sqrt2.
        EXPECT_EQ(v[1]["d"].get<double>(), left ? 2.0 : -2.0);
        EXPECT_NEAR(v[1]["x"].get<double>(), 1 / r2, 1e-15);
        EXPECT_NEAR(v[1]["y"].get<double>(), 1 / r2, 1e-15);
        EXPECT_TRUE(v[1]["in_front"].get<bool>());
        // P = (1,2,5) is behind the eye (s = -2): listed, marked.
        EXPECT_EQ(v[2]["s"].get<double>(), -2.0);
        EXPECT_FALSE(v[2]["in_front"].get<bool>());
    }
}

TEST(ExplainFrame, PrintsExactlyWhatTheLibraryComputes) {
    const HandScene h;
    const lw::Camera cam = h.camera(false);
    const ex::Report r = ex::frame_report(h.scene, cam, "test");
    const json j = as_json(r);
    for (size_t i = 0; i < 3; ++i) {  // bit for bit, through the printed text
        EXPECT_EQ(j["vertices"][i]["d"].get<double>(), lw::depth(cam.frame, h.scene.positions[i]));
        EXPECT_EQ(j["vertices"][i]["x"].get<double>(), lw::paper(cam, h.scene.positions[i]).x);
        EXPECT_EQ(j["vertices"][i]["y"].get<double>(), lw::paper(cam, h.scene.positions[i]).y);
    }
    const std::string text = ex::print(r, ex::Format::text), md = ex::print(r, ex::Format::markdown);
    EXPECT_NE(text.find(ex::num_text(cam.frame.e1.x)), std::string::npos);
    EXPECT_NE(text.find(ex::num_text(lw::paper(cam, h.scene.positions[0]).y)), std::string::npos);
    EXPECT_NE(text.find("0.353553390593273"), std::string::npos);  // y of vertex 0: 0.5/sqrt2
    EXPECT_NE(md.find("| 0 | (2, 3, -1) |"), std::string::npos) << md;
    EXPECT_EQ(ex::num_text(-0.0), "0");
    EXPECT_EQ(std::stod(ex::num_text(0.1 + 0.2)), 0.1 + 0.2);
    // --vertices N: the first N and a count of the rest.
    const json k = as_json(ex::frame_report(h.scene, cam, "test", 1));
    EXPECT_EQ(k["vertices"].size(), 1u);
    EXPECT_EQ(k["vertex_count"], 3);
}

TEST(ExplainFrame, OrthographicSkipsTheDivision) {
    const HandScene h;
    const json j = as_json(ex::frame_report(h.scene, h.camera(false, true), "test"));
    EXPECT_EQ(j["projection"]["k"].get<double>(), 25.0);  // (H/2)/m, m = 2
    const json& v = j["vertices"][0];
    expect_vec(v["P_prime"], {2, 3, 2});                   // P + (1 - s)t^: the foot on the paper
    EXPECT_NEAR(v["y"].get<double>(), r2, 1e-15);          // (P - C).e2 = 2/sqrt2
    EXPECT_NEAR(v["pixel"][1].get<double>(), 50.0 - 25.0 * r2, 1e-12);
}

json segment(dvec2 P1, dvec2 P2, dvec2 Q1, dvec2 Q2) { return as_json(ex::segment_report(P1, P2, Q1, Q2)); }
std::string notes_of(const json& j) { return j.dump(); }

TEST(ExplainSegment, CrossingWorkedByHand) {
    // P1P2 from (1,1) to (4,5): L = 5, u = (.6,.8), v = (-.8,.6); Q1 = (4,1), Q2 = (0,4):
    // x1 = 1.8, y1 = -2.4, x2 = 1.8, y2 = 2.6, alpha = 0.48, I = (2.08, 2.44), beta = 0.36.
    const json j = segment({1, 1}, {4, 5}, {4, 1}, {0, 4});
    EXPECT_EQ(j["frame"]["L"].get<double>(), 5.0);
    EXPECT_NEAR(j["coordinates"]["y1"].get<double>(), -2.4, 1e-15);
    EXPECT_NEAR(j["coordinates"]["y2"].get<double>(), 2.6, 1e-15);
    EXPECT_NEAR(j["intersection"]["alpha"].get<double>(), 0.48, 1e-15);
    EXPECT_NEAR(j["intersection"]["I"][0].get<double>(), 2.08, 1e-15);
    EXPECT_NEAR(j["intersection"]["I"][1].get<double>(), 2.44, 1e-15);
    EXPECT_NEAR(j["intersection"]["beta_abs"].get<double>(), 0.36, 1e-15);
    ASSERT_EQ(j["verdict"]["betas"].size(), 1u);
    EXPECT_NEAR(j["verdict"]["betas"][0].get<double>(), 0.36, 1e-15);
    EXPECT_TRUE(j["verdict"]["crosses"].get<bool>());
}

TEST(ExplainSegment, EveryDegenerateCaseIsExplained) {
    const dvec2 P1{0, 0}, P2{4, 0};
    json j = segment(P1, P1, {1, -1}, {1, 1});  // P1 = P2
    EXPECT_NE(notes_of(j).find("P1 = P2"), std::string::npos);
    EXPECT_FALSE(j["verdict"]["crosses"].get<bool>());
    j = segment(P1, P2, {1, 1}, {3, 1});  // parallel
    EXPECT_NE(notes_of(j).find("parallel"), std::string::npos);
    EXPECT_FALSE(j["verdict"]["crosses"].get<bool>());
    j = segment(P1, P2, {3, 0}, {6, 0});  // collinear, overlapping on [3, 4]
    EXPECT_NE(notes_of(j).find("collinear"), std::string::npos);
    EXPECT_EQ(j["sign_test"]["overlap_lo"].get<double>(), 3.0);
    EXPECT_EQ(j["verdict"]["betas"], json::parse("[0.75, 1.0]"));
    j = segment(P1, P2, {5, 0}, {6, 0});  // collinear, apart
    EXPECT_FALSE(j["verdict"]["crosses"].get<bool>());
    j = segment(P1, P2, {2, 0}, {2, 3});  // y1 = 0: Q1 touches at beta = 0.5
    EXPECT_NE(notes_of(j).find("touches it at its endpoint Q1"), std::string::npos);
    EXPECT_EQ(j["intersection"]["alpha"].get<double>(), 0.0);
    EXPECT_EQ(j["verdict"]["betas"], json::parse("[0.5]"));
    j = segment(P1, P2, {1, -2}, {1, 0});  // y2 = 0: Q2 touches at beta = 0.25
    EXPECT_EQ(j["intersection"]["alpha"].get<double>(), 1.0);
    EXPECT_EQ(j["verdict"]["betas"], json::parse("[0.25]"));
    j = segment(P1, P2, {4, -1}, {4, 1});  // through the endpoint P2: beta = 1, kept
    EXPECT_EQ(j["verdict"]["betas"], json::parse("[1.0]"));
    j = segment(P1, P2, {5, -1}, {5, 1});  // the lines cross beyond P2: beta = 1.25
    EXPECT_EQ(j["intersection"]["beta"].get<double>(), 1.25);
    EXPECT_FALSE(j["verdict"]["crosses"].get<bool>());
    j = segment(P1, P2, {1, 2}, {3, 1});  // same side
    EXPECT_EQ(j["sign_test"]["sgn_y1"], "+");
    EXPECT_FALSE(j["verdict"]["crosses"].get<bool>());
}

json ray(dvec3 R, dvec3 d, dvec3 Q1, dvec3 Q2, dvec3 Q3) { return as_json(ex::ray_report(R, d, Q1, Q2, Q3)); }

TEST(ExplainRay, InsideWorkedByHand) {
    // v2 = +X, v3 = +Y, n = +Z facing R; Delta = -2, delta = -1, lambda = 2, Q = (.5,.5,-2);
    // h3 = .5, H3 = 2: alpha3 = .25; h2 = -.5, H2 = -2: alpha2 = .25; alpha1 = .5.
    const json j = ray({0.5, 0.5, 0}, {0, 0, -1}, {0, 0, -2}, {2, 0, -2}, {0, 2, -2});
    expect_vec(j["normal"]["n"], {0, 0, 1});
    EXPECT_EQ(j["plane"]["Delta"].get<double>(), -2.0);
    EXPECT_EQ(j["plane"]["delta"].get<double>(), -1.0);
    EXPECT_TRUE(j["plane"]["n_faces_R"].get<bool>());
    expect_vec(j["plane"]["Q"], {0.5, 0.5, -2});
    EXPECT_NEAR(j["alpha3"]["h"].get<double>(), 1 / r2, 1e-15);  // the notes' h = |v2 x v|
    EXPECT_EQ(j["alpha3"]["H"].get<double>(), 1.0);
    EXPECT_EQ(j["alpha3"]["h3"].get<double>(), 0.5);
    EXPECT_EQ(j["alpha3"]["H3"].get<double>(), 2.0);
    EXPECT_EQ(j["alpha2"]["H2"].get<double>(), -2.0);
    EXPECT_EQ(j["alpha1"]["alpha1"].get<double>(), 0.5);
    EXPECT_TRUE(j["verdict"]["inside"].get<bool>());
    expect_vec(j["verdict"]["alphas"], {0.5, 0.25, 0.25});
}

TEST(ExplainRay, OppositeNormalChangesNothing) {
    // Q2 and Q3 swapped: n = -Z faces away from R (Delta = 2 > 0), the same lambda and Q.
    const json j = ray({0.5, 0.5, 0}, {0, 0, -1}, {0, 0, -2}, {0, 2, -2}, {2, 0, -2});
    expect_vec(j["normal"]["n"], {0, 0, -1});
    EXPECT_EQ(j["plane"]["Delta"].get<double>(), 2.0);
    EXPECT_FALSE(j["plane"]["n_faces_R"].get<bool>());
    EXPECT_NE(j.dump().find("the normal might face the opposite direction"), std::string::npos);
    EXPECT_EQ(j["plane"]["lambda"].get<double>(), 2.0);
    expect_vec(j["verdict"]["alphas"], {0.5, 0.25, 0.25});
    EXPECT_TRUE(j["verdict"]["inside"].get<bool>());
}

TEST(ExplainRay, OutsideParallelAndDegenerate) {
    json j = ray({1.5, 1.5, 0}, {0, 0, -1}, {0, 0, -2}, {2, 0, -2}, {0, 2, -2});
    expect_vec(j["verdict"]["alphas"], {-0.5, 0.75, 0.75});
    EXPECT_FALSE(j["verdict"]["inside"].get<bool>());
    EXPECT_NE(j.dump().find("beyond the side Q2Q3"), std::string::npos);
    j = ray({0.5, 0.5, 0}, {0, 0, 1}, {0, 0, -2}, {2, 0, -2}, {0, 2, -2});  // behind R
    EXPECT_EQ(j["plane"]["lambda"].get<double>(), -2.0);
    EXPECT_TRUE(j["verdict"]["inside"].get<bool>());
    EXPECT_FALSE(j["verdict"]["ray_meets"].get<bool>());
    j = ray({0.5, 0.5, 0}, {1, 0, 0}, {0, 0, -2}, {2, 0, -2}, {0, 2, -2});  // parallel
    EXPECT_EQ(j["plane"]["delta"].get<double>(), 0.0);
    EXPECT_NE(j.dump().find("parallel to the plane"), std::string::npos);
    EXPECT_FALSE(j["verdict"]["inside"].get<bool>());
    j = ray({0, 0, 0}, {0, 0, -1}, {0, 0, -2}, {1, 1, -2}, {2, 2, -2});  // collinear corners
    EXPECT_NE(j.dump().find("no triangle"), std::string::npos);
}

// Box B behind, box A in front covering the middle of B's right front edge,
// seen orthographically from +Z: px = 200 + 100x, py = 200 - 100y.
struct TwoBoxes {
    lw::Scene scene;
    lw::Camera cam;
    uint32_t edge = 0;  // B's right front edge, x = 1, z = -2
    TwoBoxes() {
        lwtest::add_box(scene, {-1, -1, -3}, {1, 1, -2});
        lwtest::add_box(scene, {0, -0.5, 0}, {3, 0.5, 1});
        cam = lw::make_camera(lw::make_frame({0, 0, 10}, {0, 0, -1}, {0, 1, 0}, false), true, 45, 2.0, 1e-3, 400, 400);
        const lw::EdgeSet es = lw::build_edges(scene, cam, 30.0, false);
        for (uint32_t i = 0; i < es.edges.size(); ++i)
            if (es.edges[i].a == 5 && es.edges[i].b == 7) edge = i;  // corners (1,-1,-2) and (1,1,-2)
    }
};

TEST(ExplainEdge, TwoBoxesWorkedByHand) {
    const TwoBoxes t;
    const json j = as_json(ex::edge_report(t.scene, t.cam, t.edge, lw::RenderOptions{}));
    EXPECT_EQ(j["edge"]["a"], 5);
    EXPECT_NEAR(j["clip"]["pa"][0].get<double>(), 300.0, 1e-12);
    EXPECT_NEAR(j["clip"]["pa"][1].get<double>(), 300.0, 1e-12);
    // A's top and bottom edges (front and back, one image) cut it at py = 150 and 250.
    const json& cuts = j["cuts"]["cuts"];
    ASSERT_EQ(cuts.size(), 4u) << cuts;
    EXPECT_EQ(cuts[1]["tau"].get<double>(), 0.25);
    EXPECT_EQ(cuts[2]["tau"].get<double>(), 0.75);
    EXPECT_NE(cuts[1]["why"].get<std::string>().find("crossed by edge"), std::string::npos);
    // A's top edge runs from px 200 to 500, clipped to the image (padded 1 px) at 401:
    // Q1Q2 = (200,150)-(401,150) meets x = 300 at alpha = 100/201.
    bool alpha_seen = false;
    for (const json& c : j["crossings"]["crossings"])
        alpha_seen |= c["tau"] == 0.75 && std::abs(c["alpha"].get<double>() - 100.0 / 201.0) < 1e-15;
    EXPECT_TRUE(alpha_seen);
    const json& pieces = j["pieces"]["pieces"];
    ASSERT_EQ(pieces.size(), 3u);
    EXPECT_FALSE(pieces[0]["hidden"].get<bool>());
    EXPECT_TRUE(pieces[1]["hidden"].get<bool>());
    EXPECT_FALSE(pieces[2]["hidden"].get<bool>());
    // The ray from (1,0,10) to P = (1,0,-2) meets A's front face z = 1 first, at lambda = 9/12,
    // in its triangle (0,-.5,1) (3,.5,1) (0,.5,1) at alpha = (1/2, 1/3, 1/6).
    const json& hit = j["pieces"]["hits"][0];
    EXPECT_EQ(hit["piece"], 1);
    EXPECT_EQ(hit["triangle"], 15);
    EXPECT_NEAR(hit["lambda"].get<double>(), 0.75, 1e-15);
    expect_vec(hit["alphas"], {0.5, 1.0 / 3.0, 1.0 / 6.0}, 1e-15);
    EXPECT_TRUE(j["render"]["matches_render"].get<bool>());
}

TEST(ExplainEdge, AgreesWithRenderOnEveryEdgeOfAScene) {
    const lw::Scene scene = lwtest::random_boxes(3, 5);
    const lw::Camera cam = lwtest::look({6, 4, 7}, {0, 0, 0});
    const size_t n = lw::build_edges(scene, cam, 30.0, false).edges.size();
    for (uint32_t id = 0; id < n; ++id) {
        const json j = as_json(ex::edge_report(scene, cam, id, lw::RenderOptions{}));
        if (j.contains("render")) {
            EXPECT_TRUE(j["render"]["matches_render"].get<bool>()) << "edge " << id;
        }
        EXPECT_EQ(j.dump().find("disagree"), std::string::npos) << "edge " << id;
    }
    EXPECT_THROW(ex::edge_report(scene, cam, uint32_t(n), lw::RenderOptions{}), lw::Error);
}

TEST(Annotate, LayersMarkTheCutsAndTheRays) {
    const TwoBoxes t;
    const auto layers = lw::annotate(t.scene, t.cam, lw::RenderOptions{}, lw::parse_annotate_layers("splits,rays"));
    ASSERT_EQ(layers.size(), 2u);
    EXPECT_EQ(layers[0].name, "splits");
    auto has_tick_at = [&](dvec2 p) {
        for (const auto& l : layers[0].groups[0].lines)
            if (glm::length(0.5 * (l.front() + l.back()) - p) < 1e-9) return true;
        return false;
    };
    EXPECT_TRUE(has_tick_at({300, 250}));
    EXPECT_TRUE(has_tick_at({300, 150}));
    const auto& red = layers[1].groups[1].dots;  // hidden midpoints
    EXPECT_NE(std::find(red.begin(), red.end(), dvec2(300, 200)), red.end());
    // In the PNG the red dot is where no line is (the hidden piece is not drawn).
    lw::RenderOptions opt;
    const lw::Drawing d = lw::render(t.scene, t.cam, opt);
    const lw::Image img = lw::decode_png(lw::png_image(d, lw::Style{}, layers));
    const uint8_t* px = &img.rgba[(size_t(200) * 400 + 300) * 4];
    EXPECT_GT(px[0], 150);
    EXPECT_LT(px[1], 100);
    const std::string svg = lw::svg_document(d, lw::Style{}, layers);
    EXPECT_NE(svg.find("<g id=\"annotate-rays\">"), std::string::npos);
    EXPECT_NE(svg.find("<circle cx=\"300\" cy=\"200\" r=\"2.5\"/>"), std::string::npos);
    EXPECT_EQ(lw::svg_document(d, lw::Style{}, {}), lw::svg_document(d, lw::Style{}));
    EXPECT_THROW(lw::parse_annotate_layers("vertices,nope"), lw::Error);
    opt.stage = 3;  // no rays before stage 4
    EXPECT_EQ(lw::annotate(t.scene, t.cam, opt, lw::parse_annotate_layers("all")).size(), 4u);
}

// Runs `linework ARGS`, returning stdout and the exit status.
std::string run(const std::string& args, int& status) {
    const fs::path out = fs::temp_directory_path() / ("linework-explain-" + std::to_string(::getpid()) + ".txt");
    const int raw = std::system((std::string(LW_CLI) + " " + args + " >" + out.string() + " 2>/dev/null").c_str());
    status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    const std::string s = lwtest::slurp(out);
    fs::remove(out);
    return s;
}

TEST(ExplainCli, SameCameraAsRenderAndExitStatuses) {
    const std::string cube = std::string(LW_SOURCE_DIR) + "/assets/cube.gltf";
    const std::string view = " --eye 3,-2,4 --up 0.3,1,0.2 --size 300x200 --left-handed";
    int st = 0;
    const json e = json::parse(run("explain " + cube + view + " --vertices all --format json", st));
    EXPECT_EQ(st, 0);
    const fs::path d = lwtest::scratch_dir("explain");
    ASSERT_EQ(lwtest::linework("render " + cube + view + " --json " + (d / "c.json").string(), d).status, 0);
    const json r = json::parse(lwtest::slurp(d / "c.json"));
    for (const char* k : {"e1", "e2", "e3", "eye", "t_hat"}) EXPECT_EQ(e["camera"][k], r["camera"][k]) << k;
    EXPECT_EQ(e["vertices"].size(), 8u);
    run("explain segment 0,0 4,0 -1,-1 -1,1 --format markdown", st);
    EXPECT_EQ(st, 0);  // negative numbers are points, not options
    run("explain ray 0,0,0 0,0,-1 0,0,-2 2,0,-2 0,2,-2", st);
    EXPECT_EQ(st, 0);
    run("explain edge " + cube + " 0", st);
    EXPECT_EQ(st, 0);
    run("explain segment 0,0 4,0 1", st);
    EXPECT_EQ(st, 2);
    run("explain segment 0,0 4,0 1,x 2,2", st);
    EXPECT_EQ(st, 2);
    run("explain", st);
    EXPECT_EQ(st, 2);
    run("explain " + cube + " --vertices some", st);
    EXPECT_EQ(st, 2);
    run("explain edge " + cube + " 100000", st);
    EXPECT_EQ(st, 1);
    run("explain " + cube + " --eye 1,1,1 --target 1,1,1", st);  // undefined frame
    EXPECT_EQ(st, 1);
    ASSERT_EQ(lwtest::linework("render " + cube + " --annotate -o " + (d / "a.svg").string(), d).status, 0);
    EXPECT_NE(lwtest::slurp(d / "a.svg").find("annotate-vertices"), std::string::npos);
    EXPECT_EQ(lwtest::linework("render " + cube + " --annotate nope -o " + (d / "b.svg").string(), d).status, 2);
}

}  // namespace

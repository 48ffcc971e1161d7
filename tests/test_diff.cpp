// Tests of linework diff: PNG against PNG (pixelmatch's method), drawing
// against drawing (lines by kind and visibility), reading our files back,
// and the command's exit statuses.
#include <linework/linework.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace fs = std::filesystem;
using lw::dvec2;
using lw::EdgeKind;

namespace {

// A 200x150 drawing: a square of silhouettes, a crease diagonal, a curve of
// boundary, and a hidden line.
lw::Drawing scene() {
    lw::Drawing d;
    d.camera.width = 200;
    d.camera.height = 150;
    auto add = [&](std::vector<dvec2> pts, EdgeKind k, bool vis) {
        lw::Polyline p;
        p.points = std::move(pts);
        p.kind = k;
        p.visible = vis;
        p.edge = static_cast<uint32_t>(d.lines.size());
        d.lines.push_back(std::move(p));
    };
    add({{20.3, 20.3}, {120.3, 20.3}}, EdgeKind::silhouette, true);
    add({{120.3, 20.3}, {120.3, 120.3}}, EdgeKind::silhouette, true);
    add({{120.3, 120.3}, {20.3, 120.3}, {20.3, 20.3}}, EdgeKind::silhouette, true);
    add({{20.3, 20.3}, {120.3, 120.3}}, EdgeKind::crease, true);
    std::vector<dvec2> arc;
    for (int i = 0; i <= 40; ++i) arc.push_back({150.0 + 30.0 * std::cos(i * 0.0785), 75.0 + 30.0 * std::sin(i * 0.0785)});
    add(arc, EdgeKind::boundary, true);
    add({{30.0, 70.0}, {110.0, 60.0}}, EdgeKind::silhouette, false);
    return d;
}

lw::Drawing shifted(lw::Drawing d, dvec2 by, size_t only = SIZE_MAX) {
    for (size_t i = 0; i < d.lines.size(); ++i)
        if (only == SIZE_MAX || i == only)
            for (dvec2& q : d.lines[i].points) q += by;
    return d;
}

lw::Style dashed() {
    lw::Style s;
    s.hidden_dash = {4.0, 3.0};
    return s;
}

lw::Image picture(const lw::Drawing& d) { return lw::decode_png(lw::png_image(d, dashed())); }

const uint8_t* px(const lw::Image& im, int x, int y) { return &im.rgba[(static_cast<size_t>(y) * im.width + x) * 4]; }

// ------------------------------------------------------------ PNG --

TEST(DiffPng, EqualImages) {
    const lw::Image a = picture(scene());
    const lw::ImageDiff r = lw::diff_images(a, a);
    EXPECT_TRUE(r.equal());
    EXPECT_EQ(r.different, 0u);
    EXPECT_EQ(r.antialiased, 0u);
    EXPECT_GT(r.ink, 500u);  // the drawn pixels, all with distance 0
    EXPECT_EQ(r.mean, 0.0);
    EXPECT_EQ(r.p99, 0.0);
    // Diff image: the expected faded to 10%: white stays 255, black becomes 230.
    EXPECT_EQ(px(r.image, 5, 5)[0], 255);
    EXPECT_EQ(px(r.image, 70, 20)[0], 230);  // on the top edge's core row
    EXPECT_EQ(px(r.image, 70, 20)[1], 230);
}

TEST(DiffPng, AntialiasingOnlyIsEqual) {
    // Strokes 0.05 px wider on each side, as another rasterizer might draw
    // them: only edge pixels change shade, and all of them are antialiasing.
    lw::Style wide = dashed();
    wide.stroke_px = 1.6;
    const lw::Image a = picture(scene()), b = lw::decode_png(lw::png_image(scene(), wide));
    ASSERT_NE(a.rgba, b.rgba);
    const lw::ImageDiff r = lw::diff_images(a, b);
    EXPECT_TRUE(r.equal()) << r.different << " differ";
    EXPECT_EQ(r.antialiased, 29u);
    EXPECT_GT(r.mean, 0.0);
    EXPECT_LT(r.mean, 0.01);
    // Counting antialiasing too, they are differences.
    lw::ImageDiffOptions all;
    all.include_aa = true;
    EXPECT_EQ(lw::diff_images(a, b, all).different, 29u);
    // A colour a little off (#101010 for black) is below the threshold.
    lw::Style grey = dashed();
    grey.visible = {16, 16, 16, 255};
    const lw::ImageDiff g = lw::diff_images(a, lw::decode_png(lw::png_image(scene(), grey)));
    EXPECT_TRUE(g.equal());
    EXPECT_EQ(g.antialiased, 0u);
    EXPECT_NEAR(g.max, 16.0 / 255.0 * 0.966, 0.002);
}

TEST(DiffPng, MissingLineIsFoundWithItsBox) {
    lw::Drawing d = scene();
    const lw::Image a = picture(d);
    d.lines.erase(d.lines.begin() + 3);  // the diagonal 20.3 .. 120.3
    const lw::ImageDiff r = lw::diff_images(a, picture(d));
    EXPECT_FALSE(r.equal());
    EXPECT_GT(r.different, 100u);
    // Inside the diagonal's box, away from the square's edges.
    EXPECT_GE(r.x0, 19);
    EXPECT_LE(r.x0, 24);
    EXPECT_GE(r.y0, 19);
    EXPECT_LE(r.x1, 123);
    EXPECT_GE(r.x1, 117);
    EXPECT_LE(r.y1, 123);
    // Red on the diagonal's middle in the diff image.
    const uint8_t* m = px(r.image, 70, 70);
    EXPECT_EQ(m[0], 255);
    EXPECT_EQ(m[1], 0);
    EXPECT_EQ(m[2], 0);
}

TEST(DiffPng, OnePixelShiftIsDifferentUnlessTolerated) {
    const lw::Image a = picture(scene()), b = picture(shifted(scene(), {0.0, 1.0}, 0));  // top edge down 1 px
    const lw::ImageDiff r = lw::diff_images(a, b);
    EXPECT_FALSE(r.equal());
    EXPECT_GT(r.different, 150u);  // two rows along the 100 px edge
    EXPECT_EQ(r.y0, 20);
    EXPECT_EQ(r.y1, 22);  // rows 20 and 21; 19 and 22 are antialiasing
    // Within one pixel of tolerance only the two corners still differ,
    // where the moved edge leaves the others.
    lw::ImageDiffOptions one;
    one.tolerance_px = 1.0;
    const lw::ImageDiff t = lw::diff_images(a, b, one);
    EXPECT_LE(t.different, 6u);
    EXPECT_GT(t.forgiven, 150u);
}

TEST(DiffPng, NothingAtAll) {
    lw::Drawing empty = scene();
    empty.lines.clear();
    const lw::ImageDiff r = lw::diff_images(picture(scene()), picture(empty));
    EXPECT_FALSE(r.equal());
    EXPECT_GT(r.different, 700u);
    EXPECT_GT(r.p99, 0.9);  // black against white: 0.966
    EXPECT_LT(r.p99, 0.97);
}

TEST(DiffPng, SizeMismatchAndBadInput) {
    lw::Drawing d = scene();
    const lw::Image a = picture(d);
    d.camera.width = 201;
    const lw::ImageDiff r = lw::diff_images(a, picture(d));
    EXPECT_TRUE(r.size_mismatch);
    EXPECT_FALSE(r.equal());
    EXPECT_EQ(r.actual_width, 201);
    EXPECT_THROW(lw::decode_png({1, 2, 3}), lw::Error);
    EXPECT_THROW(lw::read_png("/nonexistent/x.png"), lw::Error);
    lw::ImageDiffOptions bad;
    bad.threshold = 2.0;
    EXPECT_THROW(lw::diff_images(a, a, bad), lw::Error);
}

TEST(DiffPng, EncodeDecodeRoundTrip) {
    lw::Image im{3, 2, std::vector<uint8_t>(24)};
    for (size_t i = 0; i < im.rgba.size(); ++i) im.rgba[i] = static_cast<uint8_t>(i * 11);
    EXPECT_EQ(lw::decode_png(lw::encode_png(im)).rgba, im.rgba);
    im.rgba.pop_back();
    EXPECT_THROW(lw::encode_png(im), lw::Error);
}

// ------------------------------------------------------------ lines --

TEST(DiffLines, EqualAndAcrossFormats) {
    const lw::Drawing d = scene();
    const lw::Drawing from_json = lw::parse_drawing(lw::json_document(d), "a.json");
    const lw::Drawing from_svg = lw::parse_drawing(lw::svg_document(d, dashed()), "a.svg");
    ASSERT_EQ(from_json.lines.size(), 6u);
    ASSERT_EQ(from_svg.lines.size(), 6u);
    EXPECT_EQ(from_svg.camera.width, 200);
    EXPECT_EQ(from_svg.camera.height, 150);
    // The SVG writes the hidden layer first.
    EXPECT_FALSE(from_svg.lines[0].visible);
    EXPECT_EQ(from_svg.lines[1].kind, EdgeKind::silhouette);
    EXPECT_EQ(from_json.lines[4].points.size(), 41u);
    const lw::LineDiff r = lw::diff_drawings(from_json, from_svg);
    EXPECT_TRUE(r.equal());
    EXPECT_TRUE(r.issues.empty());
    ASSERT_EQ(r.groups.size(), 4u);  // boundary, visible and hidden silhouette, crease
    EXPECT_EQ(r.groups[1].kind, EdgeKind::silhouette);
    EXPECT_EQ(r.groups[1].expected, 3u);
    EXPECT_FALSE(r.groups[2].visible);
}

TEST(DiffLines, SlightlyDifferentIsEqual) {
    // 0.3 px off, and the square's edges as one polyline instead of three.
    lw::Drawing b = shifted(scene(), {0.3, -0.1});
    b.lines[0].points = {{20.6, 20.2}, {120.6, 20.2}, {120.6, 120.2}, {20.6, 120.2}, {20.6, 20.2}};
    b.lines.erase(b.lines.begin() + 1, b.lines.begin() + 3);
    const lw::LineDiff r = lw::diff_drawings(scene(), b);
    EXPECT_TRUE(r.equal()) << r.missing << " " << r.extra << " " << r.moved << " " << r.partial;
}

TEST(DiffLines, OneMissingLine) {
    lw::Drawing b = scene();
    b.lines.erase(b.lines.begin() + 4);  // the boundary arc
    const lw::LineDiff r = lw::diff_drawings(scene(), b);
    EXPECT_FALSE(r.equal());
    EXPECT_EQ(r.missing, 1u);
    EXPECT_EQ(r.extra + r.moved + r.partial, 0u);
    ASSERT_EQ(r.issues.size(), 1u);
    EXPECT_EQ(r.issues[0].what, lw::LineIssue::What::missing);
    EXPECT_EQ(r.issues[0].index, 4u);
    EXPECT_EQ(r.issues[0].kind, EdgeKind::boundary);
    EXPECT_NEAR(r.issues[0].length_px, 30.0 * 3.14, 0.5);
    EXPECT_EQ(r.groups[0].kind, EdgeKind::boundary);
    EXPECT_EQ(r.groups[0].missing, 1u);
    // The other way round it is an extra line.
    const lw::LineDiff back = lw::diff_drawings(b, scene());
    EXPECT_EQ(back.extra, 1u);
    EXPECT_EQ(back.missing, 0u);
}

TEST(DiffLines, OnePixelShiftIsMoved) {
    const lw::LineDiff r = lw::diff_drawings(scene(), shifted(scene(), {1.0, 0.0}, 3));
    EXPECT_FALSE(r.equal());
    EXPECT_EQ(r.moved, 1u);
    EXPECT_EQ(r.missing + r.extra + r.partial, 0u);
    ASSERT_EQ(r.issues.size(), 2u);  // the expected line and the actual one
    EXPECT_EQ(r.issues[0].kind, EdgeKind::crease);
    EXPECT_TRUE(r.issues[0].in_expected);
    EXPECT_FALSE(r.issues[1].in_expected);
    // Within a tolerance of 1.5 px it is the same line.
    EXPECT_TRUE(lw::diff_drawings(scene(), shifted(scene(), {1.0, 0.0}, 3), {1.5, 4.0}).equal());
    // Ten pixels off is no longer "moved" but missing and extra.
    const lw::LineDiff far = lw::diff_drawings(scene(), shifted(scene(), {0.0, 10.0}, 5));
    EXPECT_EQ(far.missing, 1u);
    EXPECT_EQ(far.extra, 1u);
    EXPECT_EQ(far.moved, 0u);
}

TEST(DiffLines, ShorterLineIsPartialAndVisibilityCounts) {
    lw::Drawing b = scene();
    b.lines[3].points[1] = {100.3, 100.3};  // the diagonal loses 20 %
    const lw::LineDiff r = lw::diff_drawings(scene(), b);
    EXPECT_EQ(r.partial, 1u);
    ASSERT_EQ(r.issues.size(), 1u);
    EXPECT_NEAR(r.issues[0].unmatched_px, 0.2 * 141.42, 1.0);
    // The same line hidden instead of visible: missing and extra.
    lw::Drawing c = scene();
    c.lines[3].visible = false;
    const lw::LineDiff v = lw::diff_drawings(scene(), c);
    EXPECT_EQ(v.missing, 1u);
    EXPECT_EQ(v.extra, 1u);
}

TEST(DiffLines, NothingAtAll) {
    lw::Drawing empty = scene();
    empty.lines.clear();
    const lw::LineDiff r = lw::diff_drawings(scene(), empty);
    EXPECT_EQ(r.missing, 6u);
    EXPECT_EQ(lw::diff_drawings(empty, empty).groups.size(), 0u);
    EXPECT_TRUE(lw::diff_drawings(empty, empty).equal());
}

TEST(DiffLines, UnreadableDrawingsThrow) {
    EXPECT_THROW(lw::parse_drawing("{\"image\": {}}", "x.json"), lw::Error);
    EXPECT_THROW(lw::parse_drawing("{\"image\":{\"width\":2,\"height\":2},\"lines\":[{\"points\":[[1,2]],"
                                   "\"visible\":true,\"kind\":\"squiggle\"}]}", "x.json"), lw::Error);
    EXPECT_THROW(lw::parse_drawing("<svg width=\"10\" height=\"10\"></svg>", "x.svg"), lw::Error);
    EXPECT_THROW(lw::parse_drawing("hello", "x.txt"), lw::Error);
    EXPECT_THROW(lw::read_drawing("/nonexistent/x.json"), lw::Error);
}

// ------------------------------------------------------------ command --

TEST(DiffCli, ExitStatuses) {
    const fs::path dir = lwtest::scratch_dir("diff");
    const lw::Drawing a = scene(), b = shifted(scene(), {0.0, 1.0});
    auto write = [&](const std::string& name, const std::string& bytes) {
        lw::write_file_atomic((dir / name).string(), bytes);
        return (dir / name).string();
    };
    auto png = [](const lw::Drawing& d) {
        const std::vector<uint8_t> p = lw::png_image(d, dashed());
        return std::string(p.begin(), p.end());
    };
    const std::string pa = write("a.png", png(a)), pb = write("b.png", png(b));
    const std::string ja = write("a.json", lw::json_document(a)), sb = write("b.svg", lw::svg_document(b, dashed()));
    const std::string sa = write("a.svg", lw::svg_document(a, dashed()));
    const std::string out = (dir / "d.png").string();
    EXPECT_EQ(lwtest::linework("diff " + pa + " " + pa, dir).status, 0);
    EXPECT_EQ(lwtest::linework("diff " + pa + " " + pb + " --out " + out, dir).status, 1);
    EXPECT_EQ(lw::read_png(out).width, 200);
    EXPECT_EQ(lwtest::linework("diff " + pa + " " + pb + " --tolerance 1", dir).status, 0);
    EXPECT_EQ(lwtest::linework("diff " + ja + " " + sa, dir).status, 0);
    fs::remove(out);
    EXPECT_EQ(lwtest::linework("diff " + ja + " " + sb + " -v --out " + out, dir).status, 1);
    EXPECT_EQ(lw::read_png(out).height, 150);
    // Errors: exit 2 with one line.
    for (const std::string& args : {"diff " + pa + " " + ja, "diff " + pa + " /nonexistent.png",
                                    "diff " + ja + " " + pa + ".missing", "diff " + pa})
        EXPECT_EQ(lwtest::linework(args, dir).status, 2) << args;
}

}  // namespace

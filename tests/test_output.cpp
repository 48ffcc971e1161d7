// Tests of the output stage: colours, SVG, PNG, JSON and atomic writes.
#include <linework/linework.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using lw::dvec2;

namespace {

// ------------------------------------------------------------ helpers --

// A drawing of size w x h with no lines.
lw::Drawing make_drawing(int w, int h) {
    lw::Drawing d;
    d.camera.width = w;
    d.camera.height = h;
    return d;
}

// Appends a polyline.
void add_line(lw::Drawing& d, std::vector<dvec2> pts, bool visible = true,
              lw::EdgeKind kind = lw::EdgeKind::silhouette, uint32_t edge = 0) {
    lw::Polyline p;
    p.points = std::move(pts);
    p.visible = visible;
    p.kind = kind;
    p.edge = edge;
    d.lines.push_back(std::move(p));
}

// A decoded RGBA8 image.
struct Image {
    int w = 0, h = 0;
    std::vector<uint8_t> px;
    const uint8_t* at(int x, int y) const { return &px[(static_cast<size_t>(y) * w + x) * 4]; }
    int r(int x, int y) const { return at(x, y)[0]; }
    int a(int x, int y) const { return at(x, y)[3]; }
};

// Decodes PNG bytes with the library's decoder (stb_image) to RGBA,
// insisting on 8 bits (IHDR bit depth 8; colour type grey, grey + alpha,
// RGB or RGBA, whichever the encoder found smallest).
Image decode(const std::vector<uint8_t>& png) {
    Image img;
    EXPECT_TRUE(png.size() > 25 && png[24] == 8 && (png[25] == 0 || png[25] == 2 || png[25] == 4 || png[25] == 6))
        << "not an 8-bit grey, RGB or RGBA PNG";
    try {
        lw::Image d = lw::decode_png(png);
        img.w = d.width;
        img.h = d.height;
        img.px = std::move(d.rgba);
    } catch (const lw::Error& e) {
        ADD_FAILURE() << "PNG does not decode: " << e.what();
    }
    return img;
}

// Black lines on white, hidden lines black too, for easy reading.
lw::Style bw_style(double width) {
    lw::Style s;
    s.stroke_px = width;
    s.hidden_stroke_px = width;
    s.visible = {0, 0, 0, 255};
    s.hidden = {0, 0, 0, 255};
    s.background = lw::Color{255, 255, 255, 255};
    return s;
}

// Counts occurrences of needle in hay.
size_t count(const std::string& hay, const std::string& needle) {
    size_t n = 0;
    for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
    return n;
}

// A scratch directory, removed at the end of the test.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() /
               ("lw_test_output_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

// The whole content of a file.
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Names in a directory that contain ".tmp-".
size_t temp_files_in(const fs::path& dir) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
    return n;
}

// ------------------------------------------------------------- colour --

void expect_color(const lw::Color& c, int r, int g, int b, int a) {
    EXPECT_EQ(c.r, r);
    EXPECT_EQ(c.g, g);
    EXPECT_EQ(c.b, b);
    EXPECT_EQ(c.a, a);
}

TEST(Color, HexForms) {
    expect_color(lw::parse_color("#fff"), 255, 255, 255, 255);
    expect_color(lw::parse_color("#1a3"), 0x11, 0xaa, 0x33, 255);
    expect_color(lw::parse_color("#FF8000"), 255, 128, 0, 255);
    expect_color(lw::parse_color("#11223344"), 0x11, 0x22, 0x33, 0x44);
    expect_color(lw::parse_color("#aBcDeF"), 0xab, 0xcd, 0xef, 255);
}

TEST(Color, NamesAndNone) {
    expect_color(lw::parse_color("none"), 0, 0, 0, 0);
    expect_color(lw::parse_color("NONE"), 0, 0, 0, 0);
    expect_color(lw::parse_color("black"), 0, 0, 0, 255);
    expect_color(lw::parse_color("White"), 255, 255, 255, 255);
    expect_color(lw::parse_color("GREY"), 128, 128, 128, 255);
    expect_color(lw::parse_color("gray"), 128, 128, 128, 255);
    expect_color(lw::parse_color("silver"), 192, 192, 192, 255);
    expect_color(lw::parse_color("orange"), 255, 165, 0, 255);
    expect_color(lw::parse_color("lime"), 0, 255, 0, 255);
    expect_color(lw::parse_color("green"), 0, 128, 0, 255);
    expect_color(lw::parse_color("cyan"), 0, 255, 255, 255);
    expect_color(lw::parse_color("Magenta"), 255, 0, 255, 255);
    expect_color(lw::parse_color("navy"), 0, 0, 128, 255);
    expect_color(lw::parse_color("teal"), 0, 128, 128, 255);
    expect_color(lw::parse_color("maroon"), 128, 0, 0, 255);
    expect_color(lw::parse_color("olive"), 128, 128, 0, 255);
    expect_color(lw::parse_color("purple"), 128, 0, 128, 255);
}

TEST(Color, Invalid) {
    for (const char* bad : {"", "xyz", "#", "#12", "#1234", "#12345", "#1234567", "#ggg",
                            "#12345g", " red", "red ", "rgb(1,2,3)", "123456", "blacks"}) {
        EXPECT_THROW(lw::parse_color(bad), lw::Error) << "'" << bad << "'";
    }
    try {
        lw::parse_color("xyz");
        FAIL() << "no throw";
    } catch (const lw::Error& e) {
        EXPECT_NE(std::string(e.what()).find("invalid colour 'xyz'"), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------- SVG --

TEST(Svg, ElementsAndCoordinates) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 10}, {90, 10}}, true, lw::EdgeKind::silhouette);
    add_line(d, {{10, 20.25}, {50.5, 20.125}, {90, 70}}, false, lw::EdgeKind::crease);
    const std::string svg = lw::svg_document(d, lw::Style{});

    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
    EXPECT_NE(svg.find("width=\"100\" height=\"80\" viewBox=\"0 0 100 80\""), std::string::npos);
    // Background rectangle, white by default.
    EXPECT_NE(svg.find("<rect x=\"0\" y=\"0\" width=\"100\" height=\"80\" fill=\"#ffffff\"/>"),
              std::string::npos);
    // Both groups, hidden first, each with its own polyline.
    const size_t hid = svg.find("<g id=\"hidden\""), vis = svg.find("<g id=\"visible\"");
    ASSERT_NE(hid, std::string::npos);
    ASSERT_NE(vis, std::string::npos);
    EXPECT_LT(hid, vis);
    const size_t vline = svg.find("<polyline class=\"silhouette\" points=\"10,10 90,10\"/>");
    const size_t hline =
        svg.find("<polyline class=\"crease\" points=\"10,20.25 50.5,20.125 90,70\"/>");
    ASSERT_NE(vline, std::string::npos);
    ASSERT_NE(hline, std::string::npos);
    EXPECT_GT(hline, hid);
    EXPECT_LT(hline, vis);
    EXPECT_GT(vline, vis);
    // Group attributes.
    EXPECT_NE(svg.find("<g id=\"hidden\" fill=\"none\" stroke=\"#808080\" stroke-width=\"1\" "
                       "stroke-linecap=\"round\" stroke-linejoin=\"round\" "
                       "stroke-dasharray=\"4 3\">"),
              std::string::npos)
        << svg;
    EXPECT_NE(svg.find("<g id=\"visible\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\" "
                       "stroke-linecap=\"round\" stroke-linejoin=\"round\">"),
              std::string::npos)
        << svg;
    EXPECT_EQ(count(svg, "<polyline"), 2u);
    EXPECT_EQ(count(svg, "</g>"), 2u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    // No opacity attributes for opaque colours.
    EXPECT_EQ(svg.find("opacity"), std::string::npos);
}

TEST(Svg, NoHiddenGroupWithoutHiddenLines) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 10}, {90, 10}});
    const std::string svg = lw::svg_document(d, lw::Style{});
    EXPECT_EQ(svg.find("hidden"), std::string::npos);
    EXPECT_EQ(svg.find("dasharray"), std::string::npos);
    EXPECT_NE(svg.find("<g id=\"visible\""), std::string::npos);
}

TEST(Svg, EmptyDrawingStillHasVisibleGroup) {
    const lw::Drawing d = make_drawing(64, 32);
    lw::Style s;
    s.background.reset();
    const std::string svg = lw::svg_document(d, s);
    EXPECT_NE(svg.find("<g id=\"visible\""), std::string::npos);
    EXPECT_EQ(svg.find("<polyline"), std::string::npos);
    EXPECT_EQ(svg.find("<rect"), std::string::npos);  // transparent: no background
}

TEST(Svg, NumberFormatting) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{1.5, 0.0}, {1e-7, -1e-7}, {-0.0001, -0.0}, {3.0, 12.5}, {2.00049, -7.25},
                 {99.9999, 0.1}});
    const std::string svg = lw::svg_document(d, lw::Style{});
    EXPECT_NE(svg.find("points=\"1.5,0 0,0 0,0 3,12.5 2,-7.25 100,0.1\""), std::string::npos)
        << svg;
    EXPECT_EQ(svg.find("-0,"), std::string::npos);
    EXPECT_EQ(svg.find(",-0 "), std::string::npos);
    EXPECT_EQ(svg.find("e-7"), std::string::npos);
}

TEST(Svg, StyleOptions) {
    lw::Drawing d = make_drawing(10, 10);
    add_line(d, {{1, 1}, {9, 9}}, true, lw::EdgeKind::boundary);
    add_line(d, {{1, 9}, {9, 1}}, false, lw::EdgeKind::intersection);
    lw::Style s;
    s.visible = lw::parse_color("#ff000080");
    s.hidden = lw::parse_color("blue");
    s.stroke_px = 2.25;
    s.hidden_stroke_px = 0.5;
    s.hidden_dash = {2.5};  // odd count: repeated, as SVG does
    s.background = lw::parse_color("#00ff0040");
    const std::string svg = lw::svg_document(d, s);
    EXPECT_NE(svg.find("fill=\"#00ff00\" fill-opacity=\"0.251\""), std::string::npos) << svg;
    EXPECT_NE(svg.find("stroke=\"#ff0000\" stroke-width=\"2.25\""), std::string::npos);
    EXPECT_NE(svg.find("opacity=\"0.502\""), std::string::npos);
    EXPECT_NE(svg.find("stroke=\"#0000ff\" stroke-width=\"0.5\""), std::string::npos);
    EXPECT_NE(svg.find("stroke-dasharray=\"2.5 2.5\""), std::string::npos);
    EXPECT_NE(svg.find("class=\"boundary\""), std::string::npos);
    EXPECT_NE(svg.find("class=\"intersection\""), std::string::npos);
    // Solid hidden lines: no dash array at all.
    s.hidden_dash.clear();
    EXPECT_EQ(lw::svg_document(d, s).find("dasharray"), std::string::npos);
}

TEST(Svg, Deterministic) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10.123456, 10}, {90, 10.0000001}});
    add_line(d, {{1, 2}, {3, 4}}, false);
    EXPECT_EQ(lw::svg_document(d, lw::Style{}), lw::svg_document(d, lw::Style{}));
}

// ---------------------------------------------------------------- PNG --

TEST(Png, HorizontalLineRows) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40}, {90, 40}});
    const Image img = decode(lw::png_image(d, bw_style(2.0)));
    ASSERT_EQ(img.w, 100);
    ASSERT_EQ(img.h, 80);
    for (int x = 12; x <= 88; ++x) {
        for (int y : {39, 40}) {
            EXPECT_EQ(img.r(x, y), 0) << x << "," << y;
            EXPECT_EQ(img.a(x, y), 255);
        }
    }
    // Rows 38 and 41 are untouched everywhere, caps included.
    for (int x = 0; x < 100; ++x)
        for (int y : {38, 41}) EXPECT_EQ(img.r(x, y), 255) << x << "," << y;
    // Far away: background.
    EXPECT_EQ(img.r(50, 10), 255);
    EXPECT_EQ(img.a(50, 10), 255);
}

TEST(Png, HalfCoveredPixel) {
    // A 2 px line along y = 40.5 covers [39.5, 41.5]: rows 39 and 41 half.
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40.5}, {90, 40.5}});
    const Image img = decode(lw::png_image(d, bw_style(2.0)));
    for (int x = 12; x <= 88; ++x) {
        EXPECT_NEAR(img.r(x, 39), 127.5, 1.0) << x;
        EXPECT_NEAR(img.r(x, 41), 127.5, 1.0) << x;
        EXPECT_EQ(img.r(x, 40), 0) << x;
    }
}

TEST(Png, RoundCap) {
    // r = 2 around (20,40)-(60,40): the cap reaches x = 62, no further.
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{20, 40}, {60, 40}});
    const Image img = decode(lw::png_image(d, bw_style(4.0)));
    EXPECT_EQ(img.r(60, 39), 0);
    EXPECT_EQ(img.r(60, 40), 0);
    EXPECT_LT(img.r(61, 39), 128);  // most of it within 2 of (60,40)
    EXPECT_LT(img.r(61, 40), 128);
    EXPECT_EQ(img.r(62, 39), 255);  // beyond the cap
    EXPECT_EQ(img.r(62, 40), 255);
    // Round, not square: the corner pixel (61,38) is only partly covered.
    EXPECT_GT(img.r(61, 38), 0);
    EXPECT_LT(img.r(61, 38), 255);
    // Same at the start of the line.
    EXPECT_LT(img.r(18, 39), 128);
    EXPECT_EQ(img.r(17, 39), 255);
}

TEST(Png, DashGaps) {
    // Dash 4, gap 4, 1 px wide along y = 40.5 from x = 10: dashes cover
    // [10,14], [18,22], ... plus caps of 0.5.
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40.5}, {90, 40.5}}, false);
    lw::Style s = bw_style(1.0);
    s.hidden_dash = {4.0, 4.0};
    const Image img = decode(lw::png_image(d, s));
    for (int x : {10, 11, 12, 13, 18, 19, 20, 21, 26, 29}) EXPECT_EQ(img.r(x, 40), 0) << x;
    for (int x : {15, 16, 23, 24, 31, 32}) EXPECT_EQ(img.r(x, 40), 255) << x;
    EXPECT_EQ(img.r(20, 39), 255);
    EXPECT_EQ(img.r(20, 41), 255);
}

TEST(Png, DashContinuesAcrossCorner) {
    // (10,40.5) -> (13.5,40.5) -> (13.5,60.5), dash 4 gap 4: the first dash
    // turns the corner and ends at y = 41; then gap to y = 45, dash to 49,
    // gap to 53, dash to 57 (caps 0.5 more each side).
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40.5}, {13.5, 40.5}, {13.5, 60.5}}, false);
    lw::Style s = bw_style(1.0);
    s.hidden_dash = {4.0, 4.0};
    const Image img = decode(lw::png_image(d, s));
    for (int y : {45, 46, 47, 48, 53, 54, 55, 56}) EXPECT_EQ(img.r(13, y), 0) << y;
    for (int y : {42, 43, 50, 51, 58, 59}) EXPECT_EQ(img.r(13, y), 255) << y;
    for (int x : {10, 11, 12}) EXPECT_EQ(img.r(x, 40), 0) << x;
}

TEST(Png, ZeroLengthDashesAreDots) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40.5}, {30, 40.5}}, false);
    lw::Style s = bw_style(2.0);
    s.hidden_dash = {0.0, 5.0};
    const Image img = decode(lw::png_image(d, s));
    for (int x : {10, 15, 20, 25}) {
        EXPECT_EQ(img.r(x, 40), 0) << x;      // right of the dot centre
        EXPECT_EQ(img.r(x - 1, 40), 0) << x;  // left of it
    }
    for (int x : {12, 17, 22, 27}) EXPECT_EQ(img.r(x, 40), 255) << x;
}

TEST(Png, TransparentBackground) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40.5}, {90, 40.5}});
    lw::Style s = bw_style(2.0);
    s.visible = {200, 100, 50, 255};
    s.background.reset();
    const Image img = decode(lw::png_image(d, s));
    EXPECT_EQ(img.a(50, 10), 0);
    EXPECT_EQ(img.a(0, 0), 0);
    // Fully covered: the colour, opaque.
    EXPECT_EQ(img.a(50, 40), 255);
    EXPECT_EQ(img.at(50, 40)[0], 200);
    // Half covered: half alpha, the same straight colour.
    EXPECT_NEAR(img.a(50, 39), 127.5, 1.0);
    EXPECT_EQ(img.at(50, 39)[0], 200);
    EXPECT_EQ(img.at(50, 39)[1], 100);
    EXPECT_EQ(img.at(50, 39)[2], 50);
}

TEST(Png, LayerIsAUnion) {
    // Two overlapping half-transparent lines blend once, not twice.
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40.5}, {90, 40.5}});
    add_line(d, {{50, 40.5}, {90, 40.5}});
    lw::Style s = bw_style(2.0);
    s.visible = {0, 0, 0, 128};
    const Image img = decode(lw::png_image(d, s));
    EXPECT_EQ(img.r(30, 40), img.r(70, 40));
    EXPECT_NEAR(img.r(30, 40), 127, 1);
}

TEST(Png, HiddenUnderVisible) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{10, 40.5}, {90, 40.5}}, false);
    add_line(d, {{10, 40.5}, {90, 40.5}}, true);
    lw::Style s = bw_style(2.0);
    s.hidden = {255, 0, 0, 255};
    s.hidden_dash.clear();
    const Image img = decode(lw::png_image(d, s));
    EXPECT_EQ(img.r(50, 40), 0);  // black over red
}

TEST(Png, OutsideAndHugeCoordinates) {
    lw::Drawing d = make_drawing(100, 80);
    add_line(d, {{-1e12, 40}, {1e12, 40}});                  // through the image
    add_line(d, {{-1e9, -1e9}, {-2e9, 5e8}, {-1e300, 1e300}});  // never near it
    add_line(d, {{-50, -50}, {150, 130}}, false);             // diagonal, dashed
    add_line(d, {{1e15, 20}, {-1e15, 20.5}}, false);           // dashed, huge
    add_line(d, {{-4e299, 3e299}, {4e299, -3e299}}, false);    // dashed, enormous
    add_line(d, {{100, 80}, {100, 80}});                      // zero length at the corner
    const Image img = decode(lw::png_image(d, bw_style(2.0)));
    for (int x = 0; x < 100; ++x) EXPECT_EQ(img.r(x, 40), 0) << x;
    EXPECT_EQ(img.r(0, 39), 0);
    EXPECT_EQ(img.r(99, 40), 0);
    EXPECT_LT(img.r(99, 79), 255);  // quarter of the dot at (100,80)
}

TEST(Png, Deterministic) {
    lw::Drawing d = make_drawing(64, 48);
    add_line(d, {{3.3, 4.4}, {60.1, 40.7}, {10, 47}});
    add_line(d, {{1, 47}, {63, 1}}, false);
    const auto a = lw::png_image(d, lw::Style{});
    const auto b = lw::png_image(d, lw::Style{});
    EXPECT_EQ(a, b);
    ASSERT_GT(a.size(), 8u);
    EXPECT_EQ(a[1], 'P');
    EXPECT_EQ(a[2], 'N');
    EXPECT_EQ(a[3], 'G');
}

// The encoder writes the fewest bytes a pixel that hold the image exactly,
// and decoding gives back every RGBA byte.
TEST(Png, SmallestExactColourType) {
    struct Case {
        const char* what;
        uint8_t pixel[4];  // (0, 0)'s colour; the rest white, opaque
        uint8_t color_type;
    };
    const Case cases[] = {{"grey, opaque", {90, 90, 90, 255}, 0},
                          {"grey, one translucent pixel", {90, 90, 90, 254}, 4},
                          {"one pixel not grey (G off by 1)", {90, 91, 90, 255}, 2},
                          {"colour and alpha", {90, 90, 91, 17}, 6}};
    for (const Case& c : cases) {
        lw::Image img;
        img.width = 37;  // (odd sizes: no row or piece is a whole number of anything)
        img.height = 70;
        img.rgba.assign(size_t(img.width) * img.height * 4, 255);
        std::copy(c.pixel, c.pixel + 4, img.rgba.begin());
        for (size_t i = 4; i < img.rgba.size(); i += 4 * 7) img.rgba[i] = img.rgba[i + 1] = img.rgba[i + 2] = uint8_t(i % 256);
        const std::vector<uint8_t> png = lw::encode_png(img, 3);
        ASSERT_GT(png.size(), 26u);
        EXPECT_EQ(png[24], 8) << c.what;
        EXPECT_EQ(png[25], c.color_type) << c.what;
        EXPECT_EQ(lw::decode_png(png).rgba, img.rgba) << c.what;
        EXPECT_EQ(lw::encode_png(img, 1), png) << c.what;  // the same bytes for any thread count
    }
    // A black drawing on white is grey, and a quarter of RGBA's bytes
    // before compression; without a background it keeps its alpha.
    lw::Drawing d = make_drawing(64, 48);
    add_line(d, {{3.3, 4.4}, {60.1, 40.7}, {10, 47}});
    EXPECT_EQ(lw::png_image(d, lw::Style{})[25], 0);
    lw::Style clear;
    clear.background.reset();
    EXPECT_EQ(lw::png_image(d, clear)[25], 4);
}

TEST(Png, InvalidSize) {
    EXPECT_THROW(lw::png_image(make_drawing(0, 10), lw::Style{}), lw::Error);
    EXPECT_THROW(lw::png_image(make_drawing(10, -1), lw::Style{}), lw::Error);
}

// --------------------------------------------------------------- JSON --

lw::Drawing json_drawing(bool ortho) {
    lw::Drawing d = make_drawing(320, 240);
    d.camera.orthographic = ortho;
    d.camera.yfov_deg = 40.0;
    d.camera.ymag = 2.5;
    d.camera.near = 0.01;
    d.camera.frame.C = {1.0, 2.0, 3.0};
    d.camera.frame.t_hat = {0.0, 0.0, -1.0};
    d.camera.frame.e1 = {1.0, 0.0, 0.0};
    d.camera.frame.e2 = {0.0, 1.0, 0.0};
    d.camera.frame.e3 = {0.0, 0.0, 1.0};
    add_line(d, {{0.1 + 0.2, 1.0 / 3.0}, {320, 240}}, true, lw::EdgeKind::silhouette, 7);
    add_line(d, {{5, 6}, {7, 8}, {9, 10}}, false, lw::EdgeKind::crease, 12);
    return d;
}

TEST(Json, PerspectiveKeysAndValues) {
    const lw::Drawing d = json_drawing(false);
    const std::string text = lw::json_document(d);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    const auto j = nlohmann::json::parse(text);
    EXPECT_EQ(j["generator"], std::string("linework ") + lw::kVersion);
    EXPECT_EQ(j["image"]["width"], 320);
    EXPECT_EQ(j["image"]["height"], 240);
    const auto& c = j["camera"];
    EXPECT_EQ(c["eye"], nlohmann::json::array({1.0, 2.0, 3.0}));
    EXPECT_EQ(c["e1"], nlohmann::json::array({1.0, 0.0, 0.0}));
    EXPECT_EQ(c["e2"], nlohmann::json::array({0.0, 1.0, 0.0}));
    EXPECT_EQ(c["e3"], nlohmann::json::array({0.0, 0.0, 1.0}));
    EXPECT_EQ(c["t_hat"], nlohmann::json::array({0.0, 0.0, -1.0}));
    EXPECT_EQ(c["projection"], "perspective");
    EXPECT_EQ(c["yfov_deg"], 40.0);
    EXPECT_TRUE(c.contains("ymag"));
    EXPECT_TRUE(c["ymag"].is_null());
    EXPECT_EQ(c["near"], 0.01);
    EXPECT_EQ(c["handedness"], "right");
    ASSERT_EQ(j["lines"].size(), 2u);
    const auto& l0 = j["lines"][0];
    EXPECT_EQ(l0["points"].size(), 2u);
    EXPECT_EQ(l0["points"][0][0].get<double>(), 0.1 + 0.2);  // round trip exact
    EXPECT_EQ(l0["points"][0][1].get<double>(), 1.0 / 3.0);
    EXPECT_EQ(l0["points"][1], nlohmann::json::array({320.0, 240.0}));
    EXPECT_EQ(l0["visible"], true);
    EXPECT_EQ(l0["kind"], "silhouette");
    EXPECT_EQ(l0["edge"], 7);
    const auto& l1 = j["lines"][1];
    EXPECT_EQ(l1["points"].size(), 3u);
    EXPECT_EQ(l1["visible"], false);
    EXPECT_EQ(l1["kind"], "crease");
    EXPECT_EQ(l1["edge"], 12);
    // One line object per text line.
    EXPECT_EQ(count(text, "\n"), 4u);
    EXPECT_EQ(text, lw::json_document(d));
}

TEST(Json, OrthographicLeftHanded) {
    lw::Drawing d = json_drawing(true);
    d.camera.frame.left_handed = true;
    d.lines.clear();
    const auto j = nlohmann::json::parse(lw::json_document(d));
    EXPECT_EQ(j["camera"]["projection"], "orthographic");
    EXPECT_TRUE(j["camera"]["yfov_deg"].is_null());
    EXPECT_EQ(j["camera"]["ymag"], 2.5);
    EXPECT_EQ(j["camera"]["handedness"], "left");
    EXPECT_TRUE(j["lines"].is_array());
    EXPECT_TRUE(j["lines"].empty());
}

TEST(Json, NonFiniteThrows) {
    lw::Drawing d = json_drawing(false);
    d.lines[1].points[1].x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(lw::json_document(d), lw::Error);
    d = json_drawing(false);
    d.camera.frame.e1.y = std::numeric_limits<double>::infinity();
    EXPECT_THROW(lw::json_document(d), lw::Error);
}

// ---------------------------------------------------------- atomic write --

TEST(WriteFileAtomic, WritesAndReplaces) {
    TempDir dir;
    const fs::path p = dir.path / "out.svg";
    lw::write_file_atomic(p.string(), "first");
    EXPECT_EQ(slurp(p), "first");
    lw::write_file_atomic(p.string(), std::string("second\0bytes", 12));
    EXPECT_EQ(slurp(p), std::string("second\0bytes", 12));
    lw::write_file_atomic(p.string(), "");
    EXPECT_EQ(slurp(p), "");
    EXPECT_EQ(temp_files_in(dir.path), 0u);
    // Mode: 0666 less the umask, as for any new file.
    const mode_t mask = ::umask(022);
    ::umask(mask);
    struct stat st {};
    ASSERT_EQ(::stat(p.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666u & ~mask);
}

TEST(WriteFileAtomic, MissingDirectoryThrowsAndLeavesNothing) {
    TempDir dir;
    const fs::path p = dir.path / "nope" / "out.png";
    try {
        lw::write_file_atomic(p.string(), "x");
        FAIL() << "no throw";
    } catch (const lw::Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("cannot write " + p.string() + ": ", 0), 0u)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(dir.path / "nope"));
    EXPECT_EQ(temp_files_in(dir.path), 0u);
}

TEST(WriteFileAtomic, DirectoryTargetThrowsAndIsIntact) {
    TempDir dir;
    const fs::path sub = dir.path / "target";
    fs::create_directories(sub);
    std::ofstream(sub / "keep.txt") << "keep";
    EXPECT_THROW(lw::write_file_atomic(sub.string(), "x"), lw::Error);
    EXPECT_TRUE(fs::is_directory(sub));
    EXPECT_EQ(slurp(sub / "keep.txt"), "keep");
    EXPECT_EQ(temp_files_in(dir.path), 0u);
    EXPECT_EQ(temp_files_in(sub), 0u);
}

}  // namespace

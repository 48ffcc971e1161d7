// Hostile input: files written here to break the loader or the renderer
// (NaN and huge coordinates, degenerate, duplicate and coplanar triangles,
// cycles, indices and views past their ends, lying GLB chunks, empty and
// tiny files, a directory, an unwritable output, counts and buffers far
// beyond the caps). Each one draws finite lines or is one clean refusal
// naming the object; never a crash, a NaN in an output, or a huge
// allocation. Through the library (lw::load_gltf_bytes) and the CLI.
#include "cli_run.hpp"
#include "linework/linework.hpp"
#include "load_bytes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <regex>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// ------------------------------------------------------------ builders --

struct Bytes {
    std::vector<uint8_t> data;
    void u8(uint8_t v) { data.push_back(v); }
    void u16(uint16_t v) { u8(uint8_t(v)), u8(uint8_t(v >> 8)); }
    void u32(uint32_t v) { u16(uint16_t(v)), u16(uint16_t(v >> 16)); }
    void f32(float f) { u32(std::bit_cast<uint32_t>(f)); }
    void text(std::string_view s) { data.insert(data.end(), s.begin(), s.end()); }
    void pad4(uint8_t with = 0) { while (data.size() % 4) u8(with); }
};

std::string base64(const std::vector<uint8_t>& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < in.size(); i += 3) {
        const uint32_t v = uint32_t(in[i]) << 16 | (i + 1 < in.size() ? in[i + 1] << 8 : 0) | (i + 2 < in.size() ? in[i + 2] : 0);
        for (size_t k6 = 0; k6 < 4; ++k6) out += i + k6 <= in.size() ? k[(v >> (18 - 6 * k6)) & 63] : '=';
    }
    return out;
}

// One mesh of float positions and u16 indices on one node, in one data: buffer.
json mesh_doc(const std::vector<float>& positions, const std::vector<uint16_t>& indices) {
    Bytes b;
    for (float f : positions) b.f32(f);
    const size_t idx = b.data.size();
    for (uint16_t i : indices) b.u16(i);
    b.pad4();
    return {{"asset", {{"version", "2.0"}}},
            {"buffers", {{{"byteLength", b.data.size()},
                          {"uri", "data:application/octet-stream;base64," + base64(b.data)}}}},
            {"bufferViews", {{{"buffer", 0}, {"byteLength", idx}}, {{"buffer", 0}, {"byteOffset", idx}, {"byteLength", indices.size() * 2}}}},
            {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", positions.size() / 3}, {"type", "VEC3"}},
                           {{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"scenes", {{{"nodes", {0}}}}}};
}

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// A GLB of `json_text` (padded with spaces) and `bin` (padded with zeros);
// `fix` may then edit the bytes (offsets: 12 JSON chunk header, 20 JSON).
std::vector<uint8_t> glb(std::string json_text, std::vector<uint8_t> bin) {
    while (json_text.size() % 4) json_text += ' ';
    while (bin.size() % 4) bin.push_back(0);
    Bytes g;
    g.text("glTF");
    g.u32(2);
    g.u32(uint32_t(12 + 8 + json_text.size() + (bin.empty() ? 0 : 8 + bin.size())));
    g.u32(uint32_t(json_text.size()));
    g.u32(0x4E4F534A);
    g.text(json_text);
    if (!bin.empty()) {
        g.u32(uint32_t(bin.size()));
        g.u32(0x004E4942);
        g.data.insert(g.data.end(), bin.begin(), bin.end());
    }
    return g.data;
}

void put32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + size_t(i)] = uint8_t(v >> (8 * i));
}

std::vector<uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

// ------------------------------------------------------------- running --

// The message of the lw::Error loading `bytes` as `name` throws, or "" when it loads.
std::string refusal(const std::vector<uint8_t>& bytes, const std::string& name = "h.gltf") {
    try {
        (void)lw::load_gltf_bytes(bytes, name, "/nonexistent-linework-hostile");
    } catch (const lw::Error& e) {
        return e.what();
    }
    return "";
}
std::string refusal(const json& doc) { return refusal(bytes_of(doc.dump())); }

lw::Scene loaded(const json& doc) { return lw::load_gltf_bytes(bytes_of(doc.dump()), "h.gltf", ""); }

// An orthographic view down -Z onto the origin, 100 px a scene unit.
lw::Drawing draw_front(const lw::Scene& s) {
    lw::ViewRequest v;
    v.eye = lw::dvec3(0, 0, 10);
    v.target = lw::dvec3(0, 0, 0);
    v.ortho = 1.0;
    v.width = 200;
    v.height = 200;
    lw::RenderOptions opt;
    opt.keep_hidden = true;
    opt.threads = 1;
    return lw::render(s, lw::choose_camera(s, v), opt);
}

// Finite points, no NaN or infinity in the SVG and JSON text, and every
// JSON point two numbers (nlohmann would write a NaN as null).
void expect_clean(const lw::Drawing& d) {
    for (const lw::Polyline& p : d.lines)
        for (lw::dvec2 q : p.points) ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
    const std::regex bad(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
    const std::string svg = lw::svg_document(d, {}), text = lw::json_document(d);
    EXPECT_FALSE(std::regex_search(svg, bad));
    EXPECT_EQ(svg.find("null"), std::string::npos);
    EXPECT_FALSE(std::regex_search(text, bad));
    const json doc = json::parse(text);  // (a range-for over json::parse(text)["lines"] would use a dead temporary)
    for (const json& line : doc["lines"])
        for (const json& pt : line["points"]) EXPECT_TRUE(pt[0].is_number() && pt[1].is_number());
}

double visible_length(const lw::Drawing& d) {
    double sum = 0.0;
    for (const lw::Polyline& p : d.lines)
        for (size_t i = 1; p.visible && i < p.points.size(); ++i) sum += glm::length(p.points[i] - p.points[i - 1]);
    return sum;
}

}  // namespace

// -------------------------------------------------------- coordinates --

TEST(Hostile, NanAndInfinityCoordinatesAreRefused) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(refusal(mesh_doc({0, 0, 0, nan, 0, 0, 0, 1, 0}, {0, 1, 2})), "h.gltf: /accessors/0: element 1 is not finite");
    EXPECT_EQ(refusal(mesh_doc({0, 0, 0, 1, 0, 0, 0, -inf, 0}, {0, 1, 2})), "h.gltf: /accessors/0: element 2 is not finite");
    // JSON has no NaN; a number too big for a double is a JSON error.
    json doc = mesh_doc(kTriangle, {0, 1, 2});
    const std::string text = std::regex_replace(doc.dump(), std::regex(R"("mesh":0)"), R"("mesh":0,"translation":[1e999,0,0])");
    EXPECT_EQ(refusal(bytes_of(text)), "h.gltf: invalid JSON: number overflow parsing '1e999'");
    // A float accessor of 3.4e38 (FLT_MAX), finite, placed by a node
    // scaled 1e300, is not finite in world space.
    doc = mesh_doc({0, 0, 0, 3.4e38f, 0, 0, 0, 1, 0}, {0, 1, 2});
    doc["nodes"][0]["scale"] = {1e300, 1, 1};
    EXPECT_EQ(refusal(doc), "h.gltf: /accessors/0: vertex 1 is not finite in world space (node /nodes/0)");
}

// Meshes are decoded and instances welded side by side (load.cpp): the
// error is still the first a loop in order meets, for any thread count.
TEST(Hostile, TheFirstBadMeshOrInstanceIsNamedWhateverTheThreads) {
    auto refusal_with = [](const json& doc, int threads) -> std::string {
        const std::string text = doc.dump();
        try {
            (void)lw::load_gltf_bytes(std::vector<uint8_t>(text.begin(), text.end()), "h.gltf", "", threads);
        } catch (const lw::Error& e) {
            return e.what();
        }
        return "";
    };
    // 80 instances of a triangle with a corner at FLT_MAX: those scaled by
    // 1e300 are not finite in world space. 80 is more than a batch (64).
    json doc = mesh_doc({0, 0, 0, 3.4e38f, 0, 0, 0, 1, 0}, {0, 1, 2});
    doc["nodes"] = json::array();
    doc["scenes"][0]["nodes"] = json::array();
    for (int i = 0; i < 80; ++i) {
        doc["nodes"].push_back({{"mesh", 0}, {"translation", {0, 0, i}}});
        doc["scenes"][0]["nodes"].push_back(i);
    }
    for (int threads : {1, 2, 3, 8}) EXPECT_EQ(refusal_with(doc, threads), "") << threads;
    doc["nodes"][70]["scale"] = {1e300, 1, 1};
    for (int threads : {1, 2, 3, 8})
        EXPECT_EQ(refusal_with(doc, threads), "h.gltf: /accessors/0: vertex 1 is not finite in world space (node /nodes/70)");
    doc["nodes"][7]["scale"] = {1e300, 1, 1};
    doc["nodes"][9]["scale"] = {1e300, 1, 1};
    for (int threads : {1, 2, 3, 8})
        EXPECT_EQ(refusal_with(doc, threads), "h.gltf: /accessors/0: vertex 1 is not finite in world space (node /nodes/7)");

    // Five meshes, each its own POSITION accessor; the bad ones are NaN.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    json meshes = mesh_doc({0, 0, 0, 1, 0, 0, 0, 1, 0, nan, 0, 0}, {0, 1, 2});
    meshes["accessors"][0]["count"] = 3;  // the good corners
    meshes["accessors"].push_back({{"bufferView", 0}, {"byteOffset", 12}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
    meshes["meshes"] = json::array();
    meshes["nodes"] = json::array();
    for (int i = 0; i < 5; ++i) {
        meshes["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}});
        meshes["nodes"].push_back({{"mesh", i}});
    }
    meshes["scenes"][0]["nodes"] = {0, 1, 2, 3, 4};
    for (int threads : {1, 2, 8}) EXPECT_EQ(refusal_with(meshes, threads), "") << threads;
    meshes["meshes"][4]["primitives"][0]["attributes"]["POSITION"] = 2;
    for (int threads : {1, 2, 8}) EXPECT_EQ(refusal_with(meshes, threads), "h.gltf: /accessors/2: element 2 is not finite");
    meshes["meshes"][1]["primitives"][0]["attributes"]["POSITION"] = 2;
    meshes["meshes"][3]["primitives"][0]["mode"] = 0;  // POINTS: a remark, before or after the bad mesh
    for (int threads : {1, 2, 8}) EXPECT_EQ(refusal_with(meshes, threads), "h.gltf: /accessors/2: element 2 is not finite");
    meshes["meshes"][1]["primitives"][0]["attributes"]["POSITION"] = 0;
    meshes["meshes"][4]["primitives"][0]["attributes"]["POSITION"] = 0;
    for (int threads : {1, 2, 8}) {
        const std::string text = meshes.dump();
        const lw::Scene s = lw::load_gltf_bytes(std::vector<uint8_t>(text.begin(), text.end()), "h.gltf", "", threads);
        EXPECT_EQ(s.triangles.size(), 4u);
        EXPECT_EQ(s.notes, std::vector<std::string>{"h.gltf: /meshes/3/primitives/0: POINTS primitive ignored"});
    }
}

TEST(Hostile, HugeCoordinatesDrawOrAreRefused) {
    // 1e10: the unit triangle's outline, 1e10 times as big, seen
    // orthographically at 100 px a 1e10: legs of 100 px, hypotenuse 141.42.
    const float s = 1e10f;
    const lw::Scene big = loaded(mesh_doc({0, 0, 0, s, 0, 0, 0, s, 0}, {0, 1, 2}));
    lw::ViewRequest v;
    v.eye = lw::dvec3(0, 0, 10.0 * s);
    v.target = lw::dvec3(0, 0, 0);
    v.ortho = double(s);
    v.width = v.height = 200;
    lw::RenderOptions opt;
    opt.threads = 1;
    const lw::Drawing d = lw::render(big, lw::choose_camera(big, v), opt);
    expect_clean(d);
    EXPECT_NEAR(visible_length(d), 200.0 + 100.0 * std::sqrt(2.0), 1e-6);
    // The default perspective view of it draws the three edges.
    lw::ViewRequest fit;
    fit.width = fit.height = 200;
    EXPECT_EQ(lw::render(big, lw::choose_camera(big, fit), opt).lines.size(), 3u);

    // 1e30 (near float's limit) loads, and whatever is drawn is finite.
    // (In perspective nothing is, today: paper() forms P' = C + (P - C)/s
    // with |C| ~ 1e30, which leaves no digits for (P - C)/s; reported.)
    const float h = 1e30f;
    const lw::Scene huge = loaded(mesh_doc({0, 0, 0, h, 0, 0, 0, h, 0}, {0, 1, 2}));
    ASSERT_EQ(huge.triangles.size(), 1u);
    expect_clean(lw::render(huge, lw::choose_camera(huge, fit), opt));

    // Scaled by a node to 1e200 a cross product would overflow: refused.
    json doc = mesh_doc({0, 0, 0, h, 0, 0, 0, h, 0}, {0, 1, 2});
    doc["nodes"][0]["scale"] = {1e170, 1e170, 1e170};
    EXPECT_EQ(refusal(doc), "h.gltf: /accessors/0: vertex 1 is beyond 1e100 in world space (node /nodes/0)");
}

// ------------------------------------------------------------ triangles --

TEST(Hostile, DegenerateDuplicateAndCoplanarTriangles) {
    // The unit right triangle, seen face on at 100 px a unit: legs of 100
    // px and a hypotenuse of 141.42 px.
    const double outline = 200.0 + 100.0 * std::sqrt(2.0);
    const lw::Drawing one = draw_front(loaded(mesh_doc(kTriangle, {0, 1, 2})));
    EXPECT_NEAR(visible_length(one), outline, 1e-9);

    // Zero-area ones (a repeated index, three collinear points, a vertex
    // equal to another after welding) are dropped before anything else.
    const lw::Scene deg = loaded(mesh_doc({0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 0, 0, 0},
                                          {0, 1, 2, 0, 0, 1, 0, 1, 3, 0, 4, 1}));
    EXPECT_EQ(deg.triangles.size(), 1u);
    EXPECT_EQ(deg.positions.size(), 3u);  // vertex 3 only in a dropped one; 4 welded to 0
    EXPECT_NEAR(visible_length(draw_front(deg)), outline, 1e-9);

    // The same triangle twice, once reversed: each edge has two faces at a
    // fold of pi (a crease), so the same outline is drawn.
    const lw::Drawing twice = draw_front(loaded(mesh_doc(kTriangle, {0, 1, 2, 0, 2, 1})));
    expect_clean(twice);
    EXPECT_NEAR(visible_length(twice), outline, 1e-9);

    // Two coplanar half-unit squares overlapping by half (x in [0, 0.5] and
    // [0.25, 0.75], both inside the view): every line finite, the union's
    // outline drawn, and at most both squares' outlines. (Each inner edge's
    // midpoint lies on the other square: paired as a T-junction edge of fold
    // 0 (conv. 4); today 300 px, one inner edge drawing as a contour because
    // its partner's farthest vertex is a tie.)
    const lw::Drawing flat = draw_front(loaded(mesh_doc(
        {0, 0, 0, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0, 0.5f, 0, 0.25f, 0, 0, 0.75f, 0, 0, 0.75f, 0.5f, 0, 0.25f, 0.5f, 0},
        {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7})));
    expect_clean(flat);
    EXPECT_GE(visible_length(flat), 250.0 - 1e-6);  // the union's outline: 0.75 + 0.5 + 0.75 + 0.5 units
    EXPECT_LE(visible_length(flat), 400.0 + 1e-6);  // both squares' outlines
}

// ------------------------------------------------------------ structure --

TEST(Hostile, NodeCycleIndexPastEndShortBuffer) {
    json cycle = mesh_doc(kTriangle, {0, 1, 2});
    cycle["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {2}}}, {{"children", {1}}}};
    EXPECT_EQ(refusal(cycle), "h.gltf: /nodes/1: node has two parents (/nodes/0 and /nodes/2)");
    cycle["nodes"][0].erase("children");
    EXPECT_EQ(refusal(cycle), "h.gltf: /nodes/1: node is its own ancestor (a cycle in the node hierarchy)");

    // Empty lists glTF requires items in draw nothing silently: refused.
    json empty = mesh_doc(kTriangle, {0, 1, 2});
    empty["nodes"][0]["children"] = json::array();
    EXPECT_EQ(refusal(empty), "h.gltf: /nodes/0/children: must not be an empty array");
    empty["scenes"] = json::array();
    EXPECT_EQ(refusal(empty), "h.gltf: /scenes: must not be an empty array");

    EXPECT_EQ(refusal(mesh_doc(kTriangle, {0, 1, 3})),
              "h.gltf: /accessors/1: index 3 at 2 is out of range (the primitive has 3 vertices)");
    json past = mesh_doc(kTriangle, {0, 1, 2});
    past["accessors"][1]["count"] = 4;  // 8 bytes of a 6-byte view
    EXPECT_EQ(refusal(past), "h.gltf: /accessors/1: needs 8 bytes of bufferView /bufferViews/1, which has 6");

    json shorter = mesh_doc(kTriangle, {0, 1, 2});
    shorter["bufferViews"][1]["byteLength"] = 600;
    EXPECT_EQ(refusal(shorter), "h.gltf: /bufferViews/1: range exceeds buffer /buffers/0 (needs 636 bytes, has 44)");
    shorter = mesh_doc(kTriangle, {0, 1, 2});
    shorter["buffers"][0]["byteLength"] = 48;  // the data: URI has 44
    EXPECT_EQ(refusal(shorter), "h.gltf: /buffers/0: has 44 bytes of data, byteLength is 48");
}

TEST(Hostile, DeepJsonIsRefusedWithoutRecursion) {
    // 100,000 nested arrays where a count belongs: no stack overflow when
    // the message shows the value.
    json doc = mesh_doc(kTriangle, {0, 1, 2});
    const std::string text = std::regex_replace(doc.dump(), std::regex(R"("count":3,)"),
                                                "\"count\":" + std::string(100000, '[') + std::string(100000, ']') + ",",
                                                std::regex_constants::format_first_only);
    EXPECT_EQ(refusal(bytes_of(text)), "h.gltf: /accessors/0/count: expected a non-negative integer, got an array");
}

// ----------------------------------------------------------------- GLB --

TEST(Hostile, GlbChunkLengthsThatLie) {
    json doc = mesh_doc(kTriangle, {0, 1, 2});
    Bytes bin;
    for (float f : kTriangle) bin.f32(f);
    for (uint16_t i : {0, 1, 2}) bin.u16(i);
    doc["buffers"][0] = {{"byteLength", bin.data.size()}};
    const std::vector<uint8_t> good = glb(doc.dump(), bin.data);
    ASSERT_EQ(refusal(good, "h.glb"), "");
    const uint32_t json_len = uint32_t(good[12] | good[13] << 8 | good[14] << 16 | good[15] << 24);
    const size_t bin_header = 20 + json_len;

    std::vector<uint8_t> b = good;
    put32(b, 12, json_len + 1000);  // JSON chunk past the end
    EXPECT_EQ(refusal(b, "h.glb").rfind("h.glb: GLB ", 0), 0u) << refusal(b, "h.glb");
    b = good;
    put32(b, 12, 0xFFFFFFF0u);  // JSON chunk length that wraps a 32-bit sum
    EXPECT_EQ(refusal(b, "h.glb").rfind("h.glb: GLB ", 0), 0u) << refusal(b, "h.glb");
    b = good;
    put32(b, bin_header, 0xFFFFFFFCu);  // BIN chunk 4 GiB long
    EXPECT_EQ(refusal(b, "h.glb").rfind("h.glb: GLB ", 0), 0u) << refusal(b, "h.glb");
    b = good;
    put32(b, 8, 1u << 31);  // the header's total length
    EXPECT_EQ(refusal(b, "h.glb"), "h.glb: GLB declares 2147483648 bytes, the file has " + std::to_string(good.size()));
    b = good;
    put32(b, bin_header, 8);  // BIN shorter than the buffer's byteLength, then junk
    EXPECT_NE(refusal(b, "h.glb"), "");
    b.assign(good.begin(), good.begin() + 19);  // cut inside the first chunk header
    EXPECT_EQ(refusal(b, "h.glb").rfind("h.glb: GLB ", 0), 0u) << refusal(b, "h.glb");
}

// ---------------------------------------------------------------- files --

TEST(Hostile, TinyFilesAndBadPathsThroughTheCli) {
    const fs::path dir = lwtest::scratch_dir("hostile-files");
    auto write = [&](const char* name, const std::string& text) {
        std::ofstream(dir / name, std::ios::binary) << text;
        return (dir / name).string();
    };
    const std::string out = (dir / "out.svg").string();
    struct Case {
        std::string input, expected;
    };
    const std::string empty = write("empty.gltf", ""), one = write("one.gltf", "{"), oneb = write("one.glb", "g");
    const std::vector<Case> cases = {
        {empty, empty + ": empty file"},
        {one, one + ": invalid JSON: "},
        {oneb, oneb + ": not a GLB file (it does not start with \"glTF\")"},
        {dir.string(), dir.string() + ": is a directory, not a glTF file"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.input);
        const lwtest::Run r = lwtest::linework("render " + c.input + " -o " + out, dir);
        EXPECT_EQ(r.status, 1);
        EXPECT_EQ(r.err.rfind("linework: " + c.expected, 0), 0u) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
    // An output nobody can write: one message, exit 1, nothing left behind.
    const std::string tri = write("tri.gltf", mesh_doc(kTriangle, {0, 1, 2}).dump());
    const lwtest::Run r = lwtest::linework("render " + tri + " -o " + (dir / "no/such/dir/out.svg").string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("no/such/dir/out.svg"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "no"));
    fs::remove_all(dir);
}

// ----------------------------------------------------------------- caps --

TEST(Hostile, HugeClaimsAreRefusedBeforeAllocating) {
    // Each claims gigabytes; each is refused at once (a clean message well
    // within a second: nothing of that size is allocated or read).
    const auto t0 = std::chrono::steady_clock::now();
    json doc = mesh_doc(kTriangle, {0, 1, 2});
    doc["accessors"][0]["count"] = uint64_t{1} << 32;  // 2^32 vertices
    EXPECT_EQ(refusal(doc), "h.gltf: /accessors/0/count: count 4294967296 is not in [1, 2^28]");

    doc = mesh_doc(kTriangle, {0, 1, 2});
    doc["accessors"][0].erase("bufferView");  // 2^28 zero vertices need no bytes, but are not backed by the file
    doc["accessors"][0]["count"] = uint64_t{1} << 28;
    EXPECT_EQ(refusal(doc), "h.gltf: /accessors/0/count: count 268435456 without bufferView exceeds the file's data");

    doc = mesh_doc(kTriangle, {0, 1, 2});
    doc["buffers"].push_back({{"byteLength", uint64_t{10} << 30}, {"uri", "ten.bin"}});  // a 10 GiB file that is not there
    EXPECT_EQ(refusal(doc), "h.gltf: /buffers/1/uri: cannot read 'ten.bin': no such file");

    doc = mesh_doc(kTriangle, {0, 1, 2});
    doc["buffers"][0]["byteLength"] = uint64_t{10} << 30;  // 10 GiB claimed by 44 bytes of data: URI
    EXPECT_EQ(refusal(doc), "h.gltf: /buffers/0: has 44 bytes of data, byteLength is 10737418240");

    doc = mesh_doc(kTriangle, {0, 1, 2});  // a 10 GiB view of a buffer without data, read
    doc["buffers"].push_back({{"byteLength", uint64_t{10} << 30}});
    doc["bufferViews"][0] = {{"buffer", 1}, {"byteLength", uint64_t{10} << 30}};
    doc["accessors"][0]["count"] = (uint64_t{10} << 30) / 12;
    EXPECT_EQ(refusal(doc), "h.gltf: /accessors/0/count: count 894784853 is not in [1, 2^28]");
    doc["accessors"][0]["count"] = 3;
    EXPECT_EQ(refusal(doc), "h.gltf: /accessors/0: its data is in /buffers/1, which has no uri");

    // 2^16 instances (EXT_mesh_gpu_instancing, a zero accessor) of a mesh
    // of 2^13 triangles: 2^29 triangles once placed, past the cap.
    std::vector<float> grid;
    std::vector<uint16_t> tris;
    for (int i = 0; i < 4096; ++i) {
        const float x = float(i % 64), y = float(i / 64);
        grid.insert(grid.end(), {x, y, 0, x + 1, y, 0, x, y + 1, 0});
        if (tris.size() < 3 * 8192) tris.insert(tris.end(), {uint16_t(3 * i), uint16_t(3 * i + 1), uint16_t(3 * i + 2)});
    }
    std::vector<uint16_t> twice = tris;
    for (size_t k = 0; k < tris.size(); k += 3) twice.insert(twice.end(), {tris[k], tris[k + 2], tris[k + 1]});
    doc = mesh_doc(grid, twice);
    doc["accessors"].push_back({{"componentType", 5126}, {"count", 65536}, {"type", "VEC3"}});
    doc["nodes"][0]["extensions"] = {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", 2}}}}}};
    const std::string e = refusal(doc);
    EXPECT_EQ(e, "h.gltf: /nodes/0: scene too large (more than 2^26 vertices, triangles or lines once placed)") << e;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
}

// ------------------------------------------------------- from memory --

TEST(Hostile, BytesLoadAsTheFileDoes) {
    // load_gltf_bytes (the fuzz targets' entry) is load_gltf on the same
    // bytes: the .gltf with its external .bin resolved in `dir`, the .glb.
    const fs::path box = fs::path(LW_SHARED_DIR) / "corpus" / "models";
    if (!fs::exists(box)) GTEST_SKIP() << "no corpus";
    for (const char* f : {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Binary/BoxTextured.glb"}) {
        const fs::path p = box / f;
        const std::string text = lwtest::slurp(p);
        const lw::Scene a = lw::load_gltf(p.string());
        const lw::Scene b = lw::load_gltf_bytes(bytes_of(text), p.filename().string(), p.parent_path().string());
        EXPECT_EQ(a.positions, b.positions) << f;
        EXPECT_EQ(a.triangles.size(), b.triangles.size()) << f;
        EXPECT_EQ(b.triangles.size(), 12u) << f;
    }
    // Without the directory the .gltf's buffer is not found: named as such.
    const std::string gltf = lwtest::slurp(box / "BoxTextured-glTF/BoxTextured.gltf");
    EXPECT_EQ(refusal(bytes_of(gltf), "box.gltf"), "box.gltf: /buffers/0/uri: cannot read 'BoxTextured0.bin': no such file");
    EXPECT_EQ(refusal({}, "none.gltf"), "none.gltf: empty file");
}

// Tests of lw::load_gltf: the shared corpus (BoxTextured packagings, the
// engine, its Draco version, cameras, primitive modes, bad files, the
// glTF-Validator suite) and small files written here (hierarchy, quantized
// and sparse accessors, strips, fans, lines, welding, errors, Draco and
// meshopt compression with the libraries' encoders).
#include "accessor.hpp"
#include "linework/linework.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <draco/compression/encode.h>
#include <draco/metadata/geometry_metadata.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kCorpus = std::string(LW_SHARED_DIR) + "/corpus/";

#define REQUIRE_CORPUS()                                                  \
    if (!fs::exists(kCorpus)) {                                           \
        GTEST_SKIP() << "shared corpus not found at " << kCorpus;         \
    }                                                                     \
    static_assert(true)

// The message of the lw::Error load_gltf throws, or "" when it loads.
std::string load_error(const std::string& path) {
    try {
        lw::load_gltf(path);
    } catch (const lw::Error& e) {
        return e.what();
    }
    return "";
}

// Little-endian bytes of a buffer under construction.
struct Bytes {
    std::vector<uint8_t> data;
    void u8(uint8_t v) { data.push_back(v); }
    void u16(uint16_t v) { u8(uint8_t(v)), u8(uint8_t(v >> 8)); }
    void f32(float f) {
        const uint32_t u = std::bit_cast<uint32_t>(f);
        for (int i = 0; i < 4; ++i) u8(uint8_t(u >> (8 * i)));
    }
    void vec3(float x, float y, float z) { f32(x), f32(y), f32(z); }
    void pad4() { while (data.size() % 4) u8(0); }
    size_t size() const { return data.size(); }
};

std::string base64(const std::vector<uint8_t>& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < in.size(); i += 3) {
        uint32_t v = uint32_t(in[i]) << 16 | (i + 1 < in.size() ? in[i + 1] << 8 : 0) | (i + 2 < in.size() ? in[i + 2] : 0);
        for (size_t k6 = 0; k6 < 4; ++k6) out += i + k6 <= in.size() ? k[(v >> (18 - 6 * k6)) & 63] : '=';
    }
    return out;
}

json data_buffer(const Bytes& b) {
    return {{"byteLength", b.size()}, {"uri", "data:application/octet-stream;base64," + base64(b.data)}};
}

json view(size_t offset, size_t length, int stride = 0) {
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (stride) v["byteStride"] = stride;
    return v;
}

json accessor(int view_index, int component_type, int count, const char* type) {
    return {{"bufferView", view_index}, {"componentType", component_type}, {"count", count}, {"type", type}};
}

// A fresh temporary directory per test, removed afterwards.
class LoadTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("lw_test_load_" + std::to_string(getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    std::string write_json(const std::string& name, const json& doc) { return write(name, doc.dump()); }

    fs::path dir_;
};

// Float positions, then u16 indices, padded to 4 bytes.
Bytes mesh_bytes(const std::vector<float>& positions, const std::vector<uint16_t>& indices) {
    Bytes b;
    for (float f : positions) b.f32(f);
    for (uint16_t i : indices) b.u16(i);
    b.pad4();
    return b;
}

// One triangle (or what `positions` and `indices` say) on one node.
json triangle_doc(const std::vector<float>& positions = {0, 0, 0, 1, 0, 0, 0, 1, 0},
                  const std::vector<uint16_t>& indices = {0, 1, 2}) {
    const size_t idx = positions.size() * 4, len = indices.size() * 2;
    return {{"asset", {{"version", "2.0"}}},
            {"buffers", {data_buffer(mesh_bytes(positions, indices))}},
            {"bufferViews", {view(0, idx), view(idx, len)}},
            {"accessors", {accessor(0, 5126, int(positions.size() / 3), "VEC3"),
                           accessor(1, 5123, int(indices.size()), "SCALAR")}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"scenes", {{{"nodes", {0}}}}}};
}

}  // namespace

// ------------------------------------------------------------- corpus --

TEST(LoadCorpus, BoxTexturedPackagingsAgree) {
    REQUIRE_CORPUS();
    const lw::Scene gltf = lw::load_gltf(kCorpus + "models/BoxTextured-glTF/BoxTextured.gltf");
    const lw::Scene glb = lw::load_gltf(kCorpus + "models/BoxTextured-glTF-Binary/BoxTextured.glb");
    const lw::Scene embedded = lw::load_gltf(kCorpus + "models/BoxTextured-glTF-Embedded/BoxTextured.gltf");
    for (const lw::Scene* s : {&gltf, &glb, &embedded}) {
        EXPECT_EQ(s->triangles.size(), 12u);
        EXPECT_EQ(s->positions.size(), 8u);  // 24 source vertices welded to the cube's corners
        ASSERT_EQ(s->instances.size(), 1u);
        EXPECT_EQ(s->instances[0].vertex_count, 8u);
        EXPECT_EQ(s->positions, gltf.positions);
        for (size_t t = 0; t < s->triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) EXPECT_EQ(s->triangles[t].v[k], gltf.triangles[t].v[k]);
    }
    for (const lw::dvec3& p : gltf.positions)  // the unit cube, rotated by its node
        EXPECT_NEAR(glm::length(p), std::sqrt(0.75), 1e-6);
}

TEST(LoadCorpus, EngineCounts) {
    REQUIRE_CORPUS();
    const std::string path = kCorpus + "models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    const auto t0 = std::chrono::steady_clock::now();
    const lw::Scene s = lw::load_gltf(path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(seconds, 2.0);  // ~10 ms in Release; generous for Debug and sanitizers

    // The source: 82 nodes, 29 meshes, 75,730 triangles before placement
    // (every primitive is an indexed TRIANGLES one).
    std::ifstream in(path, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    const json root = json::parse(lw::gltf::split_container(bytes).json);
    EXPECT_EQ(root["nodes"].size(), 82u);
    ASSERT_EQ(root["meshes"].size(), 29u);
    std::vector<size_t> per_mesh;
    for (const json& mesh : root["meshes"]) {
        per_mesh.push_back(0);
        for (const json& p : mesh["primitives"]) {
            ASSERT_EQ(p.value("mode", 4), 4);
            per_mesh.back() += root["accessors"][p["indices"].get<size_t>()]["count"].get<size_t>() / 3;
        }
    }
    size_t source = 0;
    for (size_t n : per_mesh) source += n;
    EXPECT_EQ(source, 75730u);

    // Placed: 67 instances, 121,496 triangles of which 11,160 repeat a
    // welded vertex (the file has 10,413 with a repeated index) and go.
    ASSERT_EQ(s.instances.size(), 67u);
    size_t placed = 0;
    std::set<uint32_t> nodes;
    for (const lw::Instance& i : s.instances) {
        placed += per_mesh[i.mesh];
        nodes.insert(i.node);
    }
    EXPECT_EQ(nodes.size(), 67u);
    EXPECT_EQ(placed, 121496u);
    EXPECT_EQ(s.triangles.size(), 110336u);
    EXPECT_EQ(s.positions.size(), 60041u);
    EXPECT_EQ(s.cameras.size(), 1u);
    EXPECT_TRUE(s.lines.empty());

    // Every triangle lies in its instance's vertex range; none is degenerate.
    for (uint32_t k = 0; k < s.instances.size(); ++k) {
        const lw::Instance& i = s.instances[k];
        for (uint32_t t = i.first_triangle; t < i.first_triangle + i.triangle_count; ++t) {
            const lw::Triangle& tri = s.triangles[t];
            ASSERT_EQ(tri.instance, k);
            for (uint32_t v : tri.v) ASSERT_TRUE(v >= i.first_vertex && v < i.first_vertex + i.vertex_count);
            const glm::dvec3 n = glm::cross(s.positions[tri.v[1]] - s.positions[tri.v[0]], s.positions[tri.v[2]] - s.positions[tri.v[0]]);
            ASSERT_FALSE(n.x == 0.0 && n.y == 0.0 && n.z == 0.0);
        }
    }
}

// Meshes decoded and instances welded side by side give the same scene.
TEST(LoadCorpus, EngineIsTheSameForEveryThreadCount) {
    REQUIRE_CORPUS();
    const std::string path = kCorpus + "models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    const lw::Scene one = lw::load_gltf(path, 1);
    for (int threads : {2, 3, 8}) {
        const lw::Scene s = lw::load_gltf(path, threads);
        EXPECT_EQ(s.positions, one.positions) << threads;
        ASSERT_EQ(s.triangles.size(), one.triangles.size());
        for (size_t t = 0; t < s.triangles.size(); ++t) {
            ASSERT_EQ(s.triangles[t].instance, one.triangles[t].instance);
            for (int k = 0; k < 3; ++k) ASSERT_EQ(s.triangles[t].v[k], one.triangles[t].v[k]);
        }
        ASSERT_EQ(s.instances.size(), one.instances.size());
        for (size_t i = 0; i < s.instances.size(); ++i) {
            EXPECT_EQ(s.instances[i].node, one.instances[i].node);
            EXPECT_EQ(s.instances[i].first_vertex, one.instances[i].first_vertex);
            EXPECT_EQ(s.instances[i].triangle_count, one.instances[i].triangle_count);
        }
        EXPECT_EQ(s.notes, one.notes);
    }
}

TEST(LoadCorpus, Cameras) {
    REQUIRE_CORPUS();
    const lw::Scene s = lw::load_gltf(kCorpus + "models/cameras/Cameras.gltf");
    ASSERT_EQ(s.cameras.size(), 2u);
    const lw::SceneCamera& p = s.cameras[0];
    EXPECT_EQ(p.node, 1u);
    EXPECT_EQ(p.camera, 0u);
    EXPECT_FALSE(p.orthographic);
    EXPECT_EQ(p.eye, lw::dvec3(0.5, 0.5, 3.0));
    EXPECT_EQ(p.forward, lw::dvec3(0.0, 0.0, -1.0));
    EXPECT_EQ(p.up, lw::dvec3(0.0, 1.0, 0.0));
    EXPECT_DOUBLE_EQ(p.yfov_rad, 0.7);
    EXPECT_DOUBLE_EQ(p.aspect_ratio, 1.0);
    EXPECT_DOUBLE_EQ(p.znear, 0.01);
    const lw::SceneCamera& o = s.cameras[1];
    EXPECT_EQ(o.node, 2u);
    EXPECT_EQ(o.camera, 1u);
    EXPECT_TRUE(o.orthographic);
    EXPECT_DOUBLE_EQ(o.ymag, 1.0);
    EXPECT_DOUBLE_EQ(o.znear, 0.01);
    EXPECT_EQ(s.triangles.size(), 2u);
}

TEST(LoadCorpus, PrimitiveModes) {
    REQUIRE_CORPUS();
    for (int i = 0; i < 16; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "Mesh_PrimitiveMode_%02d.gltf", i);
        const std::string path = kCorpus + "models/glTF-Asset-Generator/Mesh_PrimitiveMode/" + name;
        SCOPED_TRACE(path);
        // What the file's mode and vertex count imply.
        const json doc = json::parse(std::ifstream(path));
        const json& prim = doc["meshes"][0]["primitives"][0];
        const int mode = prim.value("mode", 4);
        const size_t n = doc["accessors"][prim.contains("indices") ? prim["indices"].get<int>()
                                                                     : prim["attributes"]["POSITION"].get<int>()]["count"];
        const size_t tris = mode == 4 ? n / 3 : mode == 5 || mode == 6 ? n - 2 : 0;
        const size_t lines = mode == 1 ? n / 2 : mode == 3 ? n - 1 : mode == 2 ? n : 0;
        const lw::Scene s = lw::load_gltf(path);
        EXPECT_EQ(s.triangles.size(), tris);
        EXPECT_EQ(s.lines.size(), lines);
        EXPECT_EQ(s.instances.size(), 1u);
        if (mode == 0) {
            ASSERT_EQ(s.notes.size(), 1u);
            EXPECT_EQ(s.notes[0], path + ": /meshes/0/primitives/0: POINTS primitive ignored");
            EXPECT_TRUE(s.positions.empty());
        } else {
            EXPECT_TRUE(s.notes.empty());
            EXPECT_EQ(s.positions.size(), 4u);  // the square's corners
        }
        for (const lw::Segment& seg : s.lines) EXPECT_NE(seg.v[0], seg.v[1]);
    }
}

TEST(LoadCorpus, OtherModelsLoad) {
    REQUIRE_CORPUS();
    // Morph targets and skins: the base pose. Image URIs with spaces, sparse morphs.
    const std::pair<const char*, size_t> models[] = {
        {"models/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf", 12},
        {"models/SimpleMorph/glTF/SimpleMorph.gltf", 1},
        {"models/MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf", 32},
        {"models/simple_skin/simple_skin.gltf", 8},
        {"models/simple_skin/quad_skin.glb", 2},
        {"models/tinygltf/Cube/Cube.gltf", 12},
        {"models/tinygltf/CubeImageUriSpaces/CubeImageUriSpaces.gltf", 12},
        {"models/tinygltf/CubeImageUriSpaces/CubeImageUriMultipleSpaces.gltf", 12},
        {"models/tinygltf/SparseMorphTargets-issue280/singleBlendshapeCube_sparse.glb", 12},
        {"models/tinygltf/box01.glb", 12},
    };
    for (auto [file, triangles] : models) {
        SCOPED_TRACE(file);
        const lw::Scene s = lw::load_gltf(kCorpus + file);
        EXPECT_EQ(s.triangles.size(), triangles);
    }
}

TEST(LoadCorpus, DracoEngineMatchesTheGlb) {
    REQUIRE_CORPUS();
    const std::string path = kCorpus + "models/draco/2CylinderEngine.gltf";
    const lw::Scene d = lw::load_gltf(path);
    const lw::Scene g = lw::load_gltf(kCorpus + "models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    EXPECT_TRUE(d.notes.empty());  // every decoded count is its accessor's
    ASSERT_EQ(d.instances.size(), g.instances.size());
    for (size_t i = 0; i < d.instances.size(); ++i) {
        EXPECT_EQ(d.instances[i].node, g.instances[i].node);
        EXPECT_EQ(d.instances[i].mesh, g.instances[i].mesh);
    }

    // Triangles. The Draco encoder left out the 10,419 faces that welding
    // finds degenerate (10,413 repeat an index): its meshes have 65,311 of
    // the glb's 75,730, which placed are 110,336, the glb's count after
    // welding. Welding the decoded meshes drops 13 that 11-bit quantization
    // made degenerate: 110,323.
    const json doc = json::parse(std::ifstream(path));
    std::vector<size_t> per_mesh;
    for (const json& mesh : doc["meshes"]) {
        per_mesh.push_back(0);
        for (const json& p : mesh["primitives"]) per_mesh.back() += doc["accessors"][p["indices"].get<size_t>()]["count"].get<size_t>() / 3;
    }
    size_t placed = 0;
    for (size_t i = 0; i < d.instances.size(); ++i) {
        placed += per_mesh[d.instances[i].mesh];
        EXPECT_EQ(per_mesh[d.instances[i].mesh], g.instances[i].triangle_count) << i;  // instance by instance
    }
    EXPECT_EQ(placed, 110336u);
    EXPECT_EQ(g.triangles.size(), 110336u);
    EXPECT_EQ(d.triangles.size(), 110323u);

    // Welded vertices: 57,384 against 60,041. Quantization merges 2,957
    // vertices that lie within a step of another (in 20 instances) and
    // splits 300 that are equal in two primitives of one mesh quantized on
    // two grids (15 of mesh 6, in each of its 20 instances).
    EXPECT_EQ(g.positions.size(), 60041u);
    EXPECT_EQ(d.positions.size(), 57384u);

    // Bounds. Each primitive is quantized to 11 bits over a cube whose side
    // is at most 270.972: a coordinate is at most half a step, 0.0662, off
    // its source. The nodes only rotate and translate, so a world coordinate
    // is at most sqrt(3) times that off: 0.115, 1.4e-4 of the 836 diagonal.
    // (Measured: 0.025 for the scene, 0.056 for the worst instance.)
    const double tol = std::sqrt(3.0) * 0.5 * 270.972 / 2047.0;
    const lw::Bounds bd = lw::scene_bounds(d), bg = lw::scene_bounds(g);
    EXPECT_NEAR(bg.diagonal(), 836.05, 0.01);
    EXPECT_LT(tol, 1.5e-4 * bg.diagonal());
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(bd.lo[k], bg.lo[k], tol);
        EXPECT_NEAR(bd.hi[k], bg.hi[k], tol);
    }
    for (size_t i = 0; i < d.instances.size(); ++i) {
        // The loader's own bound, from each primitive's quantization step: within the one above.
        EXPECT_GT(d.instances[i].position_error, 0.0) << i;
        EXPECT_LE(d.instances[i].position_error, tol * (1 + 1e-9)) << i;
        EXPECT_EQ(g.instances[i].position_error, 0.0) << i;
        const lw::Bounds a = lw::instance_bounds(d, d.instances[i]), b = lw::instance_bounds(g, g.instances[i]);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(a.lo[k], b.lo[k], tol) << i;
            EXPECT_NEAR(a.hi[k], b.hi[k], tol) << i;
        }
    }
}

TEST(LoadCorpus, DracoEngineDrawsTheGlbsLines) {
    REQUIRE_CORPUS();
    // Both drawn with the file's camera; lines compared with lw::diff_drawings.
    const lw::Scene d = lw::load_gltf(kCorpus + "models/draco/2CylinderEngine.gltf");
    const lw::Scene g = lw::load_gltf(kCorpus + "models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    lw::ViewRequest view;
    lw::RenderOptions opt;
    opt.threads = 2;
    const lw::Camera cam = lw::choose_camera(g, view);
    const lw::Drawing dd = lw::render(d, cam, opt), dg = lw::render(g, cam, opt);

    // Tolerance: a world coordinate is at most e = sqrt(3)/2 x 270.972/2047
    // = 0.115 off (DracoEngineMatchesTheGlb); in the image that is at most
    // k e / s_min pixels, s_min the nearest vertex's view distance.
    const double e = std::sqrt(3.0) * 0.5 * 270.972 / 2047.0;
    double s_min = HUGE_VAL;
    for (const lw::dvec3& p : g.positions) s_min = std::min(s_min, lw::view_distance(cam.frame, p));
    const double tol = cam.k * e / s_min;
    EXPECT_GT(tol, 0.05);
    EXPECT_LT(tol, 0.5);
    lw::LineDiffOptions o;
    o.tolerance_px = std::max(tol, 0.5);  // never below the diff's own default
    const lw::LineDiff diff = lw::diff_drawings(dg, dd, o);

    // The quantization bound is 0.22 px here, so lines are matched within the
    // diff's default 0.5 px. Silhouettes and creases: 208 of the glb's 3,446
    // are missing, moved or partial (contours and creases on the fins,
    // whose small facets quantization tilts; most within 2 px).
    // Boundaries: the glb's T-junction cracks (13,308 boundary edges it
    // pairs, conv. 4) must stay paired although the pairing distance, 1e-4
    // of an instance's diagonal (0.005 to 0.08 here), is smaller than the
    // quantization error e. The loader reads the quantization step
    // (Instance::position_error) and the pairing allows twice it: without
    // that, 211 extra boundaries were drawn; now none.
    size_t other = 0, boundary_extra = 0;
    for (const lw::LineGroup& grp : diff.groups) {
        if (grp.kind == lw::EdgeKind::boundary) boundary_extra += grp.extra;
        else other += grp.missing + grp.extra + grp.moved + grp.partial;
    }
    EXPECT_LE(other, 210u);
    EXPECT_EQ(boundary_extra, 0u);
    std::printf("draco vs glb at %.3f px (quantization: %.3f px): %zu missing, %zu extra, %zu moved, %zu partial; "
                "%zu of them extra boundaries\n", o.tolerance_px, tol, diff.missing, diff.extra, diff.moved, diff.partial,
                boundary_extra);
}

TEST(LoadCorpus, BadFiles) {
    REQUIRE_CORPUS();
    // Each file and a piece of the error it must give; nullptr: it loads,
    // its problems being outside the geometry (materials, skins, names).
    const std::pair<const char*, const char*> cases[] = {
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "/accessors/2: element 0 is not finite"},
        {"IncorrectVertexArrays/Cube.gltf", "/bufferViews/2: range exceeds buffer /buffers/0"},
        {"IndexOutOfRange/IndexOutOfRange.gltf", "/accessors/0: index 255"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "/accessors/0: index 65535"},
        {"MissingBin/BoxTextured.gltf", "/buffers/0/uri: cannot read 'BoxTextured0.bin'"},
        {"RecursiveNodes/RecursiveNodes.gltf", "/nodes/0: node is its own ancestor"},
        {"SchemaFailures/sceneWrongType.gltf", "/buffers/0/uri"},
        {"TestNoRootNode/NoScene.gltf", "/scene: unresolved reference /scenes/0"},
        {"tinygltf/BoundsChecking/integer-out-of-bounds.gltf", "/bufferViews/0/byteLength"},
        {"tinygltf/BoundsChecking/invalid-buffer-index.gltf", "/bufferViews/1/buffer: unresolved reference"},
        {"tinygltf/BoundsChecking/invalid-buffer-view-index.gltf", "/bufferViews/0/buffer"},
        {"tinygltf/BoundsChecking/invalid-primitive-indices.gltf", "/bufferViews/0/buffer"},
        {"tinygltf/issue-416.gltf", "/asset/version"},
        {"wrongTypes/badArray.gltf", "/meshes/0/primitives: expected an array"},
        {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", nullptr},
        {"TestNoRootNode/SceneWithoutNodes.gltf", nullptr},
        {"issue_3269/texcoord_crash.gltf", nullptr},
        {"tinygltf/issue-492.glb", nullptr},
        {"tinygltf/regression/unassigned-skeleton.gltf", nullptr},
        {"tinygltf/regression/zero-sized-bin-chunk-issue-440.glb", nullptr},
        {"wrongTypes/badExtension.gltf", nullptr},
        {"wrongTypes/badNumber.gltf", nullptr},
        {"wrongTypes/badObject.gltf", nullptr},
        {"wrongTypes/badString.gltf", nullptr},
        {"wrongTypes/badUint.gltf", nullptr},
    };
    size_t listed = 0;
    for (auto [file, problem] : cases) {
        const std::string path = kCorpus + "bad/" + file;
        SCOPED_TRACE(path);
        const std::string e = load_error(path);
        if (!problem) {
            EXPECT_EQ(e, "") << e;
        } else {
            EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;  // starts with the file's path
            EXPECT_NE(e.find(problem), std::string::npos) << e;
        }
        ++listed;
    }
    size_t files = 0;  // every .gltf/.glb of bad/ is in the table
    for (const auto& f : fs::recursive_directory_iterator(kCorpus + "bad"))
        files += f.path().extension() == ".gltf" || f.path().extension() == ".glb";
    EXPECT_EQ(files, listed);
}

TEST(LoadCorpus, ValidatorSuite) {
    REQUIRE_CORPUS();
    // Only lw::Error escapes; files the validator passes load, but for two
    // whose used meshes point into a buffer without data.
    const std::set<std::string> no_data = {"named_objects.gltf", "unused_objects.gltf"};
    size_t valid = 0, rejected = 0, errors = 0;
    for (const auto& f : fs::recursive_directory_iterator(kCorpus + "gltf-validator")) {
        const std::string path = f.path().string();
        if (!path.ends_with(".report.json")) continue;
        const std::string model = path.substr(0, path.size() - 12);
        const json report = json::parse(std::ifstream(path));
        const bool ok = report["issues"]["numErrors"] == 0;
        std::string e;
        ASSERT_NO_THROW(e = load_error(model)) << model;
        if (ok && !no_data.count(fs::path(model).filename().string())) {
            EXPECT_EQ(e, "") << model;
        }
        valid += ok;
        errors += !ok;
        rejected += !ok && !e.empty();
    }
    EXPECT_GT(valid, 100u);
    EXPECT_GT(rejected, errors / 3);  // the rest are errors in materials, animations, ...
}

// --------------------------------------------------------- hand-built --

TEST_F(LoadTest, HierarchyQuantizedSparseStripFanLines) {
    // The buffer: quantized positions (stride 8), u8 indices, a strip under a
    // sparse accessor, a fan, a line loop, a zero-length line.
    Bytes b;
    for (auto [x, y] : {std::pair<uint16_t, uint16_t>{0, 0}, {65535, 0}, {0, 65535}, {65535, 65535}})
        b.u16(x), b.u16(y), b.u16(0), b.u16(0);
    const size_t idx = b.size();
    for (uint8_t i : {0, 1, 2, 2, 1, 3, 0, 0, 1}) b.u8(i);  // the last triangle repeats an index
    b.pad4();
    const size_t strip = b.size();
    b.vec3(1, 0, 0), b.vec3(1, 1, 0), b.vec3(2, 0, 0), b.vec3(9, 9, 9);  // sparse: [3] = (2, 1, 0)
    const size_t sidx = b.size();
    b.u8(3), b.pad4();
    const size_t sval = b.size();
    b.vec3(2, 1, 0);
    const size_t fan = b.size();
    b.vec3(0, 0, 0), b.vec3(0, -1, 0), b.vec3(-1, 0, 0), b.vec3(-2, 0, 0);  // 2nd triangle collinear
    const size_t loop = b.size();
    b.vec3(0, 0, 0), b.vec3(1, 0, 0), b.vec3(0, 1, 0);
    const size_t line = b.size();
    b.vec3(3, 3, 3), b.vec3(3, 3, 3);
    const size_t end = b.size();

    json quantized = accessor(0, 5123, 4, "VEC3");
    quantized["normalized"] = true;
    json sparse = accessor(2, 5126, 4, "VEC3");
    sparse["sparse"] = {{"count", 1}, {"indices", {{"bufferView", 3}, {"componentType", 5121}}}, {"values", {{"bufferView", 4}}}};
    const json doc = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_mesh_quantization"}},
        {"extensionsRequired", {"KHR_mesh_quantization"}},
        {"buffers", {data_buffer(b)}},
        {"bufferViews", {view(0, idx, 8), view(idx, 9), view(strip, sidx - strip), view(sidx, 1), view(sval, 12),
                         view(fan, loop - fan), view(loop, line - loop), view(line, end - line)}},
        {"accessors", {quantized, accessor(1, 5121, 9, "SCALAR"), sparse, accessor(5, 5126, 4, "VEC3"),
                       accessor(6, 5126, 3, "VEC3"), accessor(7, 5126, 2, "VEC3")}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}},
                                     {{"attributes", {{"POSITION", 2}}}, {"mode", 5}},
                                     {{"attributes", {{"POSITION", 3}}}, {"mode", 6}}}}},
                    {{"primitives", {{{"attributes", {{"POSITION", 4}}}, {"mode", 2}},
                                     {{"attributes", {{"POSITION", 5}}}, {"mode", 1}},
                                     {{"attributes", {{"POSITION", 4}}}, {"mode", 0}}}}}}},
        {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", 1.5}}}}}},
        {"nodes", {{{"translation", {10, 0, 0}}, {"rotation", {0, 0, 1, 0}}, {"scale", {2, 2, 2}}, {"children", {1, 2}}},
                   {{"translation", {0, 0, 1}}, {"mesh", 0}},
                   {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 5, 0, 1}}, {"mesh", 1}, {"camera", 0}},
                   {{"mesh", 0}}}},
        {"scenes", {{{"nodes", {3}}}, {{"nodes", {0}}}}},
        {"scene", 1},
    };
    const std::string path = write_json("hand.gltf", doc);
    const lw::Scene s = lw::load_gltf(path);

    // Node 1: p -> (10 - 2x, -2y, 2z + 2); welded in order of first appearance,
    // unused vertices (of dropped triangles) gone.
    ASSERT_EQ(s.instances.size(), 2u);
    const lw::Instance& i0 = s.instances[0];
    EXPECT_EQ(i0.node, 1u);
    EXPECT_EQ(i0.mesh, 0u);
    EXPECT_EQ(i0.first_vertex, 0u);
    EXPECT_EQ(i0.vertex_count, 8u);
    EXPECT_EQ(i0.first_triangle, 0u);
    EXPECT_EQ(i0.triangle_count, 5u);
    const std::vector<lw::dvec3> expect = {{10, 0, 2}, {8, 0, 2}, {10, -2, 2}, {8, -2, 2}, {6, 0, 2}, {6, -2, 2},
                                           {10, 2, 2}, {12, 0, 2}, {10, -10, 0}, {8, -10, 0}, {10, -12, 0}};
    EXPECT_EQ(s.positions, expect);
    const uint32_t tris[5][3] = {{0, 1, 2}, {2, 1, 3}, {1, 3, 4}, {3, 4, 5}, {0, 6, 7}};
    ASSERT_EQ(s.triangles.size(), 5u);
    for (int t = 0; t < 5; ++t) {
        for (int k = 0; k < 3; ++k) EXPECT_EQ(s.triangles[t].v[k], tris[t][k]) << t;
        EXPECT_EQ(s.triangles[t].instance, 0u);
    }

    // Node 2 (matrix): the loop's three segments; the zero-length line and POINTS go.
    const lw::Instance& i1 = s.instances[1];
    EXPECT_EQ(i1.node, 2u);
    EXPECT_EQ(i1.first_vertex, 8u);
    EXPECT_EQ(i1.vertex_count, 3u);
    EXPECT_EQ(i1.triangle_count, 0u);
    const uint32_t segs[3][2] = {{8, 9}, {9, 10}, {10, 8}};
    ASSERT_EQ(s.lines.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(s.lines[k].v[0], segs[k][0]);
        EXPECT_EQ(s.lines[k].v[1], segs[k][1]);
        EXPECT_EQ(s.lines[k].instance, 1u);
    }
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_EQ(s.notes[0], path + ": /meshes/1/primitives/2: POINTS primitive ignored");

    // Its camera: eye at its origin, forward -Z, up +Y, in world space.
    ASSERT_EQ(s.cameras.size(), 1u);
    const lw::SceneCamera& c = s.cameras[0];
    EXPECT_EQ(c.node, 2u);
    EXPECT_EQ(c.eye, lw::dvec3(10, -10, 0));
    EXPECT_EQ(c.forward, lw::dvec3(0, 0, -2));
    EXPECT_EQ(c.up, lw::dvec3(0, -2, 0));
    EXPECT_EQ(c.yfov_rad, 0.5);
    EXPECT_EQ(c.aspect_ratio, 1.5);
    EXPECT_EQ(c.znear, 0.1);
}

TEST_F(LoadTest, WeldsSignedZerosAndDropsDegenerates) {
    // (-0,-0,-0) and (0,0,0) land on -0.0 and +0.0 in x (translation -0.0): one vertex.
    json doc = triangle_doc({-0.0f, -0.0f, -0.0f, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0},
                            {0, 2, 3, 1, 4, 3, 0, 1, 2});
    doc["nodes"][0]["translation"] = {-0.0, 0.0, 0.0};
    const lw::Scene s = lw::load_gltf(write_json("weld.gltf", doc));
    ASSERT_EQ(s.positions.size(), 3u);
    EXPECT_EQ(s.positions[0], lw::dvec3(0, 0, 0));
    ASSERT_EQ(s.triangles.size(), 2u);  // (1,4,3) is (0,2,3) again; (0,1,2) has two equal vertices
    for (const lw::Triangle& t : s.triangles) {
        EXPECT_EQ(t.v[0], 0u);
        EXPECT_EQ(t.v[1], 1u);
        EXPECT_EQ(t.v[2], 2u);
    }
}

TEST_F(LoadTest, SparseOverZeros) {
    // POSITION without bufferView: zeros, with vertices 1 and 2 substituted.
    Bytes b;
    b.u16(1), b.u16(2);
    b.vec3(1, 0, 0), b.vec3(0, 1, 0);
    json doc = triangle_doc();
    doc["buffers"].push_back(data_buffer(b));
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 4}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 4}, {"byteLength", 24}});
    doc["accessors"][0] = {{"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                           {"sparse", {{"count", 2}, {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                       {"values", {{"bufferView", 3}}}}}};
    const lw::Scene s = lw::load_gltf(write_json("zeros.gltf", doc));
    const std::vector<lw::dvec3> expect = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    EXPECT_EQ(s.positions, expect);
    EXPECT_EQ(s.triangles.size(), 1u);
}

TEST_F(LoadTest, SceneSelectionAndSharedMeshes) {
    // No scenes: every root in index order, children depth-first.
    json doc = triangle_doc();
    doc.erase("scenes");
    doc["nodes"] = {{{"children", {2}}}, {{"mesh", 0}}, {{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}}};
    lw::Scene s = lw::load_gltf(write_json("roots.gltf", doc));
    ASSERT_EQ(s.instances.size(), 3u);
    EXPECT_EQ(s.instances[0].node, 2u);
    EXPECT_EQ(s.instances[1].node, 1u);
    EXPECT_EQ(s.instances[2].node, 3u);
    for (uint32_t k = 0; k < 3; ++k) EXPECT_EQ(s.instances[k].first_vertex, 3 * k);
    EXPECT_EQ(s.positions[6], lw::dvec3(5, 0, 0));

    // Scenes but no "scene": scene 0.
    doc["scenes"] = {{{"nodes", {3}}}, {{"nodes", {0, 1}}}};
    s = lw::load_gltf(write_json("scene0.gltf", doc));
    ASSERT_EQ(s.instances.size(), 1u);
    EXPECT_EQ(s.instances[0].node, 3u);
}

TEST_F(LoadTest, GpuInstancing) {
    json doc = triangle_doc();
    Bytes t;
    t.vec3(0, 0, 0), t.vec3(0, 0, 7);
    doc["buffers"].push_back(data_buffer(t));
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 24}});
    doc["accessors"].push_back(accessor(2, 5126, 2, "VEC3"));
    doc["nodes"][0]["extensions"] = {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", 2}}}}}};
    doc["extensionsUsed"] = doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
    const lw::Scene s = lw::load_gltf(write_json("instanced.gltf", doc));
    ASSERT_EQ(s.instances.size(), 2u);
    EXPECT_EQ(s.instances[1].node, 0u);
    EXPECT_EQ(s.positions[3], lw::dvec3(0, 0, 7));
}

TEST_F(LoadTest, ExternalBuffersAndImages) {
    // Percent-encoded and plain URIs with spaces; a missing image is no error.
    const Bytes b = mesh_bytes({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    write("my buffer.bin", std::string(b.data.begin(), b.data.end()));
    json doc = triangle_doc();
    doc["images"] = {{{"uri", "missing image.png"}}};
    doc["buffers"][0]["uri"] = "my%20buffer.bin";
    EXPECT_EQ(lw::load_gltf(write_json("encoded.gltf", doc)).triangles.size(), 1u);
    doc["buffers"][0]["uri"] = "my buffer.bin";
    EXPECT_EQ(lw::load_gltf(write_json("plain.gltf", doc)).triangles.size(), 1u);
    doc["buffers"][0]["uri"] = "nothere.bin";
    const std::string path = write_json("missing.gltf", doc);
    EXPECT_EQ(load_error(path), path + ": /buffers/0/uri: cannot read 'nothere.bin': no such file");
}

TEST_F(LoadTest, GlbRoundTrip) {
    // The same triangle as a GLB whose buffer 0, without uri, is the BIN chunk.
    const Bytes bin = mesh_bytes({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    json doc = triangle_doc();
    doc["buffers"][0].erase("uri");
    std::string j = doc.dump();
    while (j.size() % 4) j += ' ';
    Bytes g;
    auto u32 = [&](uint32_t v) { g.u16(uint16_t(v)), g.u16(uint16_t(v >> 16)); };
    for (char c : std::string("glTF")) g.u8(uint8_t(c));
    u32(2), u32(uint32_t(12 + 8 + j.size() + 8 + bin.size()));
    u32(uint32_t(j.size())), u32(0x4E4F534A);
    for (char c : j) g.u8(uint8_t(c));
    u32(uint32_t(bin.size())), u32(0x004E4942);
    g.data.insert(g.data.end(), bin.data.begin(), bin.data.end());
    const std::string glb(g.data.begin(), g.data.end());
    const lw::Scene s = lw::load_gltf(write("t.glb", glb));
    EXPECT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.positions[1], lw::dvec3(1, 0, 0));
    // Truncated, it is a clean error.
    const std::string cut = write("cut.glb", glb.substr(0, glb.size() - 5));
    EXPECT_EQ(load_error(cut), cut + ": GLB declares " + std::to_string(glb.size()) + " bytes, the file has " +
                                   std::to_string(glb.size() - 5));
}

TEST_F(LoadTest, FileErrors) {
    const std::string none = (dir_ / "none.gltf").string();
    EXPECT_EQ(load_error(none), none + ": no such file");
    EXPECT_EQ(load_error(dir_.string()), dir_.string() + ": is a directory, not a glTF file");
    const std::string empty = write("empty.gltf", "");
    EXPECT_EQ(load_error(empty), empty + ": empty file");
    const std::string one = write("one.gltf", "{");
    EXPECT_EQ(load_error(one).rfind(one + ": invalid JSON: ", 0), 0u);
    const std::string header = write("header.glb", "glTF\x02");
    EXPECT_EQ(load_error(header), header + ": GLB header truncated (5 bytes)");
    const std::string array = write("array.gltf", "[1, 2]");
    EXPECT_EQ(load_error(array), array + ": invalid glTF: the JSON root is not an object");
    const std::string v1 = write("v1.gltf", R"({"asset": {"version": "1.0"}})");
    EXPECT_EQ(load_error(v1), v1 + ": /asset/version: glTF version 1.0 is not supported (only 2.x)");
}

TEST_F(LoadTest, GeometryErrorsNameTheObject) {
    // Each edit of a valid file, and the start of the error it must give.
    struct Case {
        const char* name;
        json doc;
        const char* problem;
    };
    std::vector<Case> cases;
    auto edit = [&](const char* name, const char* problem, auto change) {
        json doc = triangle_doc();
        change(doc);
        cases.push_back({name, doc, problem});
    };
    edit("count", "/accessors/0: needs 48 bytes of bufferView /bufferViews/0, which has 36",
         [](json& d) { d["accessors"][0]["count"] = 4; });
    edit("view", "/bufferViews/0: range exceeds buffer /buffers/0 (needs 1000 bytes, has 44)",
         [](json& d) { d["bufferViews"][0]["byteLength"] = 1000; });
    edit("stride", "/accessors/0: bufferView /bufferViews/0 has byteStride 4 < element size 12",
         [](json& d) { d["bufferViews"][0]["byteStride"] = 4; });
    edit("normalized", "/accessors/0/normalized: only (u)byte and (u)short",
         [](json& d) { d["accessors"][0]["normalized"] = true; });
    edit("type", "/accessors/0: expected an accessor of type VEC3", [](json& d) { d["accessors"][0]["type"] = "VEC2"; });
    edit("mode", "/meshes/0/primitives/0/mode: invalid mode 9", [](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; });
    edit("mesh", "/nodes/0/mesh: unresolved reference /meshes/3", [](json& d) { d["nodes"][0]["mesh"] = 3; });
    edit("parents", "/nodes/2: node has two parents (/nodes/0 and /nodes/1)", [](json& d) {
        d["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
        d["scenes"][0]["nodes"] = {0, 1};
    });
    edit("cycle", "/nodes/1: node is its own ancestor", [](json& d) {
        d["nodes"] = {{{"mesh", 0}}, {{"children", {2}}}, {{"children", {1}}}};
    });
    edit("self", "/nodes/0: node is its own ancestor", [](json& d) { d["nodes"][0]["children"] = {0}; });
    edit("nonroot", "/scenes/0/nodes/1: node /nodes/1 is not a root", [](json& d) {
        d["nodes"] = {{{"children", {1}}}, {{"mesh", 0}}};
        d["scenes"][0]["nodes"] = {0, 1};
    });
    edit("trs", "/nodes/0: has both matrix and translation/rotation/scale", [](json& d) {
        d["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        d["nodes"][0]["scale"] = {1, 1, 1};
    });
    edit("required", "/extensionsRequired/1: requires extension EXT_fictional_compression, which linework cannot decode",
         [](json& d) { d["extensionsRequired"] = {"KHR_draco_mesh_compression", "EXT_fictional_compression"}; });
    edit("yfov", "/cameras/0/perspective/yfov: must be > 0", [](json& d) {
        d["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0}, {"znear", 0.1}}}}};
    });
    edit("znear", "/cameras/0/perspective/znear: must be > 0", [](json& d) {
        d["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 1}, {"znear", 0}}}}};
    });
    edit("ymag", "/cameras/0/orthographic/ymag: must not be zero", [](json& d) {
        d["cameras"] = {{{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 0}, {"znear", 0}, {"zfar", 1}}}}};
    });
    edit("wide", "/cameras/0/perspective/yfov: must be less than pi", [](json& d) {
        d["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 3.5}, {"znear", 0.1}}}}};
        d["nodes"][0]["camera"] = 0;
    });
    edit("sparse", "/accessors/0/sparse/indices: index 5 at 0 is out of range", [](json& d) {
        Bytes b = mesh_bytes({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
        b.data[42] = 5;  // in the padding: the sparse index
        d["buffers"][0] = data_buffer(b);
        d["bufferViews"].push_back(view(42, 1));
        d["accessors"][0]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", 2}, {"componentType", 5121}}},
                                       {"values", {{"bufferView", 0}}}};
    });
    for (const Case& c : cases) {
        const std::string path = write_json(std::string(c.name) + ".gltf", c.doc);
        const std::string e = load_error(path);
        EXPECT_EQ(e.rfind(path + ": " + c.problem, 0), 0u) << c.name << ": " << e;
    }
    // Index out of range and a NaN position, written in the binary data.
    const std::string oob = write_json("oob.gltf", triangle_doc({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 7}));
    EXPECT_EQ(load_error(oob), oob + ": /accessors/1: index 7 at 2 is out of range (the primitive has 3 vertices)");
    const std::string nan = write_json("nan.gltf", triangle_doc({0, 0, 0, NAN, 0, 0, 0, 1, 0}));
    EXPECT_EQ(load_error(nan), nan + ": /accessors/0: element 1 is not finite");
    // Finite positions overflowing in world space.
    json big = triangle_doc({0, 0, 0, 3e38f, 0, 0, 0, 1, 0});
    big["nodes"][0]["scale"] = {1e300, 1, 1};
    const std::string huge = write_json("huge.gltf", big);
    EXPECT_EQ(load_error(huge), huge + ": /accessors/0: vertex 1 is not finite in world space (node /nodes/0)");
}

// --------------------------------------------------------------- Draco --

namespace {

// The unit cube: 8 corners, 12 triangles.
const std::vector<float> kCube = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
const std::vector<uint16_t> kCubeFaces = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                          1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};

struct DracoBlob {
    Bytes bytes;        // padded to 4
    size_t length = 0;  // of the bitstream
    uint32_t position_id = 0;
};

// The cube as Draco's encoder writes it (edgebreaker or sequential,
// `metadata` or not), with positions left unquantized: decoding gives them
// back exactly.
DracoBlob draco_cube(int method = draco::MESH_EDGEBREAKER_ENCODING, bool metadata = false) {
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(12);
    const int att = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    for (int f = 0; f < 12; ++f)
        builder.SetAttributeValuesForFace(att, draco::FaceIndex(f), &kCube[3 * kCubeFaces[3 * f]],
                                          &kCube[3 * kCubeFaces[3 * f + 1]], &kCube[3 * kCubeFaces[3 * f + 2]]);
    const std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    if (metadata) {  // nested blocks and one for the attribute: skipped when counts are read
        auto geometry = std::make_unique<draco::GeometryMetadata>();
        geometry->AddEntryString("name", "cube");
        auto sub = std::make_unique<draco::Metadata>();
        sub->AddEntryIntArray("sizes", {1, 2, 3});
        sub->AddSubMetadata("deeper", std::make_unique<draco::Metadata>());
        geometry->AddSubMetadata("sub", std::move(sub));
        mesh->AddMetadata(std::move(geometry));
        auto position = std::make_unique<draco::AttributeMetadata>();
        position->AddEntryString("unit", "metre");
        mesh->AddAttributeMetadata(att, std::move(position));
    }
    draco::Encoder encoder;
    encoder.SetEncodingMethod(method);
    draco::EncoderBuffer out;
    EXPECT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &out).ok());
    DracoBlob b;
    b.bytes.data.assign(out.data(), out.data() + out.size());
    b.length = out.size();
    b.bytes.pad4();
    b.position_id = mesh->attribute(att)->unique_id();
    return b;
}

json draco_doc(const DracoBlob& b) {
    const json ext = {{"bufferView", 0}, {"attributes", {{"POSITION", b.position_id}}}};
    return {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"KHR_draco_mesh_compression"}},
            {"extensionsRequired", {"KHR_draco_mesh_compression"}},
            {"buffers", {data_buffer(b.bytes)}},
            {"bufferViews", {view(0, b.length)}},
            {"accessors", {{{"componentType", 5126}, {"count", 8}, {"type", "VEC3"}},
                           {{"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1},
                                          {"extensions", {{"KHR_draco_mesh_compression", ext}}}}}}}}},
            {"nodes", {{{"mesh", 0}, {"translation", {10, 0, 0}}}}},
            {"scenes", {{{"nodes", {0}}}}}};
}

// A triangle as its three corners, starting at the smallest (winding kept).
using Corners = std::array<std::array<double, 3>, 3>;
Corners corners(const std::array<std::array<double, 3>, 3>& t) {
    const size_t k = size_t(std::min_element(t.begin(), t.end()) - t.begin());
    return {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
}

}  // namespace

TEST_F(LoadTest, DracoCubeIsExact) {
    // The same corners and triangles (winding too), in Draco's order.
    std::set<Corners> expect;
    for (size_t f = 0; f < 12; ++f) {
        Corners t;
        for (size_t k = 0; k < 3; ++k) {
            const float* p = &kCube[3 * kCubeFaces[3 * f + k]];
            t[k] = {p[0] + 10.0, p[1], p[2]};
        }
        expect.insert(corners(t));
    }
    const std::pair<int, bool> kinds[] = {
        {draco::MESH_EDGEBREAKER_ENCODING, false}, {draco::MESH_SEQUENTIAL_ENCODING, false}, {draco::MESH_EDGEBREAKER_ENCODING, true}};
    for (auto [method, metadata] : kinds) {
        SCOPED_TRACE(std::to_string(method) + (metadata ? " with metadata" : ""));
        const DracoBlob blob = draco_cube(method, metadata);
        ASSERT_GT(blob.length, 11u);
        EXPECT_EQ(blob.bytes.data[8], method);                        // the header says so
        EXPECT_EQ((blob.bytes.data[10] & 0x80) != 0, metadata);
        const lw::Scene s = lw::load_gltf(write_json("cube.gltf", draco_doc(blob)));
        EXPECT_TRUE(s.notes.empty());
        ASSERT_EQ(s.positions.size(), 8u);
        ASSERT_EQ(s.triangles.size(), 12u);
        std::set<Corners> got;
        for (const lw::Triangle& tri : s.triangles) {
            Corners t;
            for (size_t k = 0; k < 3; ++k) t[k] = {s.positions[tri.v[k]].x, s.positions[tri.v[k]].y, s.positions[tri.v[k]].z};
            got.insert(corners(t));
        }
        EXPECT_EQ(got, expect);
    }
}

TEST_F(LoadTest, DracoErrorsNameThePrimitive) {
    const DracoBlob blob = draco_cube();
    std::vector<std::pair<json, std::string>> cases;
    auto edit = [&](const std::string& problem, auto change) {
        json doc = draco_doc(blob);
        change(doc);
        cases.push_back({doc, problem});
    };
    const std::string prim = "/meshes/0/primitives/0", ext = prim + "/extensions/KHR_draco_mesh_compression";
    edit(prim + ": the Draco data has no attribute with unique id 99 (POSITION)", [&](json& d) {
        d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] = 99;
    });
    edit(prim + ": cannot decode the Draco data: ", [](json& d) { d["bufferViews"][0]["byteLength"] = 20; });
    edit(prim + ": cannot decode the Draco data: ", [&](json& d) {
        Bytes junk;
        for (int i = 0; i < 64; ++i) junk.u8(uint8_t(i * 37));
        d["buffers"][0] = data_buffer(junk);
        d["bufferViews"][0]["byteLength"] = 64;
    });
    // Headers claiming 1.3 billion and 2^28 - 1 faces (and as many symbols):
    // Draco would size its tables for them (over 24 GiB; 6 GiB) before
    // finding no data behind them.
    const auto bomb = [](json& d, uint8_t top) {
        Bytes b;  // "DRACO" 2.2, mesh, edgebreaker, no flags; standard traversal,
                  // 8 vertices, the faces, 1 attribute datum, as many symbols, 0 splits
        b.data = {'D', 'R', 'A', 'C', 'O', 2, 2, 1, 1, 0, 0, 0, 8, 0xff, 0xff, 0xff, 0xff, top, 1, 0xff, 0xff, 0xff, 0xff, top, 0};
        b.data.resize(64, 0);
        d["buffers"][0] = data_buffer(b);
        d["bufferViews"][0]["byteLength"] = b.size();
    };
    edit(prim + ": the Draco data claims 1342177279 triangles and 8 vertices: more than 2^28",
         [&](json& d) { bomb(d, 0x04); });
    edit(prim + ": the Draco data claims 268435455 triangles in 64 bytes, more than any encoder packs",
         [&](json& d) { bomb(d, 0x00); });
    edit(prim + "/mode: a KHR_draco_mesh_compression primitive must be TRIANGLES or TRIANGLE_STRIP",
         [](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 1; });
    edit(ext + "/bufferView: unresolved reference /bufferViews/5",
         [](json& d) { d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"] = 5; });
    edit(ext + ": missing required property 'attributes'",
         [](json& d) { d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"].erase("attributes"); });
    edit("/accessors/1: expected an accessor of type SCALAR", [](json& d) { d["accessors"][1]["type"] = "VEC2"; });
    edit(prim + ": uncompressed POSITION accessor /accessors/0 has count 3, the Draco data 8", [](json& d) {
        d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"] = json::object();
        d["accessors"][0]["count"] = 3;
    });
    for (size_t i = 0; i < cases.size(); ++i) {
        const std::string path = write_json("case" + std::to_string(i) + ".gltf", cases[i].first);
        const std::string e = load_error(path);
        EXPECT_EQ(e.rfind(path + ": " + cases[i].second, 0), 0u) << e;
    }
    // Counts that disagree with the decoded mesh: a remark, the decoded data wins.
    // (A count beyond the file's bytes is no error here: Draco backs it.)
    json doc = draco_doc(blob);
    doc["accessors"][0]["count"] = 7;
    doc["accessors"][1]["count"] = 300000;
    const std::string path = write_json("count.gltf", doc);
    const lw::Scene s = lw::load_gltf(path);
    EXPECT_EQ(s.triangles.size(), 12u);
    ASSERT_EQ(s.notes.size(), 2u);
    EXPECT_EQ(s.notes[0], path + ": " + prim + ": POSITION accessor /accessors/0 has count 7, the Draco data 8; "
                                               "the decoded data is used");
    EXPECT_EQ(s.notes[1], path + ": " + prim + ": indices accessor /accessors/1 has count 300000, the Draco data 36; "
                                               "the decoded data is used");
}

// ------------------------------------------------------------- meshopt --

namespace {

// A 4 x 4 grid at z = x y / 4 (all vertices distinct), 18 triangles, and a
// line strip along its diagonal; every coordinate a multiple of 1/16.
struct Grid {
    std::vector<float> positions;
    std::vector<uint32_t> triangles, strip{0, 5, 10, 15};
};
Grid grid() {
    Grid g;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) g.positions.insert(g.positions.end(), {x * 0.5f, y * 0.25f, float(x * y) / 4});
    for (uint32_t y = 0; y < 3; ++y)
        for (uint32_t x = 0; x < 3; ++x) {
            const uint32_t v = y * 4 + x;
            g.triangles.insert(g.triangles.end(), {v, v + 1, v + 5, v, v + 5, v + 4});
        }
    return g;
}

std::vector<uint8_t> encode_vertices(const void* data, size_t count, size_t stride) {
    std::vector<uint8_t> out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), data, count, stride));
    return out;
}
std::vector<uint8_t> encode_triangles(const std::vector<uint32_t>& indices) {
    std::vector<uint8_t> out(meshopt_encodeIndexBufferBound(indices.size(), 16));
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}
std::vector<uint8_t> encode_sequence(const std::vector<uint32_t>& indices) {
    std::vector<uint8_t> out(meshopt_encodeIndexSequenceBound(indices.size(), 16));
    out.resize(meshopt_encodeIndexSequence(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

// A file whose views all decode from buffer 0 (a data: URI of the streams)
// and fall back to buffer 1 (no data, as gltfpack writes them).
struct MeshoptFile {
    Bytes streams;
    size_t fallback = 0;
    json views = json::array(), accessors = json::array();

    // A view of `count` x `stride` bytes; `vertex`: with the parent byteStride.
    void add(const std::vector<uint8_t>& stream, size_t stride, size_t count, const char* mode,
             const char* filter = "NONE", bool vertex = false) {
        const json ext = {{"buffer", 0}, {"byteOffset", streams.size()}, {"byteLength", stream.size()},
                          {"byteStride", stride}, {"count", count}, {"mode", mode}, {"filter", filter}};
        json v = {{"buffer", 1}, {"byteOffset", fallback}, {"byteLength", stride * count},
                  {"extensions", {{"EXT_meshopt_compression", ext}}}};
        if (vertex) v["byteStride"] = stride;
        views.push_back(v);
        streams.data.insert(streams.data.end(), stream.begin(), stream.end());
        streams.pad4();
        fallback = (fallback + stride * count + 3) / 4 * 4;
    }
    json doc(const json& meshes, const json& nodes) const {
        const json fb = {{"byteLength", fallback}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}};
        return {{"asset", {{"version", "2.0"}}},
                {"extensionsUsed", {"EXT_meshopt_compression", "EXT_mesh_gpu_instancing"}},
                {"extensionsRequired", {"EXT_meshopt_compression"}},
                {"buffers", {data_buffer(streams), fb}},
                {"bufferViews", views},
                {"accessors", accessors},
                {"meshes", meshes},
                {"nodes", nodes},
                {"scenes", {{{"nodes", {0}}}}}};
    }
};

// The grid: positions (ATTRIBUTES), u16 triangles (TRIANGLES), a u32 line
// strip (INDICES), on a node moved by +5 in z.
MeshoptFile grid_file(const Grid& g) {
    MeshoptFile f;
    f.add(encode_vertices(g.positions.data(), 16, 12), 12, 16, "ATTRIBUTES", "NONE", true);
    f.add(encode_triangles(g.triangles), 2, 54, "TRIANGLES");
    f.add(encode_sequence(g.strip), 4, 4, "INDICES");
    f.accessors = {accessor(0, 5126, 16, "VEC3"), accessor(1, 5123, 54, "SCALAR"), accessor(2, 5125, 4, "SCALAR")};
    return f;
}
json grid_doc(const MeshoptFile& f) {
    const json meshes = {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}},
                                          {{"attributes", {{"POSITION", 0}}}, {"indices", 2}, {"mode", 3}}}}}};
    return f.doc(meshes, {{{"mesh", 0}, {"translation", {0, 0, 5}}}});
}

}  // namespace

TEST_F(LoadTest, MeshoptGridIsExact) {
    const Grid g = grid();
    const lw::Scene s = lw::load_gltf(write_json("grid.gltf", grid_doc(grid_file(g))));
    // Every vertex distinct and used: the scene keeps the file's order.
    ASSERT_EQ(s.positions.size(), 16u);
    for (size_t i = 0; i < 16; ++i)
        EXPECT_EQ(s.positions[i], lw::dvec3(g.positions[3 * i], g.positions[3 * i + 1], g.positions[3 * i + 2] + 5.0)) << i;
    // The triangles in order, each as written but maybe rotated (the codec
    // may start a triangle at another corner; the winding stays).
    ASSERT_EQ(s.triangles.size(), 18u);
    for (size_t t = 0; t < 18; ++t) {
        const uint32_t* v = s.triangles[t].v;
        const uint32_t* w = &g.triangles[3 * t];
        const size_t r = v[0] == w[0] ? 0 : v[0] == w[1] ? 1 : 2;
        for (size_t k = 0; k < 3; ++k) EXPECT_EQ(v[k], w[(k + r) % 3]) << t;
    }
    ASSERT_EQ(s.lines.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(s.lines[k].v[0], g.strip[k]);
        EXPECT_EQ(s.lines[k].v[1], g.strip[k + 1]);
    }
}

TEST_F(LoadTest, MeshoptFilters) {
    // Positions through EXPONENTIAL (24-bit mantissas: exact here), u32
    // triangles, two instances whose rotations go through QUATERNION, and
    // normals through OCTAHEDRAL.
    const Grid g = grid();
    MeshoptFile f;
    std::vector<uint8_t> exp(16 * 12), quat(2 * 8), oct(16 * 4);
    meshopt_encodeFilterExp(exp.data(), 16, 12, 24, g.positions.data());
    f.add(encode_vertices(exp.data(), 16, 12), 12, 16, "ATTRIBUTES", "EXPONENTIAL", true);
    f.add(encode_triangles(g.triangles), 4, 54, "TRIANGLES");
    const float h = std::sqrt(0.5f), rotations[8] = {0, 0, 0, 1, 0, 0, h, h};  // identity; a quarter turn about +Z
    meshopt_encodeFilterQuat(quat.data(), 2, 8, 16, rotations);
    f.add(encode_vertices(quat.data(), 2, 8), 8, 2, "ATTRIBUTES", "QUATERNION");
    std::vector<float> normals;
    for (int i = 0; i < 16; ++i) normals.insert(normals.end(), {0.6f, 0.0f, -0.8f, 0.0f});
    meshopt_encodeFilterOct(oct.data(), 16, 4, 8, normals.data());
    f.add(encode_vertices(oct.data(), 16, 4), 4, 16, "ATTRIBUTES", "OCTAHEDRAL", true);
    json rotation = accessor(2, 5122, 2, "VEC4"), normal = accessor(3, 5120, 16, "VEC3");
    rotation["normalized"] = normal["normalized"] = true;
    f.accessors = {accessor(0, 5126, 16, "VEC3"), accessor(1, 5125, 54, "SCALAR"), rotation, normal};
    const json meshes = {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 3}}}, {"indices", 1}}}}}};
    const json nodes = {{{"mesh", 0}, {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", {{"ROTATION", 2}}}}}}}}};
    const std::string path = write_json("filters.gltf", f.doc(meshes, nodes));
    const lw::Scene s = lw::load_gltf(path);

    ASSERT_EQ(s.instances.size(), 2u);
    ASSERT_EQ(s.positions.size(), 32u);
    for (size_t i = 0; i < 16; ++i) {
        const lw::dvec3 p(g.positions[3 * i], g.positions[3 * i + 1], g.positions[3 * i + 2]);
        EXPECT_EQ(s.positions[i], p) << i;
        EXPECT_LT(glm::length(s.positions[16 + i] - lw::dvec3(-p.y, p.x, p.z)), 1e-4) << i;  // 16-bit quaternion
    }
    EXPECT_EQ(s.triangles.size(), 36u);

    // The normals, read as the loader reads accessors: 8-bit octahedral.
    std::ifstream in(path, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    const lw::gltf::Container file = lw::gltf::split_container(bytes);
    const lw::gltf::Data data = lw::gltf::read_data(json::parse(file.json), dir_.string(), file);
    const std::vector<double> n = lw::gltf::read_values(data, 3, 3, {5120});
    for (size_t i = 0; i < 16; ++i) EXPECT_LT(glm::length(lw::dvec3(n[3 * i], n[3 * i + 1], n[3 * i + 2]) - lw::dvec3(0.6, 0, -0.8)), 0.02);
}

TEST_F(LoadTest, MeshoptErrorsNameTheView) {
    const Grid g = grid();
    const std::string v0 = "/bufferViews/0/extensions/EXT_meshopt_compression";
    const std::string v1 = "/bufferViews/1/extensions/EXT_meshopt_compression";
    std::vector<std::pair<json, std::string>> cases;
    auto edit = [&](const std::string& problem, auto change) {
        MeshoptFile f = grid_file(g);
        json doc = grid_doc(f);
        change(f, doc);
        cases.push_back({doc, problem});
    };
    edit(v0 + ": cannot decode its ATTRIBUTES data (meshoptimizer error", [](MeshoptFile& f, json& d) {
        f.streams.data[0] ^= 0xff;  // the header byte
        d["buffers"][0] = data_buffer(f.streams);
    });
    edit(v0 + ": cannot decode its ATTRIBUTES data (meshoptimizer error", [](MeshoptFile&, json& d) {
        d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteLength"] = 20;
    });
    edit(v1 + ": cannot decode its TRIANGLES data (meshoptimizer error", [](MeshoptFile& f, json& d) {
        const size_t at = d["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["byteOffset"];
        f.streams.data[at] ^= 0xff;
        d["buffers"][0] = data_buffer(f.streams);
    });
    edit(v0 + ": claims 192 decoded bytes from 2 compressed ones, more than the codec can give", [](MeshoptFile&, json& d) {
        d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteLength"] = 2;
    });
    edit(v0 + ": count x byteStride is 192, the bufferView's byteLength is 180",
         [](MeshoptFile&, json& d) { d["bufferViews"][0]["byteLength"] = 180; });
    edit(v0 + "/count: count 300000000 is not in [1, 2^28]",
         [](MeshoptFile&, json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = 300000000; });
    edit(v0 + "/byteStride: differs from the bufferView's byteStride 12",
         [](MeshoptFile&, json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteStride"] = 16; });
    edit(v0 + "/mode: mode must be ATTRIBUTES, TRIANGLES or INDICES, not 'FOO'",
         [](MeshoptFile&, json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["mode"] = "FOO"; });
    edit(v0 + "/byteStride: must be 8 for filter QUATERNION",
         [](MeshoptFile&, json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["filter"] = "QUATERNION"; });
    edit(v1 + "/filter: must be NONE for mode TRIANGLES",
         [](MeshoptFile&, json& d) { d["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["filter"] = "EXPONENTIAL"; });
    edit(v1 + "/count: must be a multiple of 3 for mode TRIANGLES",
         [](MeshoptFile&, json& d) { d["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["count"] = 53; });
    edit(v1 + "/byteStride: must be 2 or 4 for mode TRIANGLES",
         [](MeshoptFile&, json& d) { d["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["byteStride"] = 1; });
    edit(v0 + "/buffer: its compressed data is in /buffers/1, which has no uri",
         [](MeshoptFile&, json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["buffer"] = 1; });
    edit("/accessors/2: its data is in /buffers/1, which has no uri",  // no extension: the fallback is read
         [](MeshoptFile&, json& d) { d["bufferViews"][2].erase("extensions"); });
    for (size_t i = 0; i < cases.size(); ++i) {
        const std::string path = write_json("case" + std::to_string(i) + ".gltf", cases[i].first);
        const std::string e = load_error(path);
        EXPECT_EQ(e.rfind(path + ": " + cases[i].second, 0), 0u) << i << ": " << e;
    }
}

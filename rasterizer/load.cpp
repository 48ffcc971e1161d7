// lw::load_gltf: a glTF 2.0 file (.gltf or .glb) to a Scene in world space.
//
// Steps: read the file; split a GLB into its chunks; parse the JSON; check
// the asset version and the required extensions; read the byte side
// (buffers, views, accessors: load_accessors.cpp; EXT_meshopt_compression
// views: load_meshopt.cpp); decode every mesh (KHR_draco_mesh_compression
// primitives: load_draco.cpp); read cameras and nodes; check the node
// hierarchy (one parent each, no cycles); pick the scene; walk it
// depth-first; place every mesh instance (transform, weld, drop degenerate
// triangles: conv. §4) and every camera (conv. §3).
#include "accessor.hpp"
#include "linework/linework.hpp"
#include "load_bytes.hpp"
#include "parallel.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace lw {
namespace {

using glm::dmat4;
using gltf::array_member;
using gltf::at;
using gltf::Data;
using gltf::fail;
using gltf::find;
using gltf::index_member;
using gltf::Json;
using gltf::need_object;
using gltf::number_member;
using gltf::numbers_member;
using gltf::read_indices;
using gltf::read_values;
using gltf::required;
using gltf::to_index;
using gltf::uint_member;

constexpr uint32_t kNone = ~uint32_t{0};

// ------------------------------------------------------- file and JSON --

std::vector<uint8_t> read_file(const std::string& path) {
    // A regular, non-empty file of at most 4 GiB (a GLB's own limit).
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) fail("", "no such file");
    if (fs::is_directory(st)) fail("", "is a directory, not a glTF file");
    if (!fs::is_regular_file(st)) fail("", "not a regular file");
    const uint64_t size = fs::file_size(path, ec);
    if (ec) fail("", "cannot read: " + ec.message());
    if (size == 0) fail("", "empty file");
    if (size > (uint64_t{1} << 32)) fail("", "file larger than 4 GiB");
    std::vector<uint8_t> bytes(size);
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size));
    if (!in) fail("", "cannot read the file");
    return bytes;
}

Json parse_json(std::string_view text) {
    // nlohmann's message without its "[json.exception...] " tag, one short line.
    try {
        return Json::parse(text.begin(), text.end());
    } catch (const Json::exception& e) {
        std::string what = e.what();
        if (size_t tag = what.find("] "); what.starts_with("[json") && tag != std::string::npos) what.erase(0, tag + 2);
        if (what.size() > 200) what = what.substr(0, 200) + "...";
        fail("", "invalid JSON: " + what);
    }
}

void check_asset(const Json& root) {
    // glTF 2.x only: asset.version "2.<minor>".
    if (!root.is_object()) fail("", "invalid glTF: the JSON root is not an object");
    const Json& asset = required(root, "asset", "");
    need_object(asset, "/asset");
    const Json& v = required(asset, "version", "/asset");
    const std::string s = v.is_string() ? v.get<std::string>() : gltf::shown(v);
    const bool digits = s.size() > 2 && s.find_first_not_of("0123456789", 2) == std::string::npos;
    if (!v.is_string() || !s.starts_with("2.") || !digits)
        fail("/asset/version", "glTF version " + s + " is not supported (only 2.x)");
}

bool ignorable_extension(std::string_view e) {
    // Extensions that change nothing a line drawing shows, plus the four we read.
    return e == "KHR_mesh_quantization" || e == "EXT_mesh_gpu_instancing" || e == "KHR_draco_mesh_compression" ||
           e == "EXT_meshopt_compression" || e == "KHR_texture_transform" ||
           e.starts_with("KHR_materials_") || e == "KHR_lights_punctual" || e == "KHR_texture_basisu" ||
           e == "EXT_texture_webp" || e == "EXT_texture_avif" || e == "KHR_animation_pointer" ||
           e == "KHR_xmp_json_ld";
}

void check_required_extensions(const Json& root) {
    const Json* req = array_member(root, "extensionsRequired", "");
    for (size_t i = 0; req && i < req->size(); ++i) {
        const Json& e = (*req)[i];
        if (!e.is_string()) fail(at("/extensionsRequired", i), "expected a string");
        if (!ignorable_extension(e.get<std::string>()))
            fail(at("/extensionsRequired", i),
                 "requires extension " + e.get<std::string>() + ", which linework cannot decode");
    }
}

// Arrays glTF requires to have items (minItems 1) where an empty one
// would silently draw nothing: the top-level geometry arrays, a node's
// children, a scene's nodes. Checked last, after the errors that say more.
void check_not_empty(const Json& root) {
    for (const char* key : {"buffers", "bufferViews", "accessors", "meshes", "nodes", "scenes", "cameras"})
        if (const Json* a = array_member(root, key, ""); a && a->empty()) fail(at("", key), "must not be an empty array");
    for (const char* list : {"nodes", "scenes"}) {
        const Json* items = array_member(root, list, "");
        const char* key = std::string_view(list) == "nodes" ? "children" : "nodes";
        for (size_t i = 0; items && i < items->size(); ++i) {
            const Json* a = (*items)[i].is_object() ? find((*items)[i], key) : nullptr;
            if (a && a->is_array() && a->empty()) fail(at(at(at("", list), i), key), "must not be an empty array");
        }
    }
}

// --------------------------------------------------------------- meshes --

enum Mode : int { kPoints = 0, kLines, kLineLoop, kLineStrip, kTriangles, kTriangleStrip, kTriangleFan };

struct PrimitiveRef {
    int mode = kTriangles;
    std::optional<uint32_t> position, indices;  // accessor indices
    std::optional<gltf::DracoRef> draco;        // KHR_draco_mesh_compression
};

// One primitive decoded in its mesh's local space.
struct Geometry {
    uint32_t position_accessor = 0;
    std::vector<glm::dvec3> positions;
    std::vector<uint32_t> triangles;  // 3 local vertex indices each
    std::vector<uint32_t> segments;   // 2 local vertex indices each
    double error = 0.0;               // a coordinate's quantization error (Draco), local units
};

// Every attribute (and morph target) names an accessor; all agree on count.
void check_attributes(const Json& attrs, const std::string& ptr, const Data& d, PrimitiveRef& out,
                      std::optional<uint32_t>& count) {
    need_object(attrs, ptr);
    for (const auto& [name, v] : attrs.items()) {
        const uint32_t acc = to_index(v, at(ptr, name), d.accessors.size(), "accessors");
        if (count && d.accessors[acc].count != *count) fail(at(ptr, name), "count differs from the other attributes'");
        count = d.accessors[acc].count;
        if (name == "POSITION") out.position = acc;
    }
}

PrimitiveRef read_primitive(const Json& p, const std::string& ptr, const Data& d) {
    need_object(p, ptr);
    PrimitiveRef out;
    std::optional<uint32_t> count;
    check_attributes(required(p, "attributes", ptr), at(ptr, "attributes"), d, out, count);
    out.indices = index_member(p, "indices", ptr, d.accessors.size(), "accessors");
    const uint64_t mode = uint_member(p, "mode", ptr, kTriangles);
    if (mode > kTriangleFan) fail(at(ptr, "mode"), "invalid mode " + std::to_string(mode));
    out.mode = int(mode);
    out.draco = gltf::draco_member(p, ptr, d);
    if (const Json* targets = array_member(p, "targets", ptr))
        for (size_t t = 0; t < targets->size(); ++t) {
            PrimitiveRef ignored;
            check_attributes((*targets)[t], at(at(ptr, "targets"), t), d, ignored, count);
        }
    return out;
}

// The vertex order of a primitive: its indices, else 0 .. count-1.
std::vector<uint32_t> vertex_order(const Data& d, const PrimitiveRef& p, uint32_t count) {
    if (p.indices) return read_indices(d, *p.indices, count);
    std::vector<uint32_t> order(count);
    for (uint32_t i = 0; i < count; ++i) order[i] = i;
    return order;
}

// Triangles and segments of the primitive's mode, as local vertex indices.
void assemble(int mode, const std::vector<uint32_t>& o, Geometry& g) {
    const size_t n = o.size();
    auto tri = [&](size_t a, size_t b, size_t c) { g.triangles.insert(g.triangles.end(), {o[a], o[b], o[c]}); };
    auto seg = [&](size_t a, size_t b) { g.segments.insert(g.segments.end(), {o[a], o[b]}); };
    if (mode == kTriangles) for (size_t i = 0; i + 2 < n; i += 3) tri(i, i + 1, i + 2);
    if (mode == kTriangleStrip) for (size_t i = 0; i + 2 < n; ++i) tri(i, i + 1, i + 2);
    if (mode == kTriangleFan) for (size_t i = 0; i + 2 < n; ++i) tri(0, i + 1, i + 2);
    if (mode == kLines) for (size_t i = 0; i + 1 < n; i += 2) seg(i, i + 1);
    if (mode == kLineStrip || mode == kLineLoop) for (size_t i = 0; i + 1 < n; ++i) seg(i, i + 1);
    if (mode == kLineLoop && n > 2) seg(n - 1, 0);
}

// Reads and checks /meshes (references, modes, attribute counts).
std::vector<std::vector<PrimitiveRef>> read_meshes(const Json& root, const Data& d) {
    std::vector<std::vector<PrimitiveRef>> meshes;
    const Json* ms = array_member(root, "meshes", "");
    for (size_t i = 0; ms && i < ms->size(); ++i) {
        const std::string ptr = at("/meshes", i);
        need_object((*ms)[i], ptr);
        const Json* prims = array_member((*ms)[i], "primitives", ptr);
        if (!prims || prims->empty()) fail(at(ptr, "primitives"), "a mesh needs at least one primitive");
        meshes.emplace_back();
        for (size_t j = 0; j < prims->size(); ++j)
            meshes.back().push_back(read_primitive((*prims)[j], at(at(ptr, "primitives"), j), d));
    }
    return meshes;
}

// A Draco primitive: its decoded positions and faces (TRIANGLES or
// TRIANGLE_STRIP alike: the decoder gives triangles).
void decode_draco(const Data& d, const PrimitiveRef& p, const std::string& ptr, gltf::DracoBudget& budget,
                  std::vector<std::string>& notes, Geometry& g) {
    if (p.mode != kTriangles && p.mode != kTriangleStrip)
        fail(at(ptr, "mode"), "a KHR_draco_mesh_compression primitive must be TRIANGLES or TRIANGLE_STRIP");
    gltf::DracoMesh m = gltf::decode_draco(d, *p.draco, *p.position, p.indices, ptr, budget, notes);
    for (size_t i = 0; i < m.positions.size(); i += 3)
        g.positions.emplace_back(m.positions[i], m.positions[i + 1], m.positions[i + 2]);
    g.triangles = std::move(m.triangles);
    g.error = m.error;
}

// Decodes a mesh's primitives; remarks ("<pointer>: POINTS primitive
// ignored") go to `notes`.
std::vector<Geometry> decode_mesh(const Data& d, const std::vector<PrimitiveRef>& prims, uint32_t mesh,
                                  gltf::DracoBudget& budget, std::vector<std::string>& notes) {
    std::vector<Geometry> out;
    for (size_t j = 0; j < prims.size(); ++j) {
        const PrimitiveRef& p = prims[j];
        const std::string ptr = at(at(at("/meshes", mesh), "primitives"), j);
        // POINTS and primitives without positions draw nothing: say so.
        if (p.mode == kPoints) { notes.push_back(ptr + ": POINTS primitive ignored"); continue; }
        if (!p.position) { notes.push_back(ptr + ": primitive without POSITION ignored"); continue; }
        Geometry g;
        g.position_accessor = *p.position;
        if (p.draco) {
            decode_draco(d, p, ptr, budget, notes, g);
            out.push_back(std::move(g));
            continue;
        }
        const std::vector<double> v = read_values(d, *p.position, 3, {5126, 5120, 5121, 5122, 5123});
        for (size_t i = 0; i < v.size(); i += 3) g.positions.emplace_back(v[i], v[i + 1], v[i + 2]);
        assemble(p.mode, vertex_order(d, p, uint32_t(g.positions.size())), g);
        out.push_back(std::move(g));
    }
    return out;
}

// ------------------------------------------------------------- cameras --

struct CameraInfo {
    bool ortho = false;
    double yfov = 0.0, ymag = 0.0, aspect = 0.0, znear = 0.0;
};

void read_perspective(const Json& p, const std::string& ptr, CameraInfo& c) {
    c.yfov = number_member(p, "yfov", ptr, std::nullopt);
    c.znear = number_member(p, "znear", ptr, std::nullopt);
    c.aspect = number_member(p, "aspectRatio", ptr, 0.0);
    const double zfar = number_member(p, "zfar", ptr, std::numeric_limits<double>::infinity());
    if (!(c.yfov > 0.0)) fail(at(ptr, "yfov"), "must be > 0");
    if (!(c.znear > 0.0)) fail(at(ptr, "znear"), "must be > 0");
    if (find(p, "aspectRatio") && !(c.aspect > 0.0)) fail(at(ptr, "aspectRatio"), "must be > 0");
    if (!(zfar > c.znear)) fail(at(ptr, "zfar"), "must be greater than znear");
}

void read_orthographic(const Json& o, const std::string& ptr, CameraInfo& c) {
    const double xmag = number_member(o, "xmag", ptr, std::nullopt);
    c.ymag = number_member(o, "ymag", ptr, std::nullopt);
    c.znear = number_member(o, "znear", ptr, std::nullopt);
    const double zfar = number_member(o, "zfar", ptr, std::nullopt);
    if (xmag == 0.0) fail(at(ptr, "xmag"), "must not be zero");
    if (c.ymag == 0.0) fail(at(ptr, "ymag"), "must not be zero");
    if (c.znear < 0.0) fail(at(ptr, "znear"), "must be >= 0");
    if (!(zfar > c.znear)) fail(at(ptr, "zfar"), "must be greater than znear");
}

std::vector<CameraInfo> read_cameras(const Json& root) {
    std::vector<CameraInfo> out;
    const Json* cams = array_member(root, "cameras", "");
    for (size_t i = 0; cams && i < cams->size(); ++i) {
        const Json& c = (*cams)[i];
        const std::string ptr = at("/cameras", i);
        need_object(c, ptr);
        const Json& type = required(c, "type", ptr);
        CameraInfo info;
        info.ortho = type == "orthographic";
        if (!info.ortho && type != "perspective") fail(at(ptr, "type"), "must be perspective or orthographic");
        const char* kind = info.ortho ? "orthographic" : "perspective";
        if (find(c, info.ortho ? "perspective" : "orthographic")) fail(ptr, "has both perspective and orthographic");
        const Json& params = required(c, kind, ptr);
        need_object(params, at(ptr, kind));
        if (info.ortho) read_orthographic(params, at(ptr, kind), info);
        else read_perspective(params, at(ptr, kind), info);
        out.push_back(info);
    }
    return out;
}

// --------------------------------------------------------------- nodes --

struct NodeInfo {
    std::vector<uint32_t> children;
    std::optional<uint32_t> mesh, camera;
    dmat4 local{1.0};
    std::vector<dmat4> instances;  // EXT_mesh_gpu_instancing; empty: none
};

// T * R * S with a unit quaternion (x, y, z, w); a rotation far from unit
// length is an error, a near one is normalized.
dmat4 trs(const std::vector<double>& t, const std::vector<double>& r, const std::vector<double>& s,
          const std::string& rotation_ptr) {
    const glm::dvec3 T = t.empty() ? glm::dvec3(0.0) : glm::dvec3(t[0], t[1], t[2]);
    const glm::dvec3 S = s.empty() ? glm::dvec3(1.0) : glm::dvec3(s[0], s[1], s[2]);
    glm::dquat q = r.empty() ? glm::dquat(1.0, 0.0, 0.0, 0.0) : glm::dquat(r[3], r[0], r[1], r[2]);
    const double len = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (std::abs(len - 1.0) > 1e-3) fail(rotation_ptr, "rotation quaternion is not of unit length");
    q = glm::dquat(q.w / len, q.x / len, q.y / len, q.z / len);
    return glm::translate(dmat4(1.0), T) * glm::mat4_cast(q) * glm::scale(dmat4(1.0), S);
}

dmat4 local_matrix(const Json& n, const std::string& ptr) {
    // Either an affine column-major matrix or TRS, never both.
    const std::vector<double> m = numbers_member(n, "matrix", ptr, 16);
    const std::vector<double> t = numbers_member(n, "translation", ptr, 3);
    const std::vector<double> r = numbers_member(n, "rotation", ptr, 4);
    const std::vector<double> s = numbers_member(n, "scale", ptr, 3);
    if (m.empty()) return trs(t, r, s, at(ptr, "rotation"));
    if (!t.empty() || !r.empty() || !s.empty()) fail(ptr, "has both matrix and translation/rotation/scale");
    dmat4 M;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) M[c][row] = m[size_t(c * 4 + row)];
    if (M[0][3] != 0.0 || M[1][3] != 0.0 || M[2][3] != 0.0 || M[3][3] != 1.0)
        fail(at(ptr, "matrix"), "matrix is not affine (its last row must be 0 0 0 1)");
    return M;
}

// The per-instance transforms of EXT_mesh_gpu_instancing, if the node has it.
std::vector<dmat4> gpu_instances(const Json& n, const std::string& ptr, const Data& d) {
    const Json* ext = find(n, "extensions");
    const Json* inst = ext && ext->is_object() ? find(*ext, "EXT_mesh_gpu_instancing") : nullptr;
    if (!inst) return {};
    const std::string ip = at(at(ptr, "extensions"), "EXT_mesh_gpu_instancing"), ap = at(ip, "attributes");
    need_object(*inst, ip);
    const Json& attrs = required(*inst, "attributes", ip);
    need_object(attrs, ap);
    const auto t = index_member(attrs, "TRANSLATION", ap, d.accessors.size(), "accessors");
    const auto r = index_member(attrs, "ROTATION", ap, d.accessors.size(), "accessors");
    const auto s = index_member(attrs, "SCALE", ap, d.accessors.size(), "accessors");
    const std::optional<uint32_t> first = t ? t : r ? r : s;
    if (!first) return {};
    const uint32_t count = d.accessors[*first].count;
    for (auto a : {t, r, s})
        if (a && d.accessors[*a].count != count) fail(ap, "attributes differ in count");
    const auto read = [&](std::optional<uint32_t> a, int n, std::initializer_list<int> types) {
        return a ? read_values(d, *a, n, types) : std::vector<double>();
    };
    const std::vector<double> T = read(t, 3, {5126, 5120, 5121, 5122, 5123});
    const std::vector<double> R = read(r, 4, {5126, 5120, 5122});
    const std::vector<double> S = read(s, 3, {5126, 5120, 5121, 5122, 5123});
    std::vector<dmat4> out;
    for (size_t i = 0; i < count; ++i) {
        auto part = [i](const std::vector<double>& v, size_t n) {
            return v.empty() ? std::vector<double>() : std::vector<double>(v.begin() + long(i * n), v.begin() + long(i * n + n));
        };
        out.push_back(trs(part(T, 3), part(R, 4), part(S, 3), at("/accessors", r.value_or(0))));
    }
    return out;
}

std::vector<NodeInfo> read_nodes(const Json& root, const Data& d, size_t meshes, size_t cameras) {
    std::vector<NodeInfo> out;
    const Json* nodes = array_member(root, "nodes", "");
    const size_t n = nodes ? nodes->size() : 0;
    for (size_t i = 0; i < n; ++i) {
        const Json& j = (*nodes)[i];
        const std::string ptr = at("/nodes", i);
        need_object(j, ptr);
        NodeInfo info;
        if (const Json* ch = array_member(j, "children", ptr))
            for (size_t k = 0; k < ch->size(); ++k)
                info.children.push_back(to_index((*ch)[k], at(at(ptr, "children"), k), n, "nodes"));
        info.mesh = index_member(j, "mesh", ptr, meshes, "meshes");
        info.camera = index_member(j, "camera", ptr, cameras, "cameras");
        info.local = local_matrix(j, ptr);
        if (info.mesh) info.instances = gpu_instances(j, ptr, d);
        out.push_back(std::move(info));
    }
    return out;
}

void check_cycles(const std::vector<uint32_t>& parent) {
    // Climb from every node; meeting a node of this same climb is a cycle.
    std::vector<uint32_t> climb(parent.size(), kNone);
    for (uint32_t i = 0; i < parent.size(); ++i) {
        uint32_t v = i;
        while (v != kNone && climb[v] == kNone) {
            climb[v] = i;
            v = parent[v];
        }
        if (v != kNone && climb[v] == i) fail(at("/nodes", v), "node is its own ancestor (a cycle in the node hierarchy)");
    }
}

// Each node's parent (kNone for roots); two parents or a cycle is an error.
std::vector<uint32_t> parents_of(const std::vector<NodeInfo>& nodes) {
    std::vector<uint32_t> parent(nodes.size(), kNone);
    for (uint32_t p = 0; p < nodes.size(); ++p)
        for (uint32_t c : nodes[p].children) {
            if (parent[c] != kNone)
                fail(at("/nodes", c), "node has two parents (/nodes/" + std::to_string(parent[c]) + " and /nodes/" +
                                          std::to_string(p) + ")");
            parent[c] = p;
        }
    check_cycles(parent);
    return parent;
}

// --------------------------------------------------------------- scene --

std::vector<uint32_t> scene_nodes(const Json& scene, const std::string& ptr, const std::vector<uint32_t>& parent) {
    // Roots only, each once.
    need_object(scene, ptr);
    std::vector<uint32_t> roots;
    std::vector<bool> seen(parent.size(), false);
    const Json* list = array_member(scene, "nodes", ptr);
    for (size_t k = 0; list && k < list->size(); ++k) {
        const std::string kp = at(at(ptr, "nodes"), k);
        const uint32_t n = to_index((*list)[k], kp, parent.size(), "nodes");
        if (parent[n] != kNone)
            fail(kp, "node /nodes/" + std::to_string(n) + " is not a root (its parent is /nodes/" +
                         std::to_string(parent[n]) + ")");
        if (seen[n]) fail(kp, "node /nodes/" + std::to_string(n) + " is listed twice");
        seen[n] = true;
        roots.push_back(n);
    }
    return roots;
}

// The default scene's roots, else scene 0's, else every root node. Every
// scene is checked, used or not.
std::vector<uint32_t> scene_roots(const Json& root, const std::vector<uint32_t>& parent) {
    const Json* scenes = array_member(root, "scenes", "");
    const size_t count = scenes ? scenes->size() : 0;
    std::optional<uint32_t> pick = index_member(root, "scene", "", count, "scenes");
    if (!pick && count > 0) pick = 0;
    std::vector<uint32_t> roots;
    for (size_t s = 0; s < count; ++s) {
        std::vector<uint32_t> r = scene_nodes((*scenes)[s], at("/scenes", s), parent);
        if (s == pick) roots = std::move(r);
    }
    if (!pick)
        for (uint32_t n = 0; n < parent.size(); ++n)
            if (parent[n] == kNone) roots.push_back(n);
    return roots;
}

struct Placed {
    uint32_t node;
    dmat4 world;
};

bool finite(const dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Depth-first, iteratively: roots in order, children in listed order.
std::vector<Placed> walk(const std::vector<NodeInfo>& nodes, const std::vector<uint32_t>& roots) {
    std::vector<Placed> out, stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, dmat4(1.0)});
    while (!stack.empty()) {
        const Placed top = stack.back();
        stack.pop_back();
        const dmat4 world = top.world * nodes[top.node].local;
        if (!finite(world)) fail(at("/nodes", top.node), "world transform is not finite");
        out.push_back({top.node, world});
        const std::vector<uint32_t>& ch = nodes[top.node].children;
        for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back({*it, world});
    }
    return out;
}

// ------------------------------------------------------------ placement --

// Welds points equal as numbers (-0.0 == +0.0), numbering them in order of
// first appearance: an open-addressing hash table over `points`. A slot
// holds the point's index and 32 bits of its hash (a tag), so a probe reads
// `points` only when the tags agree; callers hash a point some vertices
// ahead and prefetch its slot, so the table's cache misses overlap.
class Welder {
public:
    // At most 2/3 full (a tagged slot is 8 bytes: the table stays 4-12 bytes a point).
    explicit Welder(size_t expected) : slots_(std::bit_ceil(expected + expected / 2 + 2), kEmpty) { points.reserve(expected); }

    // The point with one bit pattern per number (-0.0 + 0.0 == +0.0), and its hash.
    static glm::dvec3 canonical(glm::dvec3 p) { return p + glm::dvec3(0.0); }
    static uint64_t hash(const glm::dvec3& p) {
        uint64_t h = 0x9E3779B97F4A7C15ull;
        for (int k = 0; k < 3; ++k) h = (h ^ std::bit_cast<uint64_t>(p[k])) * 0xBF58476D1CE4E5B9ull, h ^= h >> 31;
        return h;
    }
    void prefetch(uint64_t h) const { __builtin_prefetch(slots_.data() + (h & (slots_.size() - 1)), 1); }

    // The index of canonical point p with hash h, added if new.
    uint32_t add(const glm::dvec3& p, uint64_t h) {
        const size_t mask = slots_.size() - 1;
        const uint64_t tag = h >> 32;
        for (size_t i = h & mask;; i = (i + 1) & mask) {
            const uint64_t s = slots_[i];
            if (s == kEmpty) {
                const uint32_t index = uint32_t(points.size());
                slots_[i] = tag << 32 | index;
                points.push_back(p);
                return index;
            }
            if (s >> 32 == tag && points[uint32_t(s)] == p) return uint32_t(s);
        }
    }

    std::vector<glm::dvec3> points;

private:
    static constexpr uint64_t kEmpty = ~uint64_t{0};  // indices stay below 2^28
    std::vector<uint64_t> slots_;
};

bool degenerate(const std::vector<glm::dvec3>& p, uint32_t a, uint32_t b, uint32_t c) {
    if (a == b || b == c || a == c) return true;
    const glm::dvec3 n = glm::cross(p[b] - p[a], p[c] - p[a]);
    return n.x == 0.0 && n.y == 0.0 && n.z == 0.0;
}

// An instance's welded vertices and its kept triangles and segments.
struct Welded {
    std::vector<glm::dvec3> points;
    std::vector<uint32_t> triangles, segments;
    double error = 0.0;  // how far a world position may be off its source
};

Welded weld(const std::vector<Geometry>& geo, const dmat4& world, uint32_t node) {
    size_t total = 0;
    for (const Geometry& g : geo) total += g.positions.size();
    Welder w(total);
    Welded out;
    size_t corners = 0;
    for (const Geometry& g : geo) corners += g.triangles.size();
    out.triangles.reserve(corners);
    for (const Geometry& g : geo) {
        // World positions, welded; then this primitive's triangles and segments.
        const size_t n = g.positions.size();
        std::vector<uint32_t> id(n);
        // Vertex i is placed and hashed (its slot prefetched) kAhead vertices
        // before it is welded; a ring holds the ones in between.
        constexpr size_t kAhead = 16;
        glm::dvec3 ring_p[kAhead];
        uint64_t ring_h[kAhead];
        auto place = [&](size_t i) {
            const glm::dvec3 p = Welder::canonical(glm::dvec3(world * glm::dvec4(g.positions[i], 1.0)));
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                fail(at("/accessors", g.position_accessor), "vertex " + std::to_string(i) +
                         " is not finite in world space (node /nodes/" + std::to_string(node) + ")");
            if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > gltf::kMaxCoordinate)
                fail(at("/accessors", g.position_accessor), "vertex " + std::to_string(i) +
                         " is beyond 1e100 in world space (node /nodes/" + std::to_string(node) + ")");
            ring_p[i % kAhead] = p;
            w.prefetch(ring_h[i % kAhead] = Welder::hash(p));
        };
        for (size_t i = 0; i < std::min(n, kAhead); ++i) place(i);
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 p = ring_p[i % kAhead];
            const uint64_t h = ring_h[i % kAhead];
            if (i + kAhead < n) place(i + kAhead);
            id[i] = w.add(p, h);
        }
        for (size_t t = 0; t < g.triangles.size(); t += 3) {
            const uint32_t a = id[g.triangles[t]], b = id[g.triangles[t + 1]], c = id[g.triangles[t + 2]];
            if (!degenerate(w.points, a, b, c)) out.triangles.insert(out.triangles.end(), {a, b, c});
        }
        for (size_t s = 0; s < g.segments.size(); s += 2)
            if (id[g.segments[s]] != id[g.segments[s + 1]])
                out.segments.insert(out.segments.end(), {id[g.segments[s]], id[g.segments[s + 1]]});
    }
    out.points = std::move(w.points);
    // Each local coordinate e off: the world point is off by at most the
    // world matrix applied to the farthest corner of the cube [-e, e]^3.
    double e = 0.0;
    for (const Geometry& g : geo) e = std::max(e, g.error);
    const glm::dvec3 c0(world[0]), c1(world[1]), c2(world[2]);
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) out.error = std::max(out.error, e * glm::length(c0 + s1 * c1 + s2 * c2));
    return out;
}

// Appends an instance, keeping only the vertices its triangles and
// segments use (in their welded order). Sizes: check_placed_size.
void append_instance(Scene& scene, const Welded& w, uint32_t node, uint32_t mesh) {
    std::vector<bool> used(w.points.size(), false);
    for (uint32_t v : w.triangles) used[v] = true;
    for (uint32_t v : w.segments) used[v] = true;
    const size_t vertices = size_t(std::count(used.begin(), used.end(), true));
    Instance inst{node, mesh, uint32_t(scene.positions.size()), uint32_t(vertices),
                  uint32_t(scene.triangles.size()), uint32_t(w.triangles.size() / 3), w.error};
    // Room for this instance, growing geometrically (many small instances stay linear).
    auto grow = [](auto& v, size_t more) {
        if (v.capacity() < v.size() + more) v.reserve(std::max(v.size() + more, 2 * v.capacity()));
    };
    grow(scene.positions, vertices);
    grow(scene.triangles, w.triangles.size() / 3);
    grow(scene.lines, w.segments.size() / 2);
    std::vector<uint32_t> remap(w.points.size(), kNone);
    for (size_t i = 0; i < used.size(); ++i)
        if (used[i]) {
            remap[i] = uint32_t(scene.positions.size());
            scene.positions.push_back(w.points[i]);
        }
    const uint32_t id = uint32_t(scene.instances.size());
    const std::vector<uint32_t>& t = w.triangles;
    const std::vector<uint32_t>& s = w.segments;
    for (size_t k = 0; k < t.size(); k += 3) scene.triangles.push_back({{remap[t[k]], remap[t[k + 1]], remap[t[k + 2]]}, id});
    for (size_t k = 0; k < s.size(); k += 2) scene.lines.push_back({{remap[s[k]], remap[s[k + 1]]}, id});
    scene.instances.push_back(inst);
}

SceneCamera place_camera(const CameraInfo& c, const Placed& p, uint32_t camera) {
    // Eye at the node's origin, looking down its -Z with +Y up (conv. §3).
    // glTF only says yfov SHOULD be < pi; a camera we draw with must.
    if (!c.ortho && c.yfov >= std::numbers::pi)
        fail(at(at(at("/cameras", camera), "perspective"), "yfov"), "must be less than pi to draw with");
    SceneCamera out;
    out.node = p.node;
    out.camera = camera;
    out.eye = glm::dvec3(p.world[3]);
    out.forward = -glm::dvec3(p.world[2]);
    out.up = glm::dvec3(p.world[1]);
    out.orthographic = c.ortho;
    out.yfov_rad = c.ortho ? 0.0 : c.yfov;
    out.ymag = c.ortho ? c.ymag : 0.0;
    out.aspect_ratio = c.aspect;
    out.znear = c.znear;
    return out;
}

struct Model {
    std::vector<std::vector<Geometry>> meshes;  // decoded, local space
    std::vector<CameraInfo> cameras;
    std::vector<NodeInfo> nodes;
};

// The placed scene's size before welding is held to kMaxPlaced, node by
// node, before anything is placed.
void check_placed_size(const Model& m, const std::vector<Placed>& order) {
    uint64_t vertices = 0, triangles = 0, segments = 0;
    for (const Placed& p : order) {
        const NodeInfo& n = m.nodes[p.node];
        if (!n.mesh) continue;
        const uint64_t copies = std::max<uint64_t>(n.instances.size(), 1);
        for (const Geometry& g : m.meshes[*n.mesh]) {
            vertices += copies * g.positions.size();
            triangles += copies * (g.triangles.size() / 3);
            segments += copies * (g.segments.size() / 2);
        }
        if (vertices > gltf::kMaxPlaced || triangles > gltf::kMaxPlaced || segments > gltf::kMaxPlaced)
            fail(at("/nodes", p.node), "scene too large (more than 2^26 vertices, triangles or lines once placed)");
    }
}

// Every placed node's camera and mesh instances, in walk order. Instances
// are welded side by side, a batch at a time (so that no more than a batch
// is held twice), and appended in order.
void build(Scene& scene, const Model& m, const std::vector<Placed>& order, int threads) {
    check_placed_size(m, order);
    struct Job {
        uint32_t node, mesh;
        dmat4 world;
    };
    std::vector<Job> jobs;
    for (const Placed& p : order) {
        const NodeInfo& n = m.nodes[p.node];
        if (n.camera) scene.cameras.push_back(place_camera(m.cameras[*n.camera], p, *n.camera));
        if (!n.mesh) continue;
        if (n.instances.empty()) jobs.push_back({p.node, *n.mesh, p.world});
        for (const dmat4& inst : n.instances) jobs.push_back({p.node, *n.mesh, p.world * inst});
    }
    constexpr size_t kBatch = 64;
    std::vector<Welded> welded(std::min(jobs.size(), kBatch));
    for (size_t first = 0; first < jobs.size(); first += kBatch) {
        const size_t n = std::min(kBatch, jobs.size() - first);
        parallel_each(n, threads, [&](size_t i) {
            const Job& j = jobs[first + i];
            welded[i] = weld(m.meshes[j.mesh], j.world, j.node);
        });
        for (size_t i = 0; i < n; ++i) {
            append_instance(scene, welded[i], jobs[first + i].node, jobs[first + i].mesh);
            welded[i] = Welded{};
        }
    }
}

// Every mesh decoded, used or not, with its remarks in mesh order. Draco
// meshes one after another, in order (they share the decoding budget);
// the others side by side.
std::vector<std::vector<Geometry>> decode_meshes(const Data& data, const std::vector<std::vector<PrimitiveRef>>& prims,
                                                 int threads, std::vector<std::string>& notes) {
    const size_t n = prims.size();
    std::vector<std::vector<Geometry>> meshes(n);
    std::vector<std::vector<std::string>> mesh_notes(n);
    auto draco = [&](size_t i) {
        return std::any_of(prims[i].begin(), prims[i].end(), [](const PrimitiveRef& p) { return bool(p.draco); });
    };
    gltf::DracoBudget budget, unused;
    std::exception_ptr draco_error;
    size_t draco_failed = n;
    for (size_t i = 0; i < n && !draco_error; ++i) {
        if (!draco(i)) continue;
        try {
            meshes[i] = decode_mesh(data, prims[i], uint32_t(i), budget, mesh_notes[i]);
        } catch (...) {
            draco_error = std::current_exception();
            draco_failed = i;
        }
    }
    // (Only a failure before the Draco one is thrown instead of it, as in one pass in order.)
    parallel_each(draco_failed, threads, [&](size_t i) {
        if (!draco(i)) meshes[i] = decode_mesh(data, prims[i], uint32_t(i), unused, mesh_notes[i]);
    });
    if (draco_error) std::rethrow_exception(draco_error);
    for (std::vector<std::string>& v : mesh_notes) notes.insert(notes.end(), v.begin(), v.end());
    return meshes;
}

Scene load(std::span<const uint8_t> bytes, const std::string& name, const std::string& dir, int threads) {
    const bool glb_name = std::filesystem::path(name).extension() == ".glb";
    const gltf::Container file = gltf::split_container(bytes, glb_name);  // GLB chunks, or all JSON
    const Json root = parse_json(file.json);                              // the document
    check_asset(root);                                                    // glTF 2.x
    check_required_extensions(root);                                      // nothing we cannot decode
    const gltf::Data data = gltf::read_data(root, dir, file);
    const auto prims = read_meshes(root, data);                           // checked references
    Scene scene;
    Model m;
    m.meshes = decode_meshes(data, prims, threads, scene.notes);          // every mesh, used or not
    m.cameras = read_cameras(root);
    m.nodes = read_nodes(root, data, m.meshes.size(), m.cameras.size());
    const std::vector<uint32_t> roots = scene_roots(root, parents_of(m.nodes));
    check_not_empty(root);                                                // minItems 1
    build(scene, m, walk(m.nodes, roots), threads);                       // placed, welded
    for (std::string& note : scene.notes) note = name + ": " + note;
    return scene;
}

// Every problem becomes one lw::Error "<name>: <pointer>: <problem>".
template <class F>
Scene guarded(const std::string& name, F&& f) {
    try {
        return f();
    } catch (const gltf::Problem& p) {
        std::string what = name + ": " + p.what();
        for (char& c : what)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';  // one printable line
        throw Error(what);
    } catch (const std::bad_alloc&) {
        throw Error(name + ": out of memory");
    }
}

}  // namespace

Scene load_gltf(const std::string& path, int threads) {
    return guarded(path, [&] {
        const std::vector<uint8_t> bytes = read_file(path);  // the whole file
        return load(bytes, path, std::filesystem::path(path).parent_path().string(), threads);
    });
}

Scene load_gltf_bytes(std::span<const uint8_t> bytes, const std::string& name, const std::string& dir, int threads) {
    return guarded(name, [&] {
        if (bytes.empty()) fail("", "empty file");
        if (bytes.size() > (uint64_t{1} << 32)) fail("", "file larger than 4 GiB");
        return load(bytes, name, dir, threads);
    });
}

}  // namespace lw

// Writes the benchmark torus knot of issue 3 as a .glb: a (2,3) torus-knot
// tube with centre curve ((R + r cos 3t) cos 2t, (R + r cos 3t) sin 2t,
// r sin 3t), R = 1, r = 0.45, tube radius 0.2; nu segments along t, nv
// around the tube: 2 nu nv triangles, indexed, consistently wound, with normals.
//   make_knot OUT.glb [nu nv]        (defaults 2000 250: 1,000,000 triangles)
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct V3 {
    double x, y, z;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 unit(V3 a) { return (1.0 / std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z)) * a; }

V3 curve(double t) {
    const double R = 1.0, r = 0.45;
    return {(R + r * std::cos(3 * t)) * std::cos(2 * t), (R + r * std::cos(3 * t)) * std::sin(2 * t), r * std::sin(3 * t)};
}

void put(std::vector<uint8_t>& b, const void* p, size_t n) {
    const auto* c = static_cast<const uint8_t*>(p);
    b.insert(b.end(), c, c + n);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2 && argc != 4) {
        std::fprintf(stderr, "usage: make_knot OUT.glb [nu nv]\n");
        return 2;
    }
    const int nu = argc == 4 ? std::atoi(argv[2]) : 2000, nv = argc == 4 ? std::atoi(argv[3]) : 250;
    if (nu < 3 || nv < 3) return 2;
    const double tube = 0.2;
    std::vector<float> pos, nrm;
    std::vector<uint32_t> idx;
    for (int i = 0; i < nu; ++i) {
        const double t = 2 * M_PI * i / nu, h = 1e-4;
        const V3 c = curve(t);
        const V3 T = unit(curve(t + h) - curve(t - h));                  // tangent
        const V3 N = unit(cross(T, cross(curve(t + h) + curve(t - h) - 2.0 * c, T)));  // towards the curvature
        const V3 B = cross(T, N);
        for (int j = 0; j < nv; ++j) {
            const double a = 2 * M_PI * j / nv;
            const V3 n = std::cos(a) * N + std::sin(a) * B;
            const V3 p = c + tube * n;
            pos.insert(pos.end(), {float(p.x), float(p.y), float(p.z)});
            nrm.insert(nrm.end(), {float(n.x), float(n.y), float(n.z)});
        }
    }
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const uint32_t a = uint32_t(i * nv + j), b = uint32_t(((i + 1) % nu) * nv + j),
                           c = uint32_t(((i + 1) % nu) * nv + (j + 1) % nv), d = uint32_t(i * nv + (j + 1) % nv);
            idx.insert(idx.end(), {a, b, c, a, c, d});
        }
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (size_t k = 0; k < pos.size(); ++k) {
        lo[k % 3] = std::min(lo[k % 3], pos[k]);
        hi[k % 3] = std::max(hi[k % 3], pos[k]);
    }
    const size_t nvert = pos.size() / 3, pbytes = pos.size() * 4, ibytes = idx.size() * 4;
    char json[2048];
    std::snprintf(json, sizeof json,
                  "{\"asset\":{\"version\":\"2.0\",\"generator\":\"linework bench/make_knot\"},\"scene\":0,"
                  "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0,\"name\":\"knot\"}],"
                  "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1},\"indices\":2}]}],"
                  "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC3\","
                  "\"min\":[%.9g,%.9g,%.9g],\"max\":[%.9g,%.9g,%.9g]},"
                  "{\"bufferView\":1,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC3\"},"
                  "{\"bufferView\":2,\"componentType\":5125,\"count\":%zu,\"type\":\"SCALAR\"}],"
                  "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":%zu,\"target\":34962},"
                  "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu,\"target\":34962},"
                  "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu,\"target\":34963}],"
                  "\"buffers\":[{\"byteLength\":%zu}]}",
                  nvert, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], nvert, idx.size(), pbytes, pbytes, pbytes,
                  2 * pbytes, ibytes, 2 * pbytes + ibytes);
    std::string js = json;
    while (js.size() % 4) js += ' ';
    const uint32_t binlen = uint32_t(2 * pbytes + ibytes), total = uint32_t(12 + 8 + js.size() + 8 + binlen);
    std::vector<uint8_t> out;
    const uint32_t hdr[3] = {0x46546C67u, 2u, total}, jh[2] = {uint32_t(js.size()), 0x4E4F534Au},
                   bh[2] = {binlen, 0x004E4942u};
    put(out, hdr, 12);
    put(out, jh, 8);
    put(out, js.data(), js.size());
    put(out, bh, 8);
    put(out, pos.data(), pbytes);
    put(out, nrm.data(), pbytes);
    put(out, idx.data(), ibytes);
    FILE* f = std::fopen(argv[1], "wb");
    if (!f || std::fwrite(out.data(), 1, out.size(), f) != out.size() || std::fclose(f) != 0) {
        std::fprintf(stderr, "make_knot: cannot write %s\n", argv[1]);
        return 1;
    }
    std::printf("%s: %zu vertices, %zu triangles\n", argv[1], nvert, idx.size() / 3);
    return 0;
}

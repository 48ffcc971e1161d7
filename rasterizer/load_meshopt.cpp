// EXT_meshopt_compression: a bufferView whose bytes are decoded, with
// meshoptimizer's decoders, from a range of another buffer; the view's own
// buffer is then only a fallback (often one without data). See accessor.hpp.
//
// Nothing here trusts the file: every rule of the extension that keeps the
// decoders' preconditions is checked, and the claimed decoded size is
// bounded before anything is allocated.
#include "accessor.hpp"

#include <meshoptimizer.h>

namespace lw::gltf {
namespace {

// No valid stream decodes to more than 64 bytes a compressed byte: the
// attribute codec spends at least a 2-bit header on every 16 bytes (one
// byte of 16 elements), the triangle codec a byte a triangle (6 or 12
// bytes), the index codec a byte an index (2 or 4 bytes).
constexpr uint64_t kMaxRatio = 64;

std::string string_member(const Json& obj, const char* key, const std::string& ptr, const char* fallback) {
    const Json* v = find(obj, key);
    if (!v && fallback) return fallback;
    const Json& s = v ? *v : required(obj, key, ptr);
    if (!s.is_string()) fail(at(ptr, key), "expected a string, got " + shown(s));
    return s.get<std::string>();
}

struct Params {
    uint32_t buffer = 0;
    uint64_t offset = 0, length = 0, stride = 0, count = 0;
    std::string mode, filter;
};

// The extension's properties, checked against the rules the spec gives
// (which are also the decoders' preconditions).
Params read_params(const Json& e, const std::string& ep, const BufferView& view, size_t buffers) {
    Params p;
    p.buffer = to_index(required(e, "buffer", ep), at(ep, "buffer"), buffers, "buffers");
    p.offset = uint_member(e, "byteOffset", ep, 0);
    p.length = uint_member(e, "byteLength", ep, std::nullopt);
    p.stride = uint_member(e, "byteStride", ep, std::nullopt);
    p.count = uint_member(e, "count", ep, std::nullopt);
    p.mode = string_member(e, "mode", ep, nullptr);
    p.filter = string_member(e, "filter", ep, "NONE");
    const bool attributes = p.mode == "ATTRIBUTES";
    if (!attributes && p.mode != "TRIANGLES" && p.mode != "INDICES")
        fail(at(ep, "mode"), "mode must be ATTRIBUTES, TRIANGLES or INDICES, not '" + p.mode + "'");
    if (p.filter != "NONE" && p.filter != "OCTAHEDRAL" && p.filter != "QUATERNION" && p.filter != "EXPONENTIAL")
        fail(at(ep, "filter"), "filter must be NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL, not '" + p.filter + "'");
    if (attributes && (p.stride == 0 || p.stride % 4 != 0 || p.stride > 256))
        fail(at(ep, "byteStride"), "must be a multiple of 4 in [4, 256] for mode ATTRIBUTES");
    if (!attributes && p.stride != 2 && p.stride != 4) fail(at(ep, "byteStride"), "must be 2 or 4 for mode " + p.mode);
    if (!attributes && p.filter != "NONE") fail(at(ep, "filter"), "must be NONE for mode " + p.mode);
    if (p.filter == "OCTAHEDRAL" && p.stride != 4 && p.stride != 8)
        fail(at(ep, "byteStride"), "must be 4 or 8 for filter OCTAHEDRAL");
    if (p.filter == "QUATERNION" && p.stride != 8) fail(at(ep, "byteStride"), "must be 8 for filter QUATERNION");
    if (p.count == 0 || p.count > kMaxCount)
        fail(at(ep, "count"), "count " + std::to_string(p.count) + " is not in [1, 2^28]");
    if (p.mode == "TRIANGLES" && p.count % 3 != 0) fail(at(ep, "count"), "must be a multiple of 3 for mode TRIANGLES");
    if (view.stride && view.stride != p.stride)
        fail(at(ep, "byteStride"), "differs from the bufferView's byteStride " + std::to_string(view.stride));
    if (p.count * p.stride != view.length)
        fail(ep, "count x byteStride is " + std::to_string(p.count * p.stride) + ", the bufferView's byteLength is " +
                     std::to_string(view.length));
    if (p.length == 0) fail(at(ep, "byteLength"), "must be at least 1");
    return p;
}

}  // namespace

std::optional<std::vector<uint8_t>> decode_meshopt(const Json& v, const std::string& ptr, const BufferView& view,
                                                   const std::vector<Buffer>& buffers, uint64_t& total) {
    const Json* exts = find(v, "extensions");
    const Json* e = exts && exts->is_object() ? find(*exts, "EXT_meshopt_compression") : nullptr;
    if (!e) return std::nullopt;
    const std::string ep = at(at(ptr, "extensions"), "EXT_meshopt_compression");
    need_object(*e, ep);
    const Params p = read_params(*e, ep, view, buffers.size());

    // The compressed range, then the size it claims to decode to.
    const Buffer& b = buffers[p.buffer];
    if (p.offset > b.byte_length || p.length > b.byte_length - p.offset)
        fail(ep, "range exceeds buffer /buffers/" + std::to_string(p.buffer) + " (needs " +
                     std::to_string(p.offset + p.length) + " bytes, has " + std::to_string(b.byte_length) + ")");
    if (!b.missing.empty())
        fail(at(ep, "buffer"), "its compressed data is in /buffers/" + std::to_string(p.buffer) + ", which " + b.missing);
    const uint64_t size = view.length;
    if (size > kMaxRatio * p.length)
        fail(ep, "claims " + std::to_string(size) + " decoded bytes from " + std::to_string(p.length) +
                     " compressed ones, more than the codec can give");
    if (size > kMaxDecodedBytes - total)
        fail(ep, "decoded views would exceed " + std::to_string(kMaxDecodedBytes >> 30) + " GiB in all");
    total += size;

    std::vector<uint8_t> out(size);
    const unsigned char* src = b.bytes.data() + p.offset;
    const size_t n = size_t(p.count), stride = size_t(p.stride);
    const int rc = p.mode == "ATTRIBUTES" ? meshopt_decodeVertexBuffer(out.data(), n, stride, src, p.length)
                   : p.mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out.data(), n, stride, src, p.length)
                                           : meshopt_decodeIndexSequence(out.data(), n, stride, src, p.length);
    if (rc != 0) fail(ep, "cannot decode its " + p.mode + " data (meshoptimizer error " + std::to_string(rc) + ")");
    if (p.filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), n, stride);
    if (p.filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), n, stride);
    if (p.filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), n, stride);
    return out;
}

}  // namespace lw::gltf

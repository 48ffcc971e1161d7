// Internal to the glTF loader (load.cpp, load_accessors.cpp): the byte side
// of a glTF file -- GLB container, buffers, buffer views, accessors -- read
// from the parsed JSON with every reference, type and byte range checked,
// plus the JSON helpers both files use.
//
// Nothing here trusts the file. Every failure throws gltf::Problem, whose
// text is "<glTF pointer>: <problem>"; load_gltf prefixes the file's path.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace lw::gltf {

using Json = nlohmann::json;

// Caps that keep every count a file claims within uint32 and sane memory.
inline constexpr uint64_t kMaxCount = uint64_t{1} << 28;

// A problem with the file: "<glTF pointer>: <problem>".
struct Problem : std::runtime_error {
    using std::runtime_error::runtime_error;
};
[[noreturn]] void fail(const std::string& pointer, const std::string& what);

// ----------------------------------------------------------- JSON access --
// `ptr` is always the JSON pointer of the value (or object) passed in.

std::string at(const std::string& ptr, std::string_view key);  // escapes ~ and /
std::string at(const std::string& ptr, size_t index);
const Json* find(const Json& obj, const char* key);             // nullptr if absent
const Json& required(const Json& obj, const char* key, const std::string& ptr);
void need_object(const Json& v, const std::string& ptr);
// The array obj[key], or nullptr when absent; fails when it is no array.
const Json* array_member(const Json& obj, const char* key, const std::string& ptr);
std::string shown(const Json& v);                              // short, for messages
uint64_t to_uint(const Json& v, const std::string& ptr);        // integer >= 0
uint64_t uint_member(const Json& obj, const char* key, const std::string& ptr,
                     std::optional<uint64_t> fallback);          // none: required
// An index into the top-level array `array` ("accessors") of `size` objects.
uint32_t to_index(const Json& v, const std::string& ptr, size_t size, const char* array);
std::optional<uint32_t> index_member(const Json& obj, const char* key, const std::string& ptr,
                                     size_t size, const char* array);
bool bool_member(const Json& obj, const char* key, const std::string& ptr, bool fallback);
double to_number(const Json& v, const std::string& ptr);        // finite
double number_member(const Json& obj, const char* key, const std::string& ptr,
                     std::optional<double> fallback);
// obj[key] as exactly n finite numbers, or empty when absent.
std::vector<double> numbers_member(const Json& obj, const char* key, const std::string& ptr,
                                   size_t n);

// -------------------------------------------------------------- the bytes --

// A file split into its JSON text and, for a GLB, its BIN chunk.
struct Container {
    bool glb = false;
    std::string_view json;
    std::optional<std::span<const uint8_t>> bin;
};
// A GLB (by its magic) is checked chunk by chunk; anything else is JSON,
// unless the file's name says .glb.
Container split_container(std::span<const uint8_t> file, bool glb_name = false);

struct Buffer {
    uint64_t byte_length = 0;
    std::span<const uint8_t> bytes;  // byte_length bytes, in `owned` or the GLB
    std::vector<uint8_t> owned;
    std::string missing;             // why there are no bytes (no uri, remote uri)
};
struct BufferView {
    uint32_t buffer = 0;
    uint64_t offset = 0, length = 0;
    uint32_t stride = 0;         // 0: tightly packed
};
struct Sparse {
    uint32_t count = 0;
    uint32_t index_view = 0, value_view = 0;
    uint64_t index_offset = 0, value_offset = 0;
    int index_type = 0;
};
struct Accessor {
    std::optional<uint32_t> view;
    uint64_t offset = 0;
    int component_type = 0;
    bool normalized = false;
    uint32_t count = 0;
    int components = 0;          // 0: a type glTF does not define
    bool matrix = false;
    std::optional<Sparse> sparse;
};
struct Data {
    std::vector<Buffer> buffers;
    std::vector<BufferView> views;
    std::vector<Accessor> accessors;
};

// Reads and checks /buffers, /bufferViews and /accessors. External buffers
// are resolved against `dir`; a GLB's first buffer without uri is its BIN
// chunk, which must outlive the Data.
Data read_data(const Json& root, const std::string& dir, const Container& file);

// The values of accessor `index` (count x components doubles, normalized
// integers mapped per the glTF spec, sparse substitution applied). Fails
// unless it has `components` components of one of `types`, or when a value
// is not finite.
std::vector<double> read_values(const Data& d, uint32_t index, int components,
                                std::initializer_list<int> types);
// The values of an index accessor, each checked to be < vertex_count.
std::vector<uint32_t> read_indices(const Data& d, uint32_t index, uint32_t vertex_count);

}  // namespace lw::gltf

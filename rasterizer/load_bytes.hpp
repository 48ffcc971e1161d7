// Internal: the glTF loader over bytes already in memory, for the fuzz
// targets (fuzz/) and the tests. Not part of the public header.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "linework/linework.hpp"

namespace lw {

// Loads a glTF 2.0 document (.gltf JSON or .glb) from `bytes`, exactly as
// load_gltf loads a file with those bytes: `name` stands for the file in
// messages ("<name>: <pointer>: <problem>") and its extension ".glb" asks
// for a GLB; external buffer uris are resolved against the directory `dir`
// ("" for the working directory). At most 4 GiB. Throws lw::Error.
Scene load_gltf_bytes(std::span<const uint8_t> bytes, const std::string& name, const std::string& dir, int threads = 0);

}  // namespace lw

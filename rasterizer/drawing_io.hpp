// Reading our own JSON and SVG drawings back (read_drawing.cpp), for
// parse_drawing() and the geometric diff.
#pragma once

#include <linework/linework.hpp>

#include <string>

namespace lw {

// The JSON of conv. 6. Throws lw::Error naming `name`.
Drawing parse_json_drawing(const std::string& text, const std::string& name);
// An SVG as svg_document() writes it. Throws lw::Error naming `name`.
Drawing parse_svg_drawing(const std::string& text, const std::string& name);

}  // namespace lw

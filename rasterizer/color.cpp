// Colour parsing for --stroke, --hidden-color, --background and friends.
#include <linework/linework.hpp>

#include <array>
#include <cctype>
#include <optional>
#include <string>

namespace lw {
namespace {

struct NamedColor {
    std::string_view name;
    Color color;
};

// The 16 basic CSS colours plus the aliases grey, cyan, magenta and orange.
constexpr std::array<NamedColor, 20> kNames{{
    {"black", {0x00, 0x00, 0x00, 255}},   {"white", {0xff, 0xff, 0xff, 255}},
    {"gray", {0x80, 0x80, 0x80, 255}},    {"grey", {0x80, 0x80, 0x80, 255}},
    {"silver", {0xc0, 0xc0, 0xc0, 255}},  {"red", {0xff, 0x00, 0x00, 255}},
    {"maroon", {0x80, 0x00, 0x00, 255}},  {"yellow", {0xff, 0xff, 0x00, 255}},
    {"olive", {0x80, 0x80, 0x00, 255}},   {"lime", {0x00, 0xff, 0x00, 255}},
    {"green", {0x00, 0x80, 0x00, 255}},   {"aqua", {0x00, 0xff, 0xff, 255}},
    {"cyan", {0x00, 0xff, 0xff, 255}},    {"teal", {0x00, 0x80, 0x80, 255}},
    {"blue", {0x00, 0x00, 0xff, 255}},    {"navy", {0x00, 0x00, 0x80, 255}},
    {"fuchsia", {0xff, 0x00, 0xff, 255}}, {"magenta", {0xff, 0x00, 0xff, 255}},
    {"purple", {0x80, 0x00, 0x80, 255}},  {"orange", {0xff, 0xa5, 0x00, 255}},
}};

// ASCII lower case, independent of the locale.
std::string ascii_lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

// Value of one hex digit, or -1.
int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

// "#rgb", "#rrggbb" or "#rrggbbaa" (already lower case), else nothing.
std::optional<Color> parse_hex(std::string_view s) {
    if (s.empty() || s[0] != '#') return std::nullopt;
    std::string_view h = s.substr(1);
    if (h.size() != 3 && h.size() != 6 && h.size() != 8) return std::nullopt;
    for (char c : h)
        if (hex_digit(c) < 0) return std::nullopt;
    // One channel: a doubled digit for the short form, else two digits.
    auto channel = [&](size_t i) -> uint8_t {
        if (h.size() == 3) return static_cast<uint8_t>(hex_digit(h[i]) * 17);
        return static_cast<uint8_t>(hex_digit(h[2 * i]) * 16 + hex_digit(h[2 * i + 1]));
    };
    Color c{channel(0), channel(1), channel(2), 255};
    if (h.size() == 8) c.a = channel(3);
    return c;
}

}  // namespace

Color parse_color(std::string_view text) {
    const std::string s = ascii_lower(text);
    // "none": fully transparent.
    if (s == "none") return Color{0, 0, 0, 0};
    // Hex forms.
    if (auto c = parse_hex(s)) return *c;
    // Names.
    for (const NamedColor& n : kNames)
        if (n.name == s) return n.color;
    throw Error("invalid colour '" + std::string(text) +
                "' (expected none, #rgb, #rrggbb, #rrggbbaa or a CSS colour name such as black)");
}

}  // namespace lw

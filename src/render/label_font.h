#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace fdp::render::font {

// A 5x7 pixel font (after the HD44780 character ROM) for marker labels such as "8.3": digits, '.', '-', '_',
// space, A-Z and a-z. Plain data, no GL: the marker pass uploads the atlas.
constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kAdvance = 6;  // glyph plus one column of spacing
// Atlas cells carry a one-texel empty border so that the shader can find a glyph's outline inside its own cell.
constexpr int kCellWidth = kGlyphWidth + 2;
constexpr int kCellHeight = kGlyphHeight + 2;

// The glyph's index in the atlas, or -1 for a character the font lacks (drawn as a blank).
int glyphIndex(char c);
int glyphCount();

// One row of cells, R8 (0 or 255), rows from the top.
struct Atlas {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;
};
Atlas buildAtlas();

// Width in font pixels of `text` (no trailing spacing), 0 for an empty string.
int textWidth(std::string_view text);

}  // namespace fdp::render::font

#include "io/png_module/freetype_text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <climits>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace hexray::freetype {
namespace {

/// One glyph's coverage bitmap, placed relative to the text's origin on
/// the baseline (y grows downwards, as in the image).
struct PlacedGlyph {
    int left = 0, top = 0, width = 0, rows = 0;
    std::vector<std::uint8_t> coverage;
};

struct InkBox {
    int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;
    bool empty() const { return x0 > x1; }
};

/// The library and its faces, opened once per font file and kept (a
/// process letters a few labels with one or two fonts).
class Faces {
public:
    FT_Face face(const std::string& font) {
        if (!library_ && FT_Init_FreeType(&library_) != 0) return nullptr;
        auto it = faces_.find(font);
        if (it != faces_.end()) return it->second;
        FT_Face face = nullptr;
        if (FT_New_Face(library_, font.c_str(), 0, &face) != 0) face = nullptr;
        return faces_[font] = face;
    }
    std::mutex& mutex() { return mutex_; }

private:
    std::mutex mutex_;
    FT_Library library_ = nullptr;
    std::map<std::string, FT_Face> faces_;
};

Faces& faces() {
    static Faces instance;
    return instance;
}

// UTF-8 to code points; a malformed byte stands for itself.
std::vector<char32_t> code_points(const std::string& text) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < text.size();) {
        const auto lead = static_cast<unsigned char>(text[i]);
        const int extra = lead >= 0xF0 ? 3 : lead >= 0xE0 ? 2 : lead >= 0xC0 ? 1 : 0;
        char32_t c = extra ? lead & (0x3F >> extra) : lead;
        std::size_t j = 1;
        for (; j <= static_cast<std::size_t>(extra) && i + j < text.size(); ++j)
            c = (c << 6) | (static_cast<unsigned char>(text[i + j]) & 0x3F);
        out.push_back(c);
        i += j;
    }
    return out;
}

std::vector<PlacedGlyph> lay_out(FT_Face face, const std::string& text, InkBox& ink) {
    std::vector<PlacedGlyph> glyphs;
    int pen = 0;
    for (const char32_t c : code_points(text)) {
        if (FT_Load_Char(face, c, FT_LOAD_RENDER) != 0) continue;
        const FT_GlyphSlot slot = face->glyph;
        PlacedGlyph g;
        g.left = pen + slot->bitmap_left;
        g.top = -slot->bitmap_top;
        g.width = static_cast<int>(slot->bitmap.width);
        g.rows = static_cast<int>(slot->bitmap.rows);
        for (int r = 0; r < g.rows; ++r) {
            const unsigned char* row = slot->bitmap.buffer + r * slot->bitmap.pitch;
            g.coverage.insert(g.coverage.end(), row, row + g.width);
        }
        if (g.width > 0 && g.rows > 0) {
            ink.x0 = std::min(ink.x0, g.left);
            ink.x1 = std::max(ink.x1, g.left + g.width);
            ink.y0 = std::min(ink.y0, g.top);
            ink.y1 = std::max(ink.y1, g.top + g.rows);
        }
        pen += static_cast<int>(slot->advance.x >> 6);
        glyphs.push_back(std::move(g));
    }
    return glyphs;
}

// Where the origin goes so the ink box sits as asked about (x, y).
void align(const InkBox& ink, const TextStyle& style, int& x, int& y) {
    if (style.align_x == TextAlignX::right) x -= ink.x1;
    if (style.align_x == TextAlignX::center) x -= (ink.x0 + ink.x1) / 2;
    if (style.align_y == TextAlignY::top) y -= ink.y0;
    if (style.align_y == TextAlignY::bottom) y -= ink.y1;
    if (style.align_y == TextAlignY::center) y -= (ink.y0 + ink.y1) / 2;
}

void composite(Image& image, const PlacedGlyph& g, int x, int y, const TextStyle& style) {
    const glm::vec4 ink(style.color[0], style.color[1], style.color[2], style.color[3]);
    for (int r = 0; r < g.rows; ++r) {
        const int py = y + g.top + r;
        if (py < 0 || py >= image.height()) continue;
        for (int c = 0; c < g.width; ++c) {
            const int px = x + g.left + c;
            if (px < 0 || px >= image.width()) continue;
            const float a = g.coverage[static_cast<std::size_t>(r) * g.width + c] / 255.0f * ink.w;
            glm::vec4& p = image.at(px, py);
            p = glm::vec4(glm::vec3(ink) * a, a) + p * (1.0f - a);
        }
    }
}

// A dark halo: every glyph's coverage spread over a square of the radius,
// drawn first in black.
void draw_shadow(Image& image, const std::vector<PlacedGlyph>& glyphs, int x, int y, const TextStyle& style) {
    TextStyle dark = style;
    dark.color[0] = dark.color[1] = dark.color[2] = 0.0f;
    for (int dy = -style.shadow; dy <= style.shadow; ++dy)
        for (int dx = -style.shadow; dx <= style.shadow; ++dx)
            if (dx || dy)
                for (const PlacedGlyph& g : glyphs) composite(image, g, x + dx, y + dy, dark);
}

}  // namespace

bool draw_text(Image& image, int x, int y, const std::string& text, const TextStyle& style) {
    std::lock_guard<std::mutex> lock(faces().mutex());
    FT_Face face = faces().face(style.font);
    if (!face || FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::max(1, style.size))) != 0) return false;
    InkBox ink;
    const std::vector<PlacedGlyph> glyphs = lay_out(face, text, ink);
    if (ink.empty()) return true;
    align(ink, style, x, y);
    if (style.shadow > 0) draw_shadow(image, glyphs, x, y, style);
    for (const PlacedGlyph& g : glyphs) composite(image, g, x, y, style);
    return true;
}

}  // namespace hexray::freetype

// The sheet as PDF through cairo: the same layers as sheet_svg, vector
// lines in a user space of millimetres (linework/sheet.hpp).
//
// cairo is opened (dlopen) when a PDF is made, not linked: with the 16
// libraries it needs, loading it at start cost every run of linework about
// 3 ms, a PDF or not. Its header still gives every type and signature.
#include <cairo-pdf.h>
#include <cairo.h>
#include <dlfcn.h>

#include <memory>
#include <string>

#include "linework/sheet.hpp"

namespace lw {
namespace {

constexpr double kPtPerMm = 72.0 / 25.4;

// The cairo functions used here, one pointer each, named as cairo names
// them without the prefix.
#define LW_CAIRO_FUNCTIONS(X)                                                                                 \
    X(pdf_surface_create_for_stream) X(pdf_surface_set_metadata) X(surface_destroy) X(surface_finish)       \
    X(surface_status) X(create) X(destroy) X(status) X(status_to_string) X(scale) X(set_source_rgba)       \
    X(rectangle) X(fill) X(set_line_cap) X(set_line_join) X(select_font_face) X(set_line_width) X(set_dash) \
    X(move_to) X(line_to) X(stroke) X(set_font_size) X(text_extents) X(show_text) X(new_path) X(show_page)
struct Cairo {
#define LW_CAIRO_POINTER(f) decltype(&::cairo_##f) f = nullptr;
    LW_CAIRO_FUNCTIONS(LW_CAIRO_POINTER)
#undef LW_CAIRO_POINTER
};

// libcairo.so.2 and its functions (the library stays loaded: cairo keeps
// caches that must not be unmapped). Throws lw::Error naming what is missing.
Cairo open_cairo() {
    void* lib = dlopen("libcairo.so.2", RTLD_NOW | RTLD_LOCAL);
    if (!lib) throw Error(std::string("pdf: cannot load cairo (Debian package libcairo2): ") + dlerror());
    Cairo c;
#define LW_CAIRO_LOOKUP(f)                                                                                     \
    if (!(c.f = reinterpret_cast<decltype(c.f)>(dlsym(lib, "cairo_" #f))))                                      \
        throw Error("pdf: libcairo.so.2 has no cairo_" #f " (cairo 1.16 or later is needed)");
    LW_CAIRO_FUNCTIONS(LW_CAIRO_LOOKUP)
#undef LW_CAIRO_LOOKUP
    return c;
}

// cairo's stream callback: append to a std::string.
cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

void set_ink(const Cairo& cz, cairo_t* cr, Color c) { cz.set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0); }

void draw_stroke(const Cairo& cz, cairo_t* cr, const SheetStroke& s) {
    cz.set_line_width(cr, s.width_mm);
    cz.set_dash(cr, s.dash_mm.empty() ? nullptr : s.dash_mm.data(), int(s.dash_mm.size()), 0.0);
    for (const std::vector<dvec2>& l : s.lines) {
        cz.move_to(cr, l[0].x, l[0].y);
        for (size_t i = 1; i < l.size(); ++i) cz.line_to(cr, l[i].x, l[i].y);
        cz.stroke(cr);  // each polyline on its own, its dashes from its start (as in SVG)
    }
}

void draw_text(const Cairo& cz, cairo_t* cr, const SheetText& t) {
    cz.set_font_size(cr, t.height_mm);
    double x = t.at.x;
    if (t.centred) {
        cairo_text_extents_t ext;
        cz.text_extents(cr, t.text.c_str(), &ext);
        x -= 0.5 * ext.x_advance;
    }
    cz.move_to(cr, x, t.at.y);
    cz.show_text(cr, t.text.c_str());
    cz.new_path(cr);
}

}  // namespace

std::string sheet_pdf(const Sheet& sh) {
    const Cairo cz = open_cairo();
    std::string bytes;
    using Surface = std::unique_ptr<cairo_surface_t, decltype(cz.surface_destroy)>;
    using Context = std::unique_ptr<cairo_t, decltype(cz.destroy)>;
    Surface surface(cz.pdf_surface_create_for_stream(append, &bytes, sh.width_mm * kPtPerMm, sh.height_mm * kPtPerMm),
                    cz.surface_destroy);
    // A fixed date and creator: the same sheet gives the same bytes.
    cz.pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
    cz.pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, "2000-01-01T00:00:00Z");
    cz.pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, (std::string("linework ") + kVersion).c_str());
    {
        Context cr(cz.create(surface.get()), cz.destroy);
        cz.scale(cr.get(), kPtPerMm, kPtPerMm);  // user space: mm
        // Paper, then every layer in order.
        set_ink(cz, cr.get(), sh.paper);
        cz.rectangle(cr.get(), 0, 0, sh.width_mm, sh.height_mm);
        cz.fill(cr.get());
        set_ink(cz, cr.get(), sh.ink);
        cz.set_line_cap(cr.get(), CAIRO_LINE_CAP_ROUND);
        cz.set_line_join(cr.get(), CAIRO_LINE_JOIN_ROUND);
        cz.select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        for (const SheetLayer& l : sh.layers) {
            for (const SheetStroke& s : l.strokes) draw_stroke(cz, cr.get(), s);
            for (const SheetText& t : l.texts) draw_text(cz, cr.get(), t);
        }
        cz.show_page(cr.get());
        if (cz.status(cr.get()) != CAIRO_STATUS_SUCCESS)
            throw Error(std::string("pdf: ") + cz.status_to_string(cz.status(cr.get())));
    }
    cz.surface_finish(surface.get());
    if (cz.surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
        throw Error(std::string("pdf: ") + cz.status_to_string(cz.surface_status(surface.get())));
    return bytes;
}

}  // namespace lw

// A golden test of a drawing: render cube.gltf, check a few facts, then
// compare with golden/cube.json by geometry and golden/cube.png by pixels.
// UPDATE_GOLDEN=1 rewrites the golden files (look at them before committing).
#include <linework/linework.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

const std::string kDir = DATA_DIR;

lw::Drawing render_cube() {
    const lw::Scene scene = lw::load_gltf(kDir + "/cube.gltf");
    lw::ViewRequest view;
    view.width = 400;
    view.height = 300;
    return lw::render(scene, lw::choose_camera(scene, view), lw::RenderOptions{});
}

TEST(Cube, MatchesGolden) {
    const lw::Drawing d = render_cube();
    const std::vector<uint8_t> png = lw::png_image(d, lw::Style{});
    if (std::getenv("UPDATE_GOLDEN")) {
        lw::write_file_atomic(kDir + "/golden/cube.json", lw::json_document(d));
        lw::write_file_atomic(kDir + "/golden/cube.png", std::string(png.begin(), png.end()));
        GTEST_SKIP() << "golden files rewritten";
    }
    // Facts about the drawing: a cube seen from a corner shows 9 edges.
    ASSERT_EQ(d.lines.size(), 9u);
    for (const lw::Polyline& p : d.lines) EXPECT_TRUE(p.visible);

    // The same lines as the golden drawing, within half a pixel.
    const lw::LineDiff lines = lw::diff_drawings(lw::read_drawing(kDir + "/golden/cube.json"), d);
    EXPECT_TRUE(lines.equal()) << lines.missing << " missing, " << lines.extra << " extra, "
                               << lines.moved << " moved, " << lines.partial << " partial lines";

    // The same picture as the golden PNG, antialiasing differences aside.
    const lw::ImageDiff pixels = lw::diff_images(lw::read_png(kDir + "/golden/cube.png"), lw::decode_png(png));
    EXPECT_TRUE(pixels.equal()) << pixels.different << " pixels differ, in x " << pixels.x0 << ".."
                                << pixels.x1 << ", y " << pixels.y0 << ".." << pixels.y1;
}

}  // namespace

// The 2D view's zoom and pan: where the image goes, and that the wheel keeps the image point under
// the cursor while the clamp keeps part of the image on screen.
#include "landsite/render/ImageView.h"

#include <gtest/gtest.h>

namespace landsite {
namespace {

// A 400 x 300 image fitted at (100, 50): its centre is (300, 200).
const ImageRect kFitted{100.0f, 50.0f, 400.0f, 300.0f};

// Where image point (u, v) (fractions of the image's width and height) is shown, window pixels.
struct Shown {
    float x, y;
};
Shown shownAt(const ImageView& view, float u, float v) {
    const ImageRect r = viewedImageRect(kFitted, view);
    return {r.x + u * r.width, r.y + v * r.height};
}

TEST(ImageView, TheDefaultShowsTheImageAsFitted) {
    const ImageRect r = viewedImageRect(kFitted, ImageView{});
    EXPECT_FLOAT_EQ(r.x, 100.0f);
    EXPECT_FLOAT_EQ(r.y, 50.0f);
    EXPECT_FLOAT_EQ(r.width, 400.0f);
    EXPECT_FLOAT_EQ(r.height, 300.0f);
}

TEST(ImageView, ZoomScalesAboutTheFittedCentreAndPanMovesByFittedSizes) {
    const ImageRect r = viewedImageRect(kFitted, ImageView{2.0f, 0.25f, -0.5f});
    EXPECT_FLOAT_EQ(r.width, 800.0f);
    EXPECT_FLOAT_EQ(r.height, 600.0f);
    // Centre (300, 200) moved by (0.25 * 400, -0.5 * 300) = (100, -150).
    EXPECT_FLOAT_EQ(r.x + 0.5f * r.width, 400.0f);
    EXPECT_FLOAT_EQ(r.y + 0.5f * r.height, 50.0f);
}

TEST(ImageView, ZoomingInKeepsTheImagePointUnderTheCursor) {
    ImageView view;
    // The cursor over image point (0.1, 0.8), near the bottom-left corner: window (140, 290).
    const Shown cursor = shownAt(view, 0.1f, 0.8f);
    for (int notch = 0; notch < 6; ++notch) {
        view = zoomImageAbout(view, kFitted, 1.5f, cursor.x, cursor.y);
        const Shown now = shownAt(view, 0.1f, 0.8f);
        EXPECT_NEAR(now.x, cursor.x, 1e-3) << "notch " << notch;
        EXPECT_NEAR(now.y, cursor.y, 1e-3) << "notch " << notch;
    }
    EXPECT_NEAR(view.zoom, 1.5f * 1.5f * 1.5f * 1.5f * 1.5f * 1.5f, 1e-4);
    // Another image point moved away from the cursor by the zoom's factor.
    const Shown other = shownAt(view, 0.2f, 0.8f);
    EXPECT_NEAR(other.x - cursor.x, 0.1f * 400.0f * view.zoom, 1e-2);
}

TEST(ImageView, ZoomIsClampedAndTheCursorPointStaysAtTheLimit) {
    ImageView view;
    const Shown cursor = shownAt(view, 0.7f, 0.3f);
    view = zoomImageAbout(view, kFitted, 1000.0f, cursor.x, cursor.y);
    EXPECT_FLOAT_EQ(view.zoom, kMaxImageZoom);
    const Shown now = shownAt(view, 0.7f, 0.3f);
    EXPECT_NEAR(now.x, cursor.x, 1e-2);
    EXPECT_NEAR(now.y, cursor.y, 1e-2);
    view = zoomImageAbout(view, kFitted, 1e-6f, cursor.x, cursor.y);
    EXPECT_FLOAT_EQ(view.zoom, kMinImageZoom);
    // Back at zoom 1 the image is where it was fitted.
    EXPECT_NEAR(view.pan_x, 0.0f, 1e-5);
    EXPECT_NEAR(view.pan_y, 0.0f, 1e-5);
}

TEST(ImageView, PanMovesTheImageWithTheCursor) {
    const ImageView zoomed{4.0f, 0.0f, 0.0f};
    const ImageView panned = panImage(zoomed, kFitted, -120.0f, 45.0f);
    const Shown before = shownAt(zoomed, 0.5f, 0.5f), after = shownAt(panned, 0.5f, 0.5f);
    EXPECT_NEAR(after.x - before.x, -120.0f, 1e-3);
    EXPECT_NEAR(after.y - before.y, 45.0f, 1e-3);
    EXPECT_FLOAT_EQ(panned.zoom, 4.0f);
}

TEST(ImageView, PanningFarKeepsTheImageOverTheViewportCentre) {
    const ImageView zoomed{4.0f, 0.0f, 0.0f};
    const ImageView far = panImage(zoomed, kFitted, 1e6f, -1e6f);
    EXPECT_FLOAT_EQ(far.pan_x, 2.0f);  // half the zoom: the image's left edge at the centre
    EXPECT_FLOAT_EQ(far.pan_y, -2.0f);
    const ImageRect r = viewedImageRect(kFitted, far);
    EXPECT_NEAR(r.x, 300.0f, 1e-3);                // the left edge on the fitted centre
    EXPECT_NEAR(r.y + r.height, 200.0f, 1e-3);     // the bottom edge on it
    // At zoom 1 the image may go half its size off centre, no farther.
    const ImageView fitted_far = panImage(ImageView{}, kFitted, -1e6f, 0.0f);
    EXPECT_FLOAT_EQ(fitted_far.pan_x, -0.5f);
}

TEST(ImageView, ClampingAZoomOutPullsTheImageBackOverTheCentre) {
    // Panned as far right and down as zoom 8 allows, then zoomed out to 1 about the fitted
    // bottom-right corner: kept about the cursor, the image would end up 0.94 of its size right
    // of centre, off the centre; the clamp stops it at half its size.
    ImageView view{8.0f, 4.0f, 4.0f};
    view = zoomImageAbout(view, kFitted, 0.125f, 500.0f, 350.0f);
    EXPECT_FLOAT_EQ(view.zoom, 1.0f);
    EXPECT_FLOAT_EQ(view.pan_x, 0.5f);
    EXPECT_FLOAT_EQ(view.pan_y, 0.5f);
    const ImageRect r = viewedImageRect(kFitted, view);
    EXPECT_NEAR(r.x, 300.0f, 1e-3);  // its left edge on the centre: still on screen
    EXPECT_NEAR(r.y, 200.0f, 1e-3);
}

TEST(ImageView, AnEmptyFittedRectChangesNothing) {
    const ImageView view{2.0f, 0.1f, 0.2f};
    const ImageView zoomed = zoomImageAbout(view, ImageRect{}, 2.0f, 10.0f, 10.0f);
    const ImageView panned = panImage(view, ImageRect{}, 5.0f, 5.0f);
    EXPECT_FLOAT_EQ(zoomed.zoom, 2.0f);
    EXPECT_FLOAT_EQ(panned.pan_x, 0.1f);
}

}  // namespace
}  // namespace landsite

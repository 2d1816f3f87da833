// The transfer-function editor's point edits and canvas, its histogram, and
// the edits as document commands (a point drag is one undo step).
#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "io/scene_file.h"
#include "ui/transfer_editing.h"
#include "ui/volume_histogram.h"

namespace dovetail {
namespace {

TransferFunction threePoints() {
    TransferFunction function;
    function.points = {{0, {0, 0, 0, 0}}, {100, {1, 0.5, 0, 0.2}}, {200, {1, 1, 1, 0.8}}};
    return function;
}

TEST(TransferEditing, AnAddedPointLeavesTheCurveAsItWas) {
    TransferFunction before = threePoints();
    auto after = withPointAdded(before, 150);
    ASSERT_TRUE(after);
    ASSERT_EQ(after->points.size(), 4u);
    EXPECT_EQ(after->points[2].scalar, 150);
    for (double s = -50; s <= 250; s += 7.25)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(after->evaluate(s)[c], before.evaluate(s)[c], 1e-12) << s;
    EXPECT_FALSE(withPointAdded(before, 100)) << "on an existing point";
    // Beyond the ends the function is clamped: the new end point takes the end's value.
    auto beyond = withPointAdded(before, 300);
    ASSERT_TRUE(beyond);
    EXPECT_EQ(beyond->points.back().rgba, before.points.back().rgba);
}

TEST(TransferEditing, RemovingKeepsAtLeastOnePoint) {
    auto removed = withPointRemoved(threePoints(), 1);
    ASSERT_TRUE(removed);
    EXPECT_EQ(removed->points.size(), 2u);
    EXPECT_EQ(removed->points[1].scalar, 200);
    TransferFunction one;
    one.points = {{0, {1, 1, 1, 1}}};
    EXPECT_FALSE(withPointRemoved(one, 0));
    EXPECT_FALSE(withPointRemoved(threePoints(), 3));
}

TEST(TransferEditing, AMovedPointStaysBetweenItsNeighbours) {
    TransferFunction moved = withPointMoved(threePoints(), 1, 500, 1.7, 0.5);
    EXPECT_EQ(moved.points[1].scalar, 199.5);
    EXPECT_EQ(moved.points[1].rgba.a, 1.0);
    moved = withPointMoved(threePoints(), 1, -20, -0.3, 0.5);
    EXPECT_EQ(moved.points[1].scalar, 0.5);
    EXPECT_EQ(moved.points[1].rgba.a, 0.0);
    moved = withPointMoved(threePoints(), 0, -40, 0.1, 0.5);  // the end points move freely outwards
    EXPECT_EQ(moved.points[0].scalar, -40);
    TransferFunction coloured = withPointColor(threePoints(), 2, {0.25, 2.0, -1.0});
    EXPECT_EQ(coloured.points[2].rgba, glm::dvec4(0.25, 1.0, 0.0, 0.8));
}

TEST(TransferEditing, CanvasMapsBothWaysOnASquareRootOpacityScale) {
    TransferCanvas canvas;
    canvas.origin = {10, 20};
    canvas.size = {200, 100};
    canvas.scalarLow = -1000;
    canvas.scalarHigh = 3000;
    // Opacity 0.25 sits halfway up (sqrt), scalar 1000 halfway across.
    EXPECT_EQ(canvas.toPixel(1000, 0.25), glm::dvec2(110, 70));
    EXPECT_EQ(canvas.toPixel(-1000, 0), glm::dvec2(10, 120));
    EXPECT_EQ(canvas.toPixel(3000, 1), glm::dvec2(210, 20));
    glm::dvec2 back = canvas.fromPixel({110, 70});
    EXPECT_DOUBLE_EQ(back.x, 1000);
    EXPECT_DOUBLE_EQ(back.y, 0.25);
    EXPECT_EQ(canvas.fromPixel({110, -50}).y, 1.0);  // above the canvas: clamped
    TransferFunction function = threePoints();
    TransferCanvas fitted = canvasFor(function, 50, 120);  // widened to the points
    EXPECT_EQ(fitted.scalarLow, 0);
    EXPECT_EQ(fitted.scalarHigh, 200);
    fitted.size = {200, 100};
    glm::dvec2 second = fitted.toPixel(100, 0.2);
    EXPECT_EQ(pointNear(function, fitted, second + glm::dvec2(3, 4), 6.0), std::optional<size_t>(1));
    EXPECT_EQ(pointNear(function, fitted, second + glm::dvec2(6, 4), 6.0), std::nullopt);
}

TEST(VolumeHistogram, CountsEachVoxelOnceInItsBin) {
    Volume volume;
    volume.dims = {5, 1, 1};
    volume.voxels.allocate(ScalarType::Int16, 5);
    const int16_t values[5] = {-1000, -1000, 0, 999, 1000};
    for (int i = 0; i < 5; ++i) volume.voxels.set<int16_t>(i, values[i]);
    VolumeHistogram histogram = computeHistogram(volume, 4);  // bins of 500 over [-1000, 1000]
    EXPECT_EQ(histogram.low, -1000);
    EXPECT_EQ(histogram.high, 1000);
    EXPECT_EQ(histogram.counts, (std::vector<uint64_t>{2, 0, 1, 2}));  // the largest value in the last, closed bin
    EXPECT_EQ(histogram.largest(), 2u);
    EXPECT_EQ(histogram.binLow(2), 0.0);
    Volume flat = volume;
    for (int i = 0; i < 5; ++i) flat.voxels.set<int16_t>(i, 7);
    EXPECT_EQ(computeHistogram(flat, 4).counts, (std::vector<uint64_t>{5, 0, 0, 0}));
}

TEST(TransferEditing, APointDragIsOneUndoStepAndUndoRestoresTheFunction) {
    Document document(parseSceneText(R"({
      "volumes": [{"name": "ct", "procedural": {"kind": "box", "dims": [4, 4, 4]},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.5, 1, 0.5, 0, 0.2], [1, 1, 1, 1, 0.8]]}}],
      "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}})", "scene.json", "."));
    const ObjectId ct = document.scene().volumes[0].id;
    const TransferFunction original = document.scene().volumes[0].transfer;
    document.beginGesture();
    for (double opacity : {0.3, 0.4, 0.5})
        document.execute(std::make_unique<SetVolumeTransferFunction>(
            ct, withPointMoved(document.scene().volumes[0].transfer, 1, 0.6, opacity, 1e-6)));
    document.endGesture();
    EXPECT_EQ(document.undoCount(), 1u);
    EXPECT_EQ(document.scene().volumes[0].transfer.points[1].rgba.a, 0.5);
    EXPECT_EQ(document.scene().volumes[0].transfer.points[1].scalar, 0.6);
    auto added = withPointAdded(document.scene().volumes[0].transfer, 0.8);
    ASSERT_TRUE(added);
    document.execute(std::make_unique<SetVolumeTransferFunction>(ct, *added));
    EXPECT_EQ(document.scene().volumes[0].transfer.points.size(), 4u);
    EXPECT_EQ(document.undoCount(), 2u);
    document.undo();
    document.undo();
    EXPECT_EQ(document.scene().volumes[0].transfer, original);
}

}  // namespace
}  // namespace dovetail

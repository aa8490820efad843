// Attachment-side guesses from proportions (the paper's blocky / flat / thin rule).
#include "kbuild/attachment.h"

#include <gtest/gtest.h>

#include <limits>

namespace kbuild {
namespace {

using kb::Side;

TEST(Attachment, BlockyBoxRestsOnItsBottom) {
  EXPECT_EQ(guessAttachment({0.5, 0.5, 0.5}, false), Side::Bottom);
  EXPECT_EQ(guessAttachment({0.45, 0.5, 0.9}, false), Side::Bottom);    // a chair
  EXPECT_EQ(guessAttachment({0.8, 0.3, 1.8}, false), Side::Bottom);     // a bookcase
  EXPECT_EQ(guessAttachment({1.66, 0.33, 1.86}, false), Side::Bottom);  // a shallow one
}

TEST(Attachment, PictureAndFlatTelevisionHangOnTheirBack) {
  EXPECT_EQ(guessAttachment({0.6, 0.03, 0.4}, false), Side::Back);
  EXPECT_EQ(guessAttachment({1.2, 0.08, 0.7}, false), Side::Back);
  EXPECT_EQ(guessAttachment({1.2, 0.25, 0.75}, false), Side::Bottom);  // a TV on its stand
}

TEST(Attachment, RugLiesOnItsBottom) {
  EXPECT_EQ(guessAttachment({2.0, 1.5, 0.01}, false), Side::Bottom);
}

TEST(Attachment, ThinSidePanelStandsOnItsLeftSide) {
  EXPECT_EQ(guessAttachment({0.02, 0.6, 0.8}, false), Side::Left);
}

TEST(Attachment, WallPieceIsAttachedOnItsBackWhateverItsShape) {
  EXPECT_EQ(guessAttachment({0.6, 0.35, 0.7}, true), Side::Back);  // a wall cabinet
  EXPECT_EQ(guessAttachment({2.0, 1.5, 0.01}, true), Side::Back);
}

TEST(Attachment, StickWithTwoThinAxesCountsAsBlocky) {
  EXPECT_EQ(guessAttachment({0.03, 0.03, 1.8}, false), Side::Bottom);  // a floor lamp pole
  EXPECT_EQ(guessAttachment({1.8, 0.03, 0.03}, false), Side::Bottom);
}

TEST(Attachment, DegenerateSizesFallBackToBottom) {
  EXPECT_EQ(guessAttachment({0, 0, 0}, false), Side::Bottom);
  EXPECT_EQ(guessAttachment({-1, 1, 1}, false), Side::Bottom);
  EXPECT_EQ(guessAttachment({std::numeric_limits<double>::quiet_NaN(), 1, 1}, false), Side::Bottom);
  EXPECT_EQ(guessAttachment({0.6, 0.0, 0.4}, false), Side::Back);  // a single-sided picture
}

}  // namespace
}  // namespace kbuild

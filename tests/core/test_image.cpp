// The frame's image holds premultiplied colour and the objects' alpha;
// add_background puts the background behind it.

#include <gtest/gtest.h>

#include "core/image.h"

namespace hexray {
namespace {

// The picture is opaque: the background shows where the objects leave room.
TEST(Image, AddBackgroundMakesThePictureOpaque) {
    Image image(2, 1);
    image.at(0, 0) = glm::vec4(0.25f, 0.0f, 0.0f, 0.25f);  // red at a quarter's opacity, premultiplied
    image.at(1, 0) = glm::vec4(0.0f);                       // nothing
    add_background(image, {0.0, 0.0, 1.0});
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.25f, 0.0f, 0.75f, 1.0f));
    EXPECT_EQ(image.at(1, 0), glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
}

TEST(Image, AnOpaquePixelHidesTheBackground) {
    Image image(1, 1);
    image.at(0, 0) = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f);
    add_background(image, {1.0, 1.0, 1.0});
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
}

}  // namespace
}  // namespace hexray

#include <gtest/gtest.h>

#include "render/seen_emission.h"

using namespace lantern;

// The edge pixels' extra paths stay within kEdgeShare of the image's pixels:
// all the asked-for paths when edges are few, fewer (never under 2) when
// they cover much of the image, one path when there are none.
TEST(EdgePaths, ExtraPathsStayWithinAShareOfTheImage) {
  auto edges = [](size_t of_1000) {
    std::vector<uint8_t> e(1000, 0);
    for (size_t i = 0; i < of_1000; ++i) e[i] = 1;
    return e;
  };
  EXPECT_EQ(paths_per_edge_pixel(edges(0), 8), 1);
  EXPECT_EQ(paths_per_edge_pixel(edges(10), 8), 8);   // 1%: 8 fits (7 extra x 1% < 35%)
  EXPECT_EQ(paths_per_edge_pixel(edges(100), 8), 4);  // 10%: 1 + 3.5
  EXPECT_EQ(paths_per_edge_pixel(edges(300), 8), 2);  // 30%: 1 + 1.17, and at least 2
  EXPECT_EQ(paths_per_edge_pixel(edges(1000), 8), 2);
  EXPECT_EQ(paths_per_edge_pixel(edges(10), 1), 1);
  for (size_t n : {10, 50, 100, 200, 350}) {  // where 64 does not bind
    int p = paths_per_edge_pixel(edges(n), 64);
    EXPECT_LE(double(p - 1) * double(n), kEdgeShare * 1000 + 1e-9) << n;  // within the share
    EXPECT_GT(double(p) * double(n), kEdgeShare * 1000 - double(n)) << n;  // and not far below it
  }
}

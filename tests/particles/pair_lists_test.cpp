// PairLists (particles/pair_lists.hpp): symmetric lists in fixed-capacity slots that double
// when one fills, up to the largest length their count type holds.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "particles/pair_lists.hpp"

namespace freecool::particles {
namespace {

TEST(PairLists, ListsStaySymmetricAsTheyGrow) {
  PairLists<std::uint8_t> lists(40, 4, "partners");
  for (std::int32_t j = 1; j < 40; ++j) lists.add(0, j);
  EXPECT_EQ(lists.size(0), 39);
  for (std::int32_t j = 1; j < 40; ++j) {
    EXPECT_TRUE(lists.contains(0, j));
    EXPECT_TRUE(lists.contains(j, 0));
    EXPECT_EQ(lists.size(j), 1);
  }
  lists.remove(0, 7);
  EXPECT_FALSE(lists.contains(0, 7));
  EXPECT_FALSE(lists.contains(7, 0));
  EXPECT_EQ(lists.size(0), 38);
}

// A one-byte count holds lists of up to 255 (a wide step in a dense 3D drop has ~160
// partners): the capacity stops at 255 instead of doubling past it, and the 256th is refused.
TEST(PairLists, ALengthUpToTheCountTypesMaximumFits) {
  PairLists<std::uint8_t> lists(300, 4, "partners inside the step");
  for (std::int32_t j = 1; j <= 255; ++j) lists.add(0, j);
  EXPECT_EQ(lists.size(0), 255);
  EXPECT_EQ(lists.capacity(), 255);
  for (std::int32_t j = 1; j <= 255; ++j) ASSERT_TRUE(lists.contains(0, j)) << j;
  try {
    lists.add(0, 256);
    FAIL() << "a 256th partner was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("more than 255 partners inside the step"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace freecool::particles

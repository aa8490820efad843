#include "generate/edit_distance.h"

#include <gtest/gtest.h>

using generate::editDistance;

TEST(EditDistance, CountsSubstitutionsInsertionsAndDeletions) {
  EXPECT_EQ(editDistance("table", "table", 2), 0);
  EXPECT_EQ(editDistance("table", "cable", 2), 1);
  EXPECT_EQ(editDistance("table", "tables", 2), 1);
  EXPECT_EQ(editDistance("table", "tale", 2), 1);
}

TEST(EditDistance, CountsAnAdjacentTranspositionAsOne) { EXPECT_EQ(editDistance("tabel", "table", 2), 1); }

TEST(EditDistance, StopsAboveTheBound) {
  EXPECT_EQ(editDistance("chair", "refrigerator", 2), 3);
  EXPECT_EQ(editDistance("", "abcd", 1), 2);
}

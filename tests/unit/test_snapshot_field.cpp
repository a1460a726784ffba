// snapshot_field (core/module.hpp): the lookup every module's restore uses, and its one-line
// error for a field that is missing, has other components or another number of rows.
#include <gtest/gtest.h>

#include "core/module.hpp"

using namespace talus;

TEST(SnapshotField, FindsAFieldOfTheRightShape) {
  const SnapshotFields f{{"acc", {3, {1, 2, 3, 4, 5, 6}}}};
  EXPECT_EQ(snapshot_field(f, "fluid column", "acc", 3, 2).at(4), 5.0);
  EXPECT_EQ(snapshot_field(f, "contact state", "acc", 3, kAnyRows).size(), 6u);
}

TEST(SnapshotField, RefusesAMissingOrMisshapenField) {
  const SnapshotFields f{{"acc", {3, {1, 2, 3, 4, 5, 6}}}, {"pair", {2, {1, 2, 3}}}};
  try {
    snapshot_field(f, "fluid column", "drho", 1, 2);
    FAIL() << "a missing field was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "snapshot: fluid column 'drho' missing or malformed");
  }
  EXPECT_THROW(snapshot_field(f, "fluid column", "acc", 2, 3), InputError);  // other components
  EXPECT_THROW(snapshot_field(f, "fluid column", "acc", 3, 3), InputError);  // other rows
  EXPECT_THROW(snapshot_field(f, "contact state", "pair", 2, kAnyRows), InputError);  // not whole rows
}

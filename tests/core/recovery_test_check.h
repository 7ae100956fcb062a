// Whether two recovery runs gave the same result, field by field, for the
// tests that promise it (one call against two, repeated runs, thread counts).
#pragma once

#include <gtest/gtest.h>

#include "lastresort/boundary_recovery.h"

namespace recovery_check {

inline void expect_same_recovery(const lastresort::RecoveryResult& a,
                                 const lastresort::RecoveryResult& b) {
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.materials, b.materials);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.cavities, b.cavities);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_EQ(a.missing_faces_before, b.missing_faces_before);
  EXPECT_EQ(a.missing_faces_after, b.missing_faces_after);
  EXPECT_EQ(a.reversed_faces, b.reversed_faces);
  ASSERT_EQ(a.unrecovered.size(), b.unrecovered.size());
  for (std::size_t i = 0; i < a.unrecovered.size(); ++i) {
    EXPECT_EQ(a.unrecovered[i].face, b.unrecovered[i].face);
    EXPECT_EQ(a.unrecovered[i].reason, b.unrecovered[i].reason);
    EXPECT_EQ(a.unrecovered[i].intersecting_faces, b.unrecovered[i].intersecting_faces);
  }
  EXPECT_EQ(a.quality_before.min, b.quality_before.min);
  EXPECT_EQ(a.quality_before.count, b.quality_before.count);
}

}  // namespace recovery_check

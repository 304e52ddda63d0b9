#pragma once
// Helpers for the io tests: fixture paths, scratch directories, running the built CLI, and
// comparing two models that should be the same robot.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "support/files_and_cli.hpp"
#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"

namespace trispace::test {

inline std::string casprFixtureDir() { return std::string(TRISPACE_TEST_DIR) + "/fixtures/caspr/allkinds"; }


// Two models that should be the same robot give identical terms at random states and have the
// same bounds (exactly: the YAML writer prints enough digits to round-trip every double).
inline void expectSameTerms(const Model& a, const Model& b, std::mt19937& rng, int states) {
  ASSERT_EQ(a.n, b.n);
  ASSERT_EQ(a.m, b.m);
  ASSERT_EQ(a.p, b.p);
  ASSERT_EQ(a.r, b.r);
  EXPECT_EQ(a.aMin, b.aMin);
  EXPECT_EQ(a.aMax, b.aMax);
  EXPECT_EQ(a.qMin, b.qMin);
  EXPECT_EQ(a.qMax, b.qMax);
  Data da(a), db(b);
  for (int s = 0; s < states; ++s) {
    const VecX q = randomState(rng, a), qd = randomVector(rng, a.n, 1.0);
    updateModel(a, da, q, qd);
    updateModel(b, db, q, qd);
    EXPECT_EQ(da.l, db.l);
    EXPECT_EQ(da.L, db.L);
    EXPECT_EQ(da.x, db.x);
    EXPECT_EQ(da.J, db.J);
    EXPECT_EQ(da.Jdot_qdot, db.Jdot_qdot);
    EXPECT_EQ(da.M, db.M);
    EXPECT_EQ(da.B, db.B);
    EXPECT_EQ(da.C + da.G, db.C + db.G);
  }
}

}  // namespace trispace::test

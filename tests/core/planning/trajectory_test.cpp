// Tests core/planning/trajectory.hpp: evaluation across pieces and for_each_sample, the sequential
// sampler of the planners' checks, against plain eval() calls.
#include "core/planning/trajectory.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace ptnav {
namespace {

Trajectory three_pieces() {
  Trajectory t;
  t.pieces.push_back(constant_acceleration_piece({0, 0}, {1, 0}, {0.5, 0.2}, 0.37));
  t.pieces.push_back(constant_acceleration_piece(t.eval(0.37), t.eval(0.37, 1), {-0.3, 0.1}, 1.0));
  PolyPiece q;
  q.duration = 0.55;
  q.coeffs.col(0) = t.eval(1.37);
  q.coeffs.col(1) = t.eval(1.37, 1);
  q.coeffs.col(3) << 0.2, -0.1;
  q.coeffs.col(5) << 0.05, 0.03;
  t.pieces.push_back(q);
  return t;
}

TEST(Trajectory, ForEachSampleVisitsTheEvalSamplesInOrder) {
  const Trajectory t = three_pieces();
  for (const double dt : {0.01, 0.1, 0.37, 5.0}) {
    std::vector<double> times;
    for_each_sample(t, dt, [&](double time, const PolyPiece& piece, double s) {
      times.push_back(time);
      for (int order = 0; order <= 3; ++order) {
        EXPECT_LT((piece.eval(s, order) - t.eval(time, order)).norm(), 1e-12) << "t " << time << " order " << order;
      }
      return true;
    });
    ASSERT_FALSE(times.empty());
    EXPECT_EQ(times.front(), 0.0);
    EXPECT_EQ(times.back(), t.duration());
    for (std::size_t k = 1; k + 1 < times.size(); ++k) EXPECT_NEAR(times[k], k * dt, 1e-12);
    EXPECT_LE(times.size(), static_cast<std::size_t>(t.duration() / dt) + 2);
  }
  // Stopping early.
  int calls = 0;
  for_each_sample(t, 0.01, [&](double, const PolyPiece&, double) { return ++calls < 5; });
  EXPECT_EQ(calls, 5);
  // Nothing for an empty trajectory.
  for_each_sample(Trajectory{}, 0.01, [&](double, const PolyPiece&, double) { return ++calls > 0; });
  EXPECT_EQ(calls, 5);
}

}  // namespace
}  // namespace ptnav

// Toroidal updates: after any sequence of moves, the wrapped buffer holds exactly the samples of
// the view-centred window, and each move uploads no more than the newly exposed samples.

#include "clipmap/toroidal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace littoral::clipmap {
namespace {

// The "terrain": a value unique to each sample position.
std::int64_t sample(std::int64_t x, std::int64_t y) { return x * 1'000'003 + y * 7 + 11; }

// Applies a move to the buffer; returns the number of samples written.
std::int64_t move(ToroidalBuffer<std::int64_t>& buffer, Int2 from, Int2 to) {
  std::int64_t written = 0;
  for (const SampleRect& rect : exposed_samples(from, to, buffer.n())) {
    for (const TexelRect& texels : wrapped_texels(rect, buffer.n())) {
      for (int j = 0; j < texels.height; ++j) {
        for (int i = 0; i < texels.width; ++i) {
          const std::int64_t sx = texels.sample_x + i, sy = texels.sample_y + j;
          EXPECT_EQ(wrap(sx, buffer.n()), texels.x + i);
          EXPECT_EQ(wrap(sy, buffer.n()), texels.y + j);
          buffer.at(sx, sy) = sample(sx, sy);
          ++written;
        }
      }
    }
  }
  return written;
}

void expect_window(const ToroidalBuffer<std::int64_t>& buffer, Int2 origin) {
  for (std::int64_t y = origin.y; y < origin.y + buffer.n(); ++y) {
    for (std::int64_t x = origin.x; x < origin.x + buffer.n(); ++x) {
      ASSERT_EQ(buffer.at(x, y), sample(x, y)) << "sample " << x << "," << y;
    }
  }
}

std::int64_t newly_exposed(Int2 from, Int2 to, int n) {
  const std::int64_t ox = std::max<std::int64_t>(0, n - std::llabs(to.x - from.x));
  const std::int64_t oy = std::max<std::int64_t>(0, n - std::llabs(to.y - from.y));
  return std::int64_t{n} * n - ox * oy;
}

TEST(ToroidalTest, RandomWalksAndJumpsKeepTheWindowExact) {
  for (int n : {7, 15, 31}) {
    std::mt19937 random(static_cast<unsigned>(n));
    std::uniform_int_distribution<int> step(-5, 5), jump(-3 * n, 3 * n), kind(0, 9);
    ToroidalBuffer<std::int64_t> buffer(n);
    Int2 origin{-40, 17};
    move(buffer, {origin.x + 10 * n, origin.y}, origin);   // first fill: whole window
    expect_window(buffer, origin);
    for (int i = 0; i < 300; ++i) {
      const bool big = kind(random) == 0;
      const Int2 next{origin.x + (big ? jump(random) : step(random)),
                      origin.y + (big ? jump(random) : step(random))};
      const std::int64_t written = move(buffer, origin, next);
      EXPECT_EQ(written, newly_exposed(origin, next, n)) << "move " << i;
      origin = next;
      expect_window(buffer, origin);
    }
  }
}

TEST(ToroidalTest, NoMoveUploadsNothingAndAFullJumpUploadsOneWindow) {
  EXPECT_TRUE(exposed_samples({3, 4}, {3, 4}, 15).empty());
  const auto whole = exposed_samples({0, 0}, {15, -2}, 15);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].area(), 15 * 15);
  const auto texels = wrapped_texels({-3, -3, 15, 15}, 15);
  EXPECT_EQ(texels.size(), 4u);
}

TEST(ToroidalTest, ClipmapLevelsMovingAtTheirOwnRatesStayExact) {
  const int n = 31;
  const ClipmapLayout layout(n, 5);
  std::vector<ToroidalBuffer<std::int64_t>> buffers(5, ToroidalBuffer<std::int64_t>(n));
  std::vector<Int2> origins = layout.origins_around(-12345.6, 777.7);
  for (std::size_t l = 0; l < buffers.size(); ++l) {
    move(buffers[l], {origins[l].x + 4 * n, origins[l].y}, origins[l]);
  }
  std::mt19937 random(5);
  std::normal_distribution<double> drift(0.0, 3.0);
  double x = -12345.6, y = 777.7;
  std::vector<std::int64_t> moves(buffers.size(), 0);
  for (int frame = 0; frame < 400; ++frame) {
    x += 2.5 + drift(random);   // a flight east with wander, in finest cells per frame
    y += drift(random);
    const std::vector<Int2> next = layout.origins_around(x, y);
    for (std::size_t l = 0; l < buffers.size(); ++l) {
      moves[l] += !(next[l] == origins[l]);
      move(buffers[l], origins[l], next[l]);
      expect_window(buffers[l], next[l]);
    }
    origins = next;
  }
  // Coarser levels move less often.
  for (std::size_t l = 1; l < moves.size(); ++l) EXPECT_LE(moves[l], moves[l - 1]);
  EXPECT_GT(moves.front(), moves.back());
}

}  // namespace
}  // namespace littoral::clipmap

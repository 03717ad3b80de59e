// The RAII types without any GL context: an empty object needs none, moves never touch GL, and
// copying does not compile. (Any GL call here would abort: no context exists in this process.)

#include "gl/objects.hpp"

#include <gtest/gtest.h>

#include <type_traits>

namespace littoral::gl {
namespace {

template <typename T>
constexpr bool kMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                           std::is_nothrow_move_constructible_v<T> &&
                           std::is_nothrow_move_assignable_v<T> &&
                           std::is_nothrow_default_constructible_v<T>;

static_assert(kMoveOnly<Buffer>);
static_assert(kMoveOnly<Texture>);
static_assert(kMoveOnly<Framebuffer>);
static_assert(kMoveOnly<Renderbuffer>);
static_assert(kMoveOnly<VertexArray>);
static_assert(kMoveOnly<Query>);
static_assert(kMoveOnly<Shader>);
static_assert(kMoveOnly<Program>);
static_assert(kMoveOnly<Sync>);

template <typename T>
class ObjectsTest : public ::testing::Test {};

using Kinds = ::testing::Types<Buffer, Texture, Framebuffer, Renderbuffer, VertexArray, Query,
                               Shader, Program>;
TYPED_TEST_SUITE(ObjectsTest, Kinds);

TYPED_TEST(ObjectsTest, EmptyObjectsNeedNoContext) {
  TypeParam empty;
  EXPECT_FALSE(empty);
  EXPECT_EQ(empty.name(), 0u);
  TypeParam moved(std::move(empty));
  EXPECT_FALSE(moved);
  moved = TypeParam();
  moved.reset();
  EXPECT_EQ(moved.release(), 0u);
}

TYPED_TEST(ObjectsTest, AdoptMoveAndReleaseTransferOwnership) {
  TypeParam owner = TypeParam::adopt(42);
  EXPECT_TRUE(owner);
  TypeParam next(std::move(owner));
  EXPECT_FALSE(owner);  // NOLINT(bugprone-use-after-move): the moved-from state is the contract
  EXPECT_EQ(next.name(), 42u);
  TypeParam assigned;
  assigned = std::move(next);
  EXPECT_EQ(assigned.name(), 42u);
  EXPECT_EQ(assigned.release(), 42u);  // released: the destructor deletes nothing
  EXPECT_FALSE(assigned);
}

TEST(SyncTest, EmptyAndAdoptedWithoutContext) {
  Sync empty;
  EXPECT_FALSE(empty);
  GLsync fake = reinterpret_cast<GLsync>(0x1);
  Sync owner = Sync::adopt(fake);
  Sync moved(std::move(owner));
  EXPECT_FALSE(owner);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(moved.release(), fake);
}

}  // namespace
}  // namespace littoral::gl

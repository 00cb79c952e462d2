// Regression (found by the demo): a rotated, scaled, translated entity's
// worldToLocal had rounding in its last row from the general 4x4 inverse,
// and transformRuledSurface asserted that it was not affine.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "freecut/cut/ruled_surface.h"
#include "freecut/engine/components.h"
#include "freecut/engine/transform.h"

namespace freecut::engine {
namespace {

TEST(WorldToLocal, IsExactlyAffineForRotatedScaledFrames) {
    Transform transform;
    transform.position = {-1.2f, 1.03f, 0.37f};
    transform.rotation = glm::angleAxis(glm::radians(20.0f), glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
    transform.scale = {0.45f, 0.7f, 1.3f};
    transform.world = localMatrix(transform);
    const glm::dmat4 local = worldToLocal(transform);
    EXPECT_EQ(local[0][3], 0.0);
    EXPECT_EQ(local[1][3], 0.0);
    EXPECT_EQ(local[2][3], 0.0);
    EXPECT_EQ(local[3][3], 1.0);
    const glm::dvec3 p(0.4, -0.2, 0.9);
    const glm::dvec3 back = transformPoint(local, transformPoint(glm::dmat4(transform.world), p));
    EXPECT_NEAR(glm::length(back - p), 0.0, 1e-6);

    Stroke stroke;
    stroke.world.curve = {{-2.0, 1.0, 3.0}, {2.0, 1.2, 3.0}};
    const StrokeSurfaceResult surface = buildRuledSurface(stroke);
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const RuledSurface carried = transformRuledSurface(surface.surface, local);  // asserted before the fix
    EXPECT_EQ(carried.curve.control.size(), surface.surface.curve.control.size());
}

}  // namespace
}  // namespace freecut::engine

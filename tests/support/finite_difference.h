#pragma once
// The one finite-difference harness: central differences, relative error with
// a floor of 1 (scale = max(|a|, |b|, 1)), returning an AssertionResult that names the worst
// entry. Functions are evaluated at a perturbation `delta` of the caller's base point, so the
// same harness checks vector-space DoFs (positions) and manifold DoFs (rotations perturbed by
// an exponential map) alike.
#include <gtest/gtest.h>

#include <functional>

#include "common/types.h"

namespace filosim::test {

/// Checks gradient == d energy / d delta at delta = 0 (e.g. minus the force against the energy).
::testing::AssertionResult gradient_matches_finite_differences(
    const std::function<double(const VecX& delta)>& energy, const VecX& gradient,
    double step = 1e-6, double tolerance = 1e-6);

/// Checks jacobian == d f / d delta at delta = 0 (e.g. minus the tangent against the force).
::testing::AssertionResult jacobian_matches_finite_differences(
    const std::function<VecX(const VecX& delta)>& f, const MatX& jacobian, double step = 1e-6,
    double tolerance = 1e-4);

/// Entry-wise comparison with the same relative measure; names the worst entry on failure.
::testing::AssertionResult matrices_near(const MatX& actual, const MatX& expected,
                                         double tolerance);

/// The central-difference Jacobian itself (columns = perturbed DoFs).
MatX finite_difference_jacobian(const std::function<VecX(const VecX& delta)>& f, Eigen::Index n,
                                double step);

}  // namespace filosim::test

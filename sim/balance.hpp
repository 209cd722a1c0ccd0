// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Whether a robot could still come to rest where it stands: its extrapolated centre of
// mass (XCoM; Hof, Gazendam & Sinke 2005, "The condition for dynamic stability", J.
// Biomech. 38) against the support polygon of its feet. Not in the paper:
// fitness.balanced_end reads it when an episode ends.

#include "sim/vec3.hpp"

#include <Eigen/Core>

#include <vector>

namespace strider::sim {

using PlanePoint = Eigen::Vector2d; // x, y on the ground (the plane z = 0)

// The XCoM: the centre of mass's ground projection plus its horizontal velocity over
// ω₀ = √(g / z), with z the centre of mass's height and g = |gravity|. An inverted
// pendulum of length z whose XCoM lies inside its support can stop over it; one whose
// XCoM lies outside cannot without a step. The projection itself when z ≤ 0 or g = 0.
PlanePoint extrapolated_com(const Vec3& com, const Vec3& com_velocity, double gravity);

// The signed distance of `p` from the edge of the convex hull of `points`, m: positive
// inside (to the nearest edge), negative outside (less the distance to the hull). A hull
// without area (one point, points on a line) has no inside: minus the distance to it.
// −∞ for no points.
double support_margin(std::vector<PlanePoint> points, const PlanePoint& p);

} // namespace strider::sim

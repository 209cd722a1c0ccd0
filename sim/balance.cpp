// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#include "sim/balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace strider::sim {

namespace {

// > 0 when o → a → b turns counter-clockwise.
double turn(const PlanePoint& o, const PlanePoint& a, const PlanePoint& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<PlanePoint> convex_hull(std::vector<PlanePoint> points) {
    std::sort(points.begin(), points.end(), [](const PlanePoint& a, const PlanePoint& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() < 3) {
        return points;
    }
    std::vector<PlanePoint> hull(2 * points.size());
    std::size_t k = 0;
    for (const PlanePoint& p : points) { // lower chain
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], p) <= 0.0) {
            --k;
        }
        hull[k++] = p;
    }
    const std::size_t lower = k + 1;
    for (auto it = points.rbegin() + 1; it != points.rend(); ++it) { // upper chain
        while (k >= lower && turn(hull[k - 2], hull[k - 1], *it) <= 0.0) {
            --k;
        }
        hull[k++] = *it;
    }
    hull.resize(k - 1); // the last point is the first
    return hull;
}

double distance_to_segment(const PlanePoint& p, const PlanePoint& a, const PlanePoint& b) {
    const PlanePoint ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

} // namespace

PlanePoint extrapolated_com(const Vec3& com, const Vec3& com_velocity, double gravity) {
    const PlanePoint ground(com.x(), com.y());
    const double g = std::abs(gravity);
    if (!(com.z() > 0.0) || g == 0.0) {
        return ground;
    }
    const double omega0 = std::sqrt(g / com.z());
    return ground + PlanePoint(com_velocity.x(), com_velocity.y()) / omega0;
}

double support_margin(std::vector<PlanePoint> points, const PlanePoint& p) {
    const std::vector<PlanePoint> hull = convex_hull(std::move(points));
    if (hull.empty()) {
        return -std::numeric_limits<double>::infinity();
    }
    if (hull.size() == 1) {
        return -(p - hull[0]).norm();
    }
    double nearest = std::numeric_limits<double>::infinity();
    bool inside = hull.size() >= 3;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const PlanePoint& a = hull[i];
        const PlanePoint& b = hull[(i + 1) % hull.size()];
        nearest = std::min(nearest, distance_to_segment(p, a, b));
        inside = inside && turn(a, b, p) > 0.0;
    }
    return inside ? nearest : -nearest;
}

} // namespace strider::sim

#include "core/geom/primitives.h"

#include <algorithm>
#include <cmath>

namespace coniectura::geom {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The point at angle `a` on the unit circle around y, in [0,1] coordinates;
// counter-clockwise seen from +y.
glm::dvec3 Around(double a, double y) {
    return {0.5 + 0.5 * std::cos(a), y, 0.5 - 0.5 * std::sin(a)};
}

}  // namespace

FaceSet UnitDisk(int sides, int flatAxis) {
    FaceSet set;
    std::vector<glm::dvec3> face;
    for (int i = 0; i < sides; ++i) {
        glm::dvec3 p = Around(2 * kPi * i / sides, 0);
        // The disk in the plane of the two other axes, normal along +flatAxis.
        if (flatAxis == 0) p = {0, p.z, p.x};
        if (flatAxis == 2) p = {p.x, 1 - p.z, 0};
        face.push_back(p);
    }
    set.faces.push_back(std::move(face));
    return set;
}

FaceSet UnitCylinder(int sides) {
    FaceSet set;
    std::vector<glm::dvec3> top, bottom;
    for (int i = 0; i < sides; ++i) {
        double a = 2 * kPi * i / sides;
        top.push_back(Around(a, 1));
        bottom.push_back(Around(a, 0));
    }
    for (int i = 0; i < sides; ++i) {
        int j = (i + 1) % sides;
        set.faces.push_back({bottom[i], bottom[j], top[j], top[i]});
    }
    set.faces.push_back(top);
    std::reverse(bottom.begin(), bottom.end());
    set.faces.push_back(bottom);
    return set;
}

FaceSet UnitCone(int sides) {
    FaceSet set;
    std::vector<glm::dvec3> bottom;
    const glm::dvec3 apex(0.5, 1, 0.5);
    for (int i = 0; i < sides; ++i) bottom.push_back(Around(2 * kPi * i / sides, 0));
    for (int i = 0; i < sides; ++i) {
        set.faces.push_back({bottom[i], bottom[(i + 1) % sides], apex});
    }
    std::reverse(bottom.begin(), bottom.end());
    set.faces.push_back(bottom);
    return set;
}

FaceSet UnitSphere(int sides, int divisions) {
    FaceSet set;
    auto at = [&](int i, int k) {
        double polar = kPi * k / divisions;  // 0 at the top
        double a = 2 * kPi * (i % sides) / sides;
        double r = std::sin(polar);
        return glm::dvec3(0.5 + 0.5 * r * std::cos(a), 0.5 + 0.5 * std::cos(polar),
                          0.5 - 0.5 * r * std::sin(a));
    };
    for (int k = 0; k < divisions; ++k) {
        for (int i = 0; i < sides; ++i) {
            glm::dvec3 a = at(i, k + 1), b = at(i + 1, k + 1), c = at(i + 1, k), d = at(i, k);
            if (k == 0) {
                set.faces.push_back({a, b, d});  // d == c: the north pole
            } else if (k == divisions - 1) {
                set.faces.push_back({a, c, d});  // a == b: the south pole
            } else {
                set.faces.push_back({a, b, c, d});
            }
        }
    }
    return set;
}

}  // namespace coniectura::geom

// Mass and principal inertia of the primitive geoms, solid or shell (shellinertia), with the
// formulas of MuJoCo's compiler so that the numbers agree with its mjModel.
#include <cmath>

#include "reader.hpp"

namespace casadyn::mjcf::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Volume, or area for a shell; 0 for the shapes without one.
double volume(GeomType type, const std::array<double, 3>& s, bool shell) {
  const double r = s[0];
  switch (type) {
    case GeomType::sphere:
      return shell ? 4 * kPi * r * r : 4 * kPi * r * r * r / 3;
    case GeomType::capsule: {
      const double h = 2 * s[1];
      return shell ? 4 * kPi * r * r + 2 * kPi * r * h : kPi * (r * r * h + 4 * r * r * r / 3);
    }
    case GeomType::cylinder: {
      const double h = 2 * s[1];
      return shell ? 2 * kPi * r * r + 2 * kPi * r * h : kPi * r * r * h;
    }
    case GeomType::ellipsoid: {
      if (!shell) return 4 * kPi * s[0] * s[1] * s[2] / 3;
      // Thomsen's approximation of the ellipsoid's area
      const double p = 1.6075;
      const double sum =
          std::pow(s[0] * s[1], p) + std::pow(s[1] * s[2], p) + std::pow(s[2] * s[0], p);
      return 4 * kPi * std::pow(sum / 3, 1 / p);
    }
    case GeomType::hfield:
    case GeomType::box:
      return shell ? 8 * (s[0] * s[1] + s[1] * s[2] + s[2] * s[0]) : 8 * s[0] * s[1] * s[2];
    default:
      return 0;
  }
}

Vec3 solid_inertia(GeomType type, const std::array<double, 3>& s, double m) {
  const double r = s[0];
  switch (type) {
    case GeomType::sphere: {
      const double i = 2 * m * r * r / 5;
      return {i, i, i};
    }
    case GeomType::capsule: {
      // a cylinder and two hemispheres, each hemisphere's mass at its own distance
      const double h = 2 * s[1];
      const double m_spheres = m * 4 * r / (4 * r + 3 * h);
      const double m_cylinder = m - m_spheres;
      const double i_sphere = 2 * m_spheres * r * r / 5;
      const double offset = m_spheres * h * (3 * r + 2 * h) / 8;
      const double i_side = m_cylinder * (3 * r * r + h * h) / 12 + i_sphere + offset;
      return {i_side, i_side, m_cylinder * r * r / 2 + i_sphere};
    }
    case GeomType::cylinder: {
      const double h = 2 * s[1];
      const double i_side = m * (3 * r * r + h * h) / 12;
      return {i_side, i_side, m * r * r / 2};
    }
    case GeomType::ellipsoid: {
      const double a = s[0] * s[0], b = s[1] * s[1], c = s[2] * s[2];
      return {m * (b + c) / 5, m * (a + c) / 5, m * (a + b) / 5};
    }
    case GeomType::hfield:
    case GeomType::box: {
      const double a = s[0] * s[0], b = s[1] * s[1], c = s[2] * s[2];
      return {m * (b + c) / 3, m * (a + c) / 3, m * (a + b) / 3};
    }
    default:
      return {0, 0, 0};
  }
}

Vec3 shell_inertia(GeomType type, const std::array<double, 3>& s, double m) {
  const double r = s[0];
  switch (type) {
    case GeomType::sphere: {
      const double i = 2 * m * r * r / 3;
      return {i, i, i};
    }
    case GeomType::capsule: {
      // an open tube and two hemispherical shells (COM r / 2 from their centre)
      const double half = s[1], h = 2 * s[1];
      const double a_spheres = 4 * kPi * r * r, a_tube = 2 * kPi * r * h;
      const double m_spheres = m * a_spheres / (a_spheres + a_tube);
      const double m_tube = m - m_spheres;
      const double i_sphere = 2 * m_spheres * r * r / 3;
      const double com = r / 2, at = half + com;
      const double i_side =
          m_tube * (6 * r * r + h * h) / 12 + i_sphere + m_spheres * (at * at - com * com);
      return {i_side, i_side, m_tube * r * r + i_sphere};
    }
    case GeomType::cylinder: {
      // an open tube and two discs
      const double half = s[1], h = 2 * s[1];
      const double a_disc = kPi * r * r, a_tube = 2 * kPi * r * h;
      const double m_disc = m * a_disc / (2 * a_disc + a_tube);
      const double m_tube = m - 2 * m_disc;
      const double disc_side = m_disc * r * r / 4 + m_disc * half * half;
      const double i_side = m_tube * (6 * r * r + h * h) / 12 + 2 * disc_side;
      return {i_side, i_side, m_tube * r * r + 2 * (m_disc * r * r / 2)};
    }
    case GeomType::ellipsoid: {
      // the solid grown by eps minus the solid, at the density that gives mass m
      const double eps = 1e-6;
      const double a = s[0], b = s[1], c = s[2];
      const double ae = a + eps, be = b + eps, ce = c + eps;
      const double v_inner = 4 * kPi * a * b * c / 3, v_outer = 4 * kPi * ae * be * ce / 3;
      const double density = m / (v_outer - v_inner);
      const double m_inner = v_inner * density, m_outer = v_outer * density;
      return {m_outer * (be * be + ce * ce) / 5 - m_inner * (b * b + c * c) / 5,
              m_outer * (ae * ae + ce * ce) / 5 - m_inner * (a * a + c * c) / 5,
              m_outer * (ae * ae + be * be) / 5 - m_inner * (a * a + b * b) / 5};
    }
    case GeomType::hfield:
    case GeomType::box: {
      // six plates: the pairs normal to z (0), x (1) and y (2)
      const double lx = 2 * s[0], ly = 2 * s[1], lz = 2 * s[2];
      const double a0 = lx * ly, a1 = ly * lz, a2 = lz * lx;
      const double total = 2 * (a0 + a1 + a2);
      const double m0 = m * a0 / total, m1 = m * a1 / total, m2 = m * a2 / total;
      const double sx = s[0] * s[0], sy = s[1] * s[1], sz = s[2] * s[2];
      const double ix = m0 * ly * ly / 12 + m1 * (ly * ly + lz * lz) / 12 + m2 * lz * lz / 12;
      const double iy = m0 * lx * lx / 12 + m1 * lz * lz / 12 + m2 * (lx * lx + lz * lz) / 12;
      const double iz = m0 * (lx * lx + ly * ly) / 12 + m1 * ly * ly / 12 + m2 * lx * lx / 12;
      return {2 * (m0 * sz + m2 * sy + ix), 2 * (m0 * sz + m1 * sx + iy),
              2 * (m1 * sx + m2 * sy + iz)};
    }
    default:
      return {0, 0, 0};
  }
}

}  // namespace

bool geom_mass(const GeomSpec& geom, GeomMass& result) {
  result = {};
  result.density = geom.density;
  if (geom.type == GeomType::mesh || geom.type == GeomType::sdf) return false;
  const double v = volume(geom.type, geom.size, geom.shellinertia);
  const auto inertia = [&](double m) {
    return geom.shellinertia ? shell_inertia(geom.type, geom.size, m)
                             : solid_inertia(geom.type, geom.size, m);
  };
  if (!std::isnan(geom.mass)) {
    // an explicit mass overrides the density; without volume it counts for nothing
    if (geom.mass == 0) {
      result.density = 0;
    } else if (v > kEps) {
      result = {geom.mass, inertia(geom.mass), geom.mass / v};
    }
  } else if (geom.density != 0) {
    result = {geom.density * v, inertia(geom.density * v), geom.density};
  }
  return true;
}

GeomMass mesh_geom_mass(const GeomSpec& geom, const MeshProperties& mesh) {
  GeomMass result;
  result.density = geom.density;
  // the inertia box's moments: I_x = m (b_y^2 + b_z^2) / 3
  const Vec3& b = mesh.box;
  const auto inertia = [&b](double m) {
    return Vec3{m * (b[1] * b[1] + b[2] * b[2]) / 3, m * (b[0] * b[0] + b[2] * b[2]) / 3,
                m * (b[0] * b[0] + b[1] * b[1]) / 3};
  };
  if (!std::isnan(geom.mass)) {
    if (geom.mass == 0) {
      result.density = 0;
    } else if (mesh.volume > kEps) {
      result = {geom.mass, inertia(geom.mass), geom.mass / mesh.volume};
    }
  } else if (geom.density != 0) {
    const double m = geom.density * mesh.volume;
    result = {m, inertia(m), geom.density};
  }
  return result;
}

}  // namespace casadyn::mjcf::detail

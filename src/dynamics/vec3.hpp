#pragma once
// Plain 3-vectors and symmetric 3×3 matrices for the dynamics' inner loops. Held in registers
// as three doubles, they spare the recursions the packing, unpacking and reloading that
// two-wide vector code spends on odd-sized Eigen products (measured with callgrind).

#include <Eigen/Core>

namespace armcap::detail {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  Vec3() = default;
  Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  explicit Vec3(const Eigen::Vector3d& v) : x(v.x()), y(v.y()), z(v.z()) {}
  Eigen::Vector3d eigen() const { return {x, y, z}; }
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator-(const Vec3& a) {
  return {-a.x, -a.y, -a.z};
}
inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Vec3& operator+=(Vec3& a, const Vec3& b) {
  return a = a + b;
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// A symmetric 3×3 matrix (an inertia) by its six distinct entries.
struct Sym3 {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;

  Sym3() = default;
  explicit Sym3(const Eigen::Matrix3d& m)
      : xx(m(0, 0)), yy(m(1, 1)), zz(m(2, 2)), xy(m(0, 1)), xz(m(0, 2)), yz(m(1, 2)) {}
  Eigen::Matrix3d eigen() const {
    Eigen::Matrix3d m;
    m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    return m;
  }
};

inline Sym3& operator+=(Sym3& a, const Sym3& b) {
  a.xx += b.xx;
  a.yy += b.yy;
  a.zz += b.zz;
  a.xy += b.xy;
  a.xz += b.xz;
  a.yz += b.yz;
  return a;
}

/// S ← G S Gᵀ for G a rotation by an angle φ in the coordinate plane (p, q), leaving axis r:
/// pp, qq and pq turn by 2φ, pr and qr by φ (given cos 2φ, sin 2φ, cos φ, sin φ).
inline void rotate_in_plane(double& pp, double& qq, double& pq, double& pr, double& qr, double cos2,
                            double sin2, double c, double s) {
  const double mean = 0.5 * (pp + qq), half_difference = 0.5 * (pp - qq);
  const double turned = half_difference * cos2 - pq * sin2;
  pq = half_difference * sin2 + pq * cos2;
  pp = mean + turned;
  qq = mean - turned;
  const double r1 = c * pr - s * qr;
  qr = s * pr + c * qr;
  pr = r1;
}

inline Vec3 operator*(const Sym3& m, const Vec3& v) {
  return {m.xx * v.x + m.xy * v.y + m.xz * v.z, m.xy * v.x + m.yy * v.y + m.yz * v.z,
          m.xz * v.x + m.yz * v.y + m.zz * v.z};
}

}  // namespace armcap::detail

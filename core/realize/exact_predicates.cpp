#include "core/realize/exact_predicates.h"

#include <cmath>

namespace bcs {

namespace {

// An expansion: the exact value is the sum of its components, which are non-overlapping and
// in increasing order of magnitude, zeros dropped (Shewchuk's invariants), so its sign is the
// sign of its last component. Capacities are fixed by the formulas below; no allocation.
template <int Capacity>
struct Expansion {
  double c[Capacity];
  int n = 0;
  int sign() const { return n == 0 ? 0 : (c[n - 1] > 0 ? 1 : -1); }
};

// Knuth's two-sum: a + b = s + e exactly, e the rounding error of s.
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a, av = s - bv;
  e = (a - av) + (b - bv);
}

// Grow-Expansion (Shewchuk, theorem 10) with zero elimination: e + b, still an expansion.
template <int Capacity>
void grow(Expansion<Capacity>& e, double b) {
  int out = 0;
  double q = b;
  for (int i = 0; i < e.n; ++i) {
    double s, err;
    two_sum(q, e.c[i], s, err);
    q = s;
    if (err != 0) e.c[out++] = err;
  }
  if (q != 0) e.c[out++] = q;
  e.n = out;
}

template <int Capacity, int A, int B>
Expansion<Capacity> sum(const Expansion<A>& a, const Expansion<B>& b, double b_sign = 1) {
  static_assert(Capacity >= A + B);
  Expansion<Capacity> s;
  for (int i = 0; i < a.n; ++i) s.c[s.n++] = a.c[i];
  for (int i = 0; i < b.n; ++i) grow(s, b_sign * b.c[i]);
  return s;
}

// Every pair of components multiplied exactly (x y = p + fma(x, y, -p)) and accumulated.
template <int Capacity, int A, int B>
Expansion<Capacity> product(const Expansion<A>& a, const Expansion<B>& b) {
  static_assert(Capacity >= 2 * A * B);
  Expansion<Capacity> s;
  for (int i = 0; i < a.n; ++i)
    for (int j = 0; j < b.n; ++j) {
      const double p = a.c[i] * b.c[j];
      grow(s, std::fma(a.c[i], b.c[j], -p));
      grow(s, p);
    }
  return s;
}

// x - y exactly, as a two-component expansion.
Expansion<2> difference(double x, double y) {
  Expansion<2> d;
  double s, e;
  two_sum(x, -y, s, e);
  if (e != 0) d.c[d.n++] = e;
  if (s != 0) d.c[d.n++] = s;
  return d;
}

// u0 v1 - u1 v0 exactly.
Expansion<16> cross_term(const Expansion<2>& u0, const Expansion<2>& u1, const Expansion<2>& v0, const Expansion<2>& v1) {
  return sum<16>(product<8>(u0, v1), product<8>(u1, v0), -1);
}

constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1: the relative rounding error
constexpr double kOrient2dBound = (3 + 16 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBound = (7 + 56 * kEpsilon) * kEpsilon;

inline int sign_of(double x) { return (x > 0) - (x < 0); }

}  // namespace

int orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy) {
  const Expansion<2> ux = difference(bx, ax), uy = difference(by, ay), vx = difference(cx, ax), vy = difference(cy, ay);
  return cross_term(ux, uy, vx, vy).sign();
}

int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Expansion<2> u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = difference(b[i], a[i]);
    v[i] = difference(c[i], a[i]);
    w[i] = difference(d[i], a[i]);
  }
  // u . (v x w), one product per component of the cross product.
  const Expansion<64> x = product<64>(u[0], cross_term(v[1], v[2], w[1], w[2]));
  const Expansion<64> y = product<64>(u[1], cross_term(v[2], v[0], w[2], w[0]));
  const Expansion<64> z = product<64>(u[2], cross_term(v[0], v[1], w[0], w[1]));
  return sum<192>(sum<128>(x, y), z).sign();
}

// The filters evaluate the same formula in doubles and trust the sign when |det| exceeds the
// proven bound times the permanent (the same products with absolute values). Should a
// compiler contract a product and a sum into one fma, each contracted operation rounds once
// instead of twice, so the bound still holds.
int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (bx - ax) * (cy - ay), right = (by - ay) * (cx - ax);
  const double det = left - right;
  if (std::abs(det) > kOrient2dBound * (std::abs(left) + std::abs(right))) return sign_of(det);
  return orient2d_exact(ax, ay, bx, by, cx, cy);
}

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double x1 = v.y() * w.z(), x2 = v.z() * w.y(), y1 = v.z() * w.x(), y2 = v.x() * w.z(), z1 = v.x() * w.y(),
               z2 = v.y() * w.x();
  const double det = u.x() * (x1 - x2) + u.y() * (y1 - y2) + u.z() * (z1 - z2);
  const double permanent = std::abs(u.x()) * (std::abs(x1) + std::abs(x2)) + std::abs(u.y()) * (std::abs(y1) + std::abs(y2)) +
                           std::abs(u.z()) * (std::abs(z1) + std::abs(z2));
  if (std::abs(det) > kOrient3dBound * permanent) return sign_of(det);
  if (d == a || d == b || d == c || a == b || b == c || c == a) return 0;  // repeated points (common in covers)
  return orient3d_exact(a, b, c, d);
}

}  // namespace bcs

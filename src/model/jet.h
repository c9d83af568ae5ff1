// Truncated Taylor series in the azimuth psi: (value, d/dpsi, d^2/dpsi^2). The blade
// operator propagates the kinematics of every section through these, so velocities
// and accelerations come out of the same code as positions. T is double or Ad.
#pragma once

#include <cmath>
#include <type_traits>

namespace rotoraero {

template <class T>
struct Jet {
  T v{0.0}, d{0.0}, dd{0.0};
};

template <class T>
Jet<T> operator+(const Jet<T>& a, const Jet<T>& b) {
  return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
template <class T>
Jet<T> operator-(const Jet<T>& a, const Jet<T>& b) {
  return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
template <class T>
Jet<T> operator-(const Jet<T>& a) {
  return {-a.v, -a.d, -a.dd};
}
template <class T>
Jet<T> operator*(const Jet<T>& a, const Jet<T>& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
template <class T>
Jet<T> operator*(double s, const Jet<T>& a) {
  return {s * a.v, s * a.d, s * a.dd};
}
template <class T>
requires(!std::is_same_v<T, double>) Jet<T>
operator*(const T& s, const Jet<T>& a) { return {s * a.v, s * a.d, s * a.dd}; }

// sin and cos of a jet together.
template <class T>
void SinCos(const Jet<T>& a, Jet<T>* s, Jet<T>* c) {
  using std::cos;
  using std::sin;
  T sv = sin(a.v), cv = cos(a.v);
  T d2 = a.d * a.d;
  *s = {sv, cv * a.d, cv * a.dd - sv * d2};
  *c = {cv, -sv * a.d, -sv * a.dd - cv * d2};
}

template <class T>
struct Jet3 {
  Jet<T> x, y, z;
};

template <class T>
T Dot(const Jet3<T>& a, const T (&b)[3]) {
  return a.x.v * b[0] + a.y.v * b[1] + a.z.v * b[2];
}

}  // namespace rotoraero

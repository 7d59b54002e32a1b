#pragma once
/// The language's time integrators, as inline functions on double, Vec<D> and Mat<D>.
///
/// Needs: `x_prev` / `a_prev` = the value before the field's last assignment (the generated code
/// keeps a history array `NAME.prev` for every field used so). Guarantees the exact operation
/// order of the definitions (reproducible bits):
///   euler(x, xd, dt) = predictor(x, xd, dt) = x + xd * dt
///   corrector(x_prev, xd, dt) = x_prev + xd * dt
///   verlet_r(r, v, a, dt) = r + v * dt + a * (dt * dt / 2)
///   verlet_v(v, a, a_prev, dt) = v + (a + a_prev) * (dt / 2)
#include "nrt/tensor.hpp"

namespace nrt {

template <class T>
inline T euler(const T& x, const T& xd, double dt) {
  return x + xd * dt;
}
template <class T>
inline T predictor(const T& x, const T& xd, double dt) {
  return x + xd * dt;
}
template <class T>
inline T corrector(const T& x_prev, const T& xd, double dt) {
  return x_prev + xd * dt;
}
template <class T>
inline T verlet_r(const T& r, const T& v, const T& a, double dt) {
  return r + v * dt + a * (dt * dt / 2.0);
}
template <class T>
inline T verlet_v(const T& v, const T& a, const T& a_prev, double dt) {
  return v + (a + a_prev) * (dt / 2.0);
}

}  // namespace nrt

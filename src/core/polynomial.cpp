#include "ompl_kino_ro/core/polynomial.h"

#include <cmath>

namespace ompl_kino_ro::core {

Polynomial::Polynomial(const double* c, int count) {
  if (count < 0 || count > kMaxDegree + 1) throw std::invalid_argument("Polynomial: more than 8 coefficients");
  c_.fill(0.0);
  for (int i = 0; i < count; ++i) c_[static_cast<std::size_t>(i)] = c[i];
}

Polynomial::Polynomial(std::initializer_list<double> c) : Polynomial(c.begin(), static_cast<int>(c.size())) {}

int Polynomial::degree() const {
  for (int i = kMaxDegree; i > 0; --i)
    if (c_[static_cast<std::size_t>(i)] != 0.0) return i;
  return 0;
}

double Polynomial::operator()(double t) const {
  const int d = degree();
  double v = c_[static_cast<std::size_t>(d)];
  for (int i = d - 1; i >= 0; --i) v = v * t + c_[static_cast<std::size_t>(i)];
  return v;
}

void Polynomial::evaluateWithDerivative(double t, double& value, double& slope) const {
  const int d = degree();
  double v = c_[static_cast<std::size_t>(d)];
  double s = 0.0;
  for (int i = d - 1; i >= 0; --i) {
    s = s * t + v;
    v = v * t + c_[static_cast<std::size_t>(i)];
  }
  value = v;
  slope = s;
}

Polynomial Polynomial::derivative() const {
  Polynomial r;
  for (int i = 1; i <= kMaxDegree; ++i) r.c_[static_cast<std::size_t>(i - 1)] = i * c_[static_cast<std::size_t>(i)];
  return r;
}

Polynomial Polynomial::operator+(const Polynomial& o) const {
  Polynomial r;
  for (std::size_t i = 0; i < c_.size(); ++i) r.c_[i] = c_[i] + o.c_[i];
  return r;
}

Polynomial Polynomial::operator-(const Polynomial& o) const {
  Polynomial r;
  for (std::size_t i = 0; i < c_.size(); ++i) r.c_[i] = c_[i] - o.c_[i];
  return r;
}

Polynomial Polynomial::operator*(double s) const {
  Polynomial r;
  for (std::size_t i = 0; i < c_.size(); ++i) r.c_[i] = c_[i] * s;
  return r;
}

Polynomial Polynomial::operator*(const Polynomial& o) const {
  const int da = degree(), db = o.degree();
  if (da + db > kMaxDegree) throw std::invalid_argument("Polynomial product exceeds degree 7");
  Polynomial r;
  for (int i = 0; i <= da; ++i)
    for (int j = 0; j <= db; ++j)
      r.c_[static_cast<std::size_t>(i + j)] += c_[static_cast<std::size_t>(i)] * o.c_[static_cast<std::size_t>(j)];
  return r;
}

Polynomial Polynomial::shifted(double shift) const {
  // Horner-style synthetic expansion: q(t) = p(t + s).
  Polynomial r;
  const int d = degree();
  for (int i = d; i >= 0; --i) {
    // r <- r * (t + s) + c_i
    for (int k = d; k >= 1; --k)
      r.c_[static_cast<std::size_t>(k)] =
          r.c_[static_cast<std::size_t>(k)] * shift + r.c_[static_cast<std::size_t>(k - 1)];
    r.c_[0] = r.c_[0] * shift + c_[static_cast<std::size_t>(i)];
  }
  return r;
}

Polynomial Polynomial::deflated(double root) const {
  // p(t) = (t - root) q(t) + p(root): q_{d-1} = c_d, q_{k-1} = c_k + root q_k.
  Polynomial q;
  const int d = degree();
  double acc = 0.0;
  for (int k = d; k >= 1; --k) {
    acc = c_[static_cast<std::size_t>(k)] + root * acc;
    q.c_[static_cast<std::size_t>(k - 1)] = acc;
  }
  return q;
}

}  // namespace ompl_kino_ro::core

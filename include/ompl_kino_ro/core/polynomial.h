#pragma once
// A real polynomial of degree <= 7 in one variable, coefficients in ascending powers.
// Fixed capacity, no heap: it is used on the planner's hot path (steer, limit checks).

#include <array>
#include <stdexcept>

namespace ompl_kino_ro::core {

class Polynomial {
 public:
  static constexpr int kMaxDegree = 7;
  using Coefficients = std::array<double, kMaxDegree + 1>;

  Polynomial() { c_.fill(0.0); }
  /// From ascending coefficients c[0] + c[1] t + ... ; `count` <= 8.
  Polynomial(const double* c, int count);
  Polynomial(std::initializer_list<double> c);

  /// Degree after trimming exact zero leading coefficients; 0 for the zero polynomial.
  int degree() const;
  double coefficient(int i) const { return c_[static_cast<std::size_t>(i)]; }
  void setCoefficient(int i, double v) { c_[static_cast<std::size_t>(i)] = v; }
  const Coefficients& coefficients() const { return c_; }

  /// Horner evaluation.
  double operator()(double t) const;
  /// p and p' at t in one pass.
  void evaluateWithDerivative(double t, double& value, double& slope) const;
  Polynomial derivative() const;
  Polynomial operator+(const Polynomial& o) const;
  Polynomial operator-(const Polynomial& o) const;
  Polynomial operator*(double s) const;
  /// Product; throws std::invalid_argument if the degree would exceed 7.
  Polynomial operator*(const Polynomial& o) const;
  /// q(t) = p(t + shift) (Taylor shift), used to re-expand a piece around a split point.
  Polynomial shifted(double shift) const;
  /// Quotient of p(t) / (t - root) by synthetic division (the remainder p(root) is dropped):
  /// removes a known root. Degree one less (the zero polynomial for a constant).
  Polynomial deflated(double root) const;

 private:
  Coefficients c_;
};

}  // namespace ompl_kino_ro::core

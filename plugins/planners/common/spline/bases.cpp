// The basis matrices of bases.hpp. MINVO values come from the MINVO paper's [0, 1] solutions (as
// tabulated by MADER, there in descending powers); here every row is in ascending powers.
#include "spline/bases.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace foresight::planners {
namespace {

constexpr const char* kBasisNames[kBasisCount] = {"MINVO", "BEZIER", "B_SPLINE"};

std::string upper_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

double binomial(int n, int k) {
  double value = 1.0;
  for (int i = 1; i <= k; ++i) value = value * static_cast<double>(n - k + i) / i;
  return value;
}

Eigen::Matrix4d make_minvo_cubic() {
  Eigen::Matrix4d a;
  // Rows lambda_0 .. lambda_3; columns 1, u, u^2, u^3. lambda_1 and lambda_3 vanish at u = 0,
  // lambda_3 and lambda_0 have a double root inside [0, 1] (the MINVO optimality structure).
  a << 0.9143714997808023, -4.4622887507045297, 6.9895481477801393, -3.4416308968564118,  //
      0.0, 5.2523596690684613, -11.8459899015567469, 6.6792587327074839,                  //
      0.0856285002191977, -1.5981560640774179, 8.1917862965657040, -6.6792587327074839,   //
      0.0, 0.8080851457134866, -3.3353445427890960, 3.4416308968564118;
  return a;
}

Eigen::Matrix3d make_minvo_quadratic() {
  // Closed form: lambda_0 = (3/2) (u - u0)^2 and lambda_2 = (3/2) (u - u2)^2 with double roots
  // u0 = (3 + sqrt 3) / 6, u2 = (3 - sqrt 3) / 6; lambda_1 = 3 u (1 - u).
  const double s3 = std::sqrt(3.0);
  Eigen::Matrix3d a;
  a << (2.0 + s3) / 4.0, -(3.0 + s3) / 2.0, 1.5,  //
      0.0, 3.0, -3.0,                             //
      (2.0 - s3) / 4.0, -(3.0 - s3) / 2.0, 1.5;
  return a;
}

}  // namespace

const char* to_string(Basis basis) {
  const int index = static_cast<int>(basis);
  if (index < 0 || index >= kBasisCount) throw std::invalid_argument("to_string: unknown Basis");
  return kBasisNames[index];
}

Basis basis_from_string(const std::string& name) {
  const std::string key = upper_case(name);
  for (int i = 0; i < kBasisCount; ++i)
    if (key == kBasisNames[i]) return static_cast<Basis>(i);
  throw std::invalid_argument("basis '" + name +
                              "' is not one of MINVO, BEZIER, B_SPLINE (any case)");
}

const Eigen::Matrix4d& minvo_cubic() {
  static const Eigen::Matrix4d a = make_minvo_cubic();
  return a;
}

const Eigen::Matrix3d& minvo_quadratic() {
  static const Eigen::Matrix3d a = make_minvo_quadratic();
  return a;
}

const Eigen::Matrix4d& bernstein_cubic() {
  static const Eigen::Matrix4d a = bernstein(3);
  return a;
}

const Eigen::Matrix3d& bernstein_quadratic() {
  static const Eigen::Matrix3d a = bernstein(2);
  return a;
}

Eigen::MatrixXd bernstein(int degree) {
  if (degree < 0)
    throw std::invalid_argument("bernstein: degree must be >= 0, got " + std::to_string(degree));
  // B_i(u) = C(n, i) u^i (1 - u)^(n - i) = C(n, i) sum_k C(n - i, k) (-1)^k u^(i + k).
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(degree + 1, degree + 1);
  for (int i = 0; i <= degree; ++i)
    for (int k = 0; k <= degree - i; ++k)
      a(i, i + k) = binomial(degree, i) * binomial(degree - i, k) * (k % 2 == 0 ? 1.0 : -1.0);
  return a;
}

}  // namespace foresight::planners

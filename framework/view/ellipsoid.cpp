#include "view/ellipsoid.hpp"

#include <Eigen/Eigenvalues>

namespace foresight {

Ellipsoid one_sigma_ellipsoid(const Mat3& covariance) {
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
  Mat3 axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  Ellipsoid ellipsoid;
  ellipsoid.orientation = Eigen::Quaterniond(axes).normalized();
  ellipsoid.radii = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return ellipsoid;
}

}  // namespace foresight

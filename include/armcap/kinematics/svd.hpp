#pragma once
// Eigen's singular value decomposition of a dynamic matrix, compiled once for the library
// (kinematics.cpp instantiates it): every translation unit that used JacobiSVD<MatrixXd> compiled
// its Jacobi sweeps and QR preconditioner again, 6.5 CPU-s each (reports/BENCHMARKS.md, "Build
// time"). Include this header instead of <Eigen/SVD>.

#include <Eigen/SVD>

extern template class Eigen::JacobiSVD<Eigen::MatrixXd>;

// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quadric proxies of stage 3: least-squares quadric fitting and the geometric (Sampson)
// distance of a point to a quadric.

#ifndef CGAL_LCCH_SEGMENTATION_QUADRIC_PROXY_H
#define CGAL_LCCH_SEGMENTATION_QUADRIC_PROXY_H

#include <CGAL/LCCH_segmentation/internal/point_cloud.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage3

  A quadric \f$f(X) = A^T F(X) = 0\f$ with
  \f$F = (x^2, y^2, z^2, xy, xz, yz, x, y, z, 1)\f$, fitted to points by least squares.

  The fit works in coordinates centered on the points' centroid and scaled by their RMS
  distance to it, so that the 10x10 system is well conditioned whatever the position and size
  of the input; the result transforms with the input (fitting translated or scaled points gives
  the translated or scaled quadric). \f$A\f$ is the eigenvector of the smallest eigenvalue of
  \f$\sum F F^T\f$ under \f$|A| = 1\f$ (Eigen's `SelfAdjointEigenSolver`).

  A plane is a special quadric, and a degenerate one for this fit: every product of the plane
  with a linear form also vanishes on it, so the smallest eigenvector is not unique. The fit
  therefore also fits the least-squares plane, and keeps the plane when its RMS distance is
  within `plane_preference` times the quadric's (default 2) or below 1e-6 of the region size:
  the simpler model wins when it explains the points as well.

  Distances are first-order geometric (Sampson) distances \f$f^2 / |\nabla f|^2\f$, comparable
  across regions and scales, unlike the algebraic value.
*/
class Quadric_proxy
{
public:
  /// The ten coefficients \f$A\f$, in the order of \f$F\f$, in the normalized coordinates.
  typedef Eigen::Matrix<double, 10, 1> Coefficients;
  /// The type of the points, that of `Neighborhood_graph::points()`.
  typedef CGAL::Simple_cartesian<double>::Point_3 Point_3;

  /// A proxy with all coefficients zero (call `fit()`).
  Quadric_proxy() { m_a.setZero(); }

  /// Fits the proxy to `points[indices]`, keeping the least-squares plane when its RMS
  /// distance is within `plane_preference` times the quadric's.
  /// \tparam IndexRange a model of `ConstRange` whose value type is an integer type: indices
  ///         into `points`.
  /// \pre at least 1 point.
  template <typename IndexRange>
  void fit(const std::vector<Point_3>& points, const IndexRange& indices, double plane_preference = 2.)
  {
    // Center and scale.
    double cx = 0., cy = 0., cz = 0.;
    std::size_t m = 0;
    for(auto i : indices)
    {
      cx += points[i].x();
      cy += points[i].y();
      cz += points[i].z();
      ++m;
    }
    CGAL_precondition(m > 0);
    m_center = Eigen::Vector3d(cx / double(m), cy / double(m), cz / double(m));
    double s2 = 0.;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for(auto i : indices)
    {
      const Eigen::Vector3d d = to_eigen(points[i]) - m_center;
      s2 += d.squaredNorm();
      covariance += d * d.transpose();
    }
    m_scale = std::sqrt(s2 / double(m));
    if(!(m_scale > 0.))
      m_scale = 1.;

    // The least-squares plane through the centroid, in normalized coordinates.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> plane_solver(covariance);
    const Eigen::Vector3d plane_normal = plane_solver.eigenvectors().col(0);
    Coefficients plane;
    plane.setZero();
    plane.segment<3>(6) = plane_normal;

    // The quadric.
    Eigen::Matrix<double, 10, 10> M = Eigen::Matrix<double, 10, 10>::Zero();
    for(auto i : indices)
    {
      const Coefficients f = monomials((to_eigen(points[i]) - m_center) / m_scale);
      M.noalias() += f * f.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 10, 10> > solver(M);
    const Coefficients quadric = solver.eigenvectors().col(0);

    m_a = quadric;
    const double quadric_error = normalized_mean_error(points, indices);
    m_a = plane;
    const double plane_error = normalized_mean_error(points, indices);
    m_is_plane = plane_error <= plane_preference * plane_preference * quadric_error || plane_error < 1e-12;
    if(!m_is_plane)
      m_a = quadric;
  }

  /// RMS distance of the fitted points to their centroid: the size of the region.
  double scale() const { return m_scale; }

  /// Whether the fit kept the plane.
  bool is_plane() const { return m_is_plane; }

  /// Value of f at a point, in normalized coordinates (for signs and zero sets).
  double value(const Point_3& p) const { return m_a.dot(monomials(normalized(p))); }

  /// Squared Sampson distance of `p` to the quadric, in the units of the input squared.
  double squared_distance(const Point_3& p) const
  {
    const Eigen::Vector3d q = normalized(p);
    const double f = m_a.dot(monomials(q));
    const Eigen::Vector3d g = gradient(q);
    // The gradient vanishes only at singular points of degenerate quadrics; the floor keeps
    // the distance finite there (it then measures |f| against a unit gradient).
    const double g2 = (std::max)(g.squaredNorm(), 1e-12);
    return f * f / g2 * m_scale * m_scale;
  }

  /// Mean squared Sampson distance of `points[indices]`.
  /// \tparam IndexRange as for `fit()`.
  template <typename IndexRange>
  double mean_squared_distance(const std::vector<Point_3>& points, const IndexRange& indices) const
  {
    double sum = 0.;
    std::size_t m = 0;
    for(auto i : indices)
    {
      sum += squared_distance(points[i]);
      ++m;
    }
    return m > 0 ? sum / double(m) : 0.;
  }

  /// The coefficients \f$A\f$ in the input coordinates, with \f$|A| = 1\f$ and the sign that
  /// makes the largest coefficient in absolute value positive.
  Coefficients coefficients() const
  {
    // f(X) = (X-c)^T Q (X-c) / s^2 + b^T (X-c) / s + a9, with Q from a0..a5 and b = a6..a8.
    const double s = m_scale;
    Eigen::Matrix3d Q;
    Q << m_a[0], m_a[3] / 2., m_a[4] / 2., m_a[3] / 2., m_a[1], m_a[5] / 2., m_a[4] / 2., m_a[5] / 2., m_a[2];
    const Eigen::Vector3d b = m_a.segment<3>(6);
    const Eigen::Vector3d& c = m_center;
    const Eigen::Matrix3d Qx = Q / (s * s);
    const Eigen::Vector3d bx = -2. * Q * c / (s * s) + b / s;
    const double a9 = c.dot(Q * c) / (s * s) - b.dot(c) / s + m_a[9];
    Coefficients out;
    out << Qx(0, 0), Qx(1, 1), Qx(2, 2), 2. * Qx(0, 1), 2. * Qx(0, 2), 2. * Qx(1, 2), bx[0], bx[1], bx[2], a9;
    out.normalize();
    Eigen::Index largest = 0;
    out.cwiseAbs().maxCoeff(&largest);
    if(out[largest] < 0.)
      out = -out;
    return out;
  }

private:
  static Eigen::Vector3d to_eigen(const Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

  Eigen::Vector3d normalized(const Point_3& p) const { return (to_eigen(p) - m_center) / m_scale; }

  static Coefficients monomials(const Eigen::Vector3d& q)
  {
    Coefficients f;
    f << q.x() * q.x(), q.y() * q.y(), q.z() * q.z(), q.x() * q.y(), q.x() * q.z(), q.y() * q.z(), q.x(), q.y(),
      q.z(), 1.;
    return f;
  }

  Eigen::Vector3d gradient(const Eigen::Vector3d& q) const
  {
    const Coefficients& a = m_a;
    return Eigen::Vector3d(2. * a[0] * q.x() + a[3] * q.y() + a[4] * q.z() + a[6],
                           2. * a[1] * q.y() + a[3] * q.x() + a[5] * q.z() + a[7],
                           2. * a[2] * q.z() + a[4] * q.x() + a[5] * q.y() + a[8]);
  }

  template <typename IndexRange>
  double normalized_mean_error(const std::vector<Point_3>& points, const IndexRange& indices) const
  {
    return mean_squared_distance(points, indices) / (m_scale * m_scale);
  }

  Coefficients m_a;
  Eigen::Vector3d m_center = Eigen::Vector3d::Zero();
  double m_scale = 1.;
  bool m_is_plane = false;
};

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_QUADRIC_PROXY_H

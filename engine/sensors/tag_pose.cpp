#include "engine/sensors/tag_pose.h"

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace sar::sensors {
namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
constexpr int kPoints = 4;
constexpr int kIterations = 50;  // estimate_tag_pose's nIters

/// U V' of a's singular value decomposition (matd_op("M*M'", svd.U, svd.V)).
Mat3 orthogonal_factor(const Mat3& a) {
  const Eigen::JacobiSVD<Mat3> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

/// calculate_F: the projection operator v v' / (v' v) onto an image ray.
Mat3 projection(const Vec3& v) { return v * v.transpose() / v.squaredNorm(); }

/// homography_to_pose(H, -fx, fy, cx, cy), then estimate_pose_for_tag_homography's scaling and
/// flip of the y and z axes.
void pose_from_homography(const TagPoseInput& in, Mat3& R, Vec3& t) {
  const Mat3& H = in.H;
  const double fx = -in.fx, fy = in.fy, cx = in.cx, cy = in.cy;
  double R20 = H(2, 0), R21 = H(2, 1), TZ = H(2, 2);
  double R00 = (H(0, 0) - cx * R20) / fx;
  double R01 = (H(0, 1) - cx * R21) / fx;
  double TX = (H(0, 2) - cx * TZ) / fx;
  double R10 = (H(1, 0) - cy * R20) / fy;
  double R11 = (H(1, 1) - cy * R21) / fy;
  double TY = (H(1, 2) - cy * TZ) / fy;
  // The library takes these square roots in single precision (sqrtf).
  const float length1 = std::sqrt(static_cast<float>(R00 * R00 + R10 * R10 + R20 * R20));
  const float length2 = std::sqrt(static_cast<float>(R01 * R01 + R11 * R11 + R21 * R21));
  double s = 1.0 / static_cast<double>(std::sqrt(static_cast<float>(static_cast<double>(length1) *
                                                                    static_cast<double>(length2))));
  if (TZ > 0) s *= -1;  // the tag is in front of a camera looking along -z
  R20 *= s;
  R21 *= s;
  TZ *= s;
  R00 *= s;
  R01 *= s;
  TX *= s;
  R10 *= s;
  R11 *= s;
  TY *= s;
  Mat3 m;
  m << R00, R01, R10 * R21 - R20 * R11,  //
      R10, R11, R20 * R01 - R00 * R21,   //
      R20, R21, R00 * R11 - R10 * R01;
  R = orthogonal_factor(m);  // polar decomposition: the nearest rotation
  t = Vec3(TX, TY, TZ) * (in.tag_size / 2.0);
  // fix = diag(1, -1, -1, 1) applied from the left.
  R.row(1) *= -1.0;
  R.row(2) *= -1.0;
  t(1) = -t(1);
  t(2) = -t(2);
}

/// orthogonal_iteration: refines R (from its initial value) and t; returns the object-space
/// error of the last step.
double orthogonal_iteration(const std::array<Vec3, kPoints>& v, const std::array<Vec3, kPoints>& p,
                            Vec3& t, Mat3& R) {
  Vec3 p_mean = Vec3::Zero();
  for (const Vec3& pi : p) p_mean += pi;
  p_mean *= 1.0 / kPoints;
  std::array<Vec3, kPoints> p_res;
  std::array<Mat3, kPoints> F;
  Mat3 avg_F = Mat3::Zero();
  for (int i = 0; i < kPoints; ++i) {
    p_res[i] = p[i] - p_mean;
    F[i] = projection(v[i]);
    avg_F += F[i];
  }
  avg_F *= 1.0 / kPoints;
  const Mat3 I3 = Mat3::Identity();
  const Mat3 M1_inv = (I3 - avg_F).inverse();

  double error = HUGE_VAL;
  for (int step = 0; step < kIterations; ++step) {
    Vec3 M2 = Vec3::Zero();
    for (int j = 0; j < kPoints; ++j) M2 += (F[j] - I3) * (R * p[j]);
    M2 *= 1.0 / kPoints;
    t = M1_inv * M2;

    std::array<Vec3, kPoints> q;
    Vec3 q_mean = Vec3::Zero();
    for (int j = 0; j < kPoints; ++j) {
      q[j] = F[j] * (R * p[j] + t);
      q_mean += q[j];
    }
    q_mean *= 1.0 / kPoints;
    Mat3 M3 = Mat3::Zero();
    for (int j = 0; j < kPoints; ++j) M3 += (q[j] - q_mean) * p_res[j].transpose();
    R = orthogonal_factor(M3);
    if (R.determinant() < 0) R.col(2) *= -1.0;

    error = 0;
    for (int j = 0; j < kPoints; ++j) error += ((I3 - F[j]) * (R * p[j] + t)).squaredNorm();
  }
  return error;
}

/// polyval: p[0] + p[1] x + ... + p[degree] x^degree, with the library's pow().
double polyval(const double* p, int degree, double x) {
  double ret = 0;
  for (int i = 0; i <= degree; ++i) ret += p[i] * std::pow(x, i);
  return ret;
}

/// solve_poly_approx: the real roots of a polynomial of degree <= 4 within [-1000, 1000], found
/// between the roots of its derivative by Newton's method safeguarded with bisection.
void solve_poly_approx(const double* p, int degree, double* roots, int& n_roots) {
  constexpr double kMaxRoot = 1000;
  if (degree == 1) {
    if (std::fabs(p[0]) > kMaxRoot * std::fabs(p[1])) {
      n_roots = 0;
    } else {
      roots[0] = -p[0] / p[1];
      n_roots = 1;
    }
    return;
  }
  double p_der[4];
  for (int i = 0; i < degree; ++i) p_der[i] = (i + 1) * p[i + 1];
  double der_roots[4];
  int n_der_roots = 0;
  solve_poly_approx(p_der, degree - 1, der_roots, n_der_roots);

  n_roots = 0;
  for (int i = 0; i <= n_der_roots; ++i) {
    const double min = i == 0 ? -kMaxRoot : der_roots[i - 1];
    const double max = i == n_der_roots ? kMaxRoot : der_roots[i];
    if (polyval(p, degree, min) * polyval(p, degree, max) < 0) {
      double lower = max, upper = min;
      if (polyval(p, degree, min) < polyval(p, degree, max)) {
        lower = min;
        upper = max;
      }
      double root = 0.5 * (lower + upper);
      double dx_old = upper - lower;
      double dx = dx_old;
      double f = polyval(p, degree, root);
      double df = polyval(p_der, degree - 1, root);
      for (int j = 0; j < 100; ++j) {
        if (((f + df * (upper - root)) * (f + df * (lower - root)) > 0) ||
            (std::fabs(2 * f) > std::fabs(dx_old * df))) {
          dx_old = dx;
          dx = 0.5 * (upper - lower);
          root = lower + dx;
        } else {
          dx_old = dx;
          dx = -f / df;
          root += dx;
        }
        if (root == upper || root == lower) break;
        f = polyval(p, degree, root);
        df = polyval(p_der, degree - 1, root);
        if (f > 0)
          upper = root;
        else
          lower = root;
      }
      roots[n_roots++] = root;
    } else if (polyval(p, degree, max) == 0) {
      roots[n_roots++] = max;  // a double or triple root
    }
  }
}

/// fix_pose_ambiguities: the rotation of the other local minimum of the pose error, if exactly
/// one other (qualitatively different) minimum is found; false otherwise.
bool other_minimum(const std::array<Vec3, kPoints>& v, const std::array<Vec3, kPoints>& p,
                   const Vec3& t, const Mat3& R, Mat3& out) {
  const Mat3 I3 = Mat3::Identity();
  // 1. R_t: rows R_t_1, R_t_2, R_t_3, the third along t.
  const Vec3 R_t_3 = t / t.norm();
  const Vec3 e_x(1, 0, 0);
  const Vec3 R_t_1_tmp = e_x - (e_x.dot(R_t_3)) * R_t_3;
  const Vec3 R_t_1 = R_t_1_tmp / R_t_1_tmp.norm();
  const Vec3 R_t_2 = R_t_3.cross(R_t_1);
  Mat3 R_t;
  R_t.row(0) = R_t_1.transpose();
  R_t.row(1) = R_t_2.transpose();
  R_t.row(2) = R_t_3.transpose();

  // 2. R_z.
  const Mat3 R_1_prime = R_t * R;
  double r31 = R_1_prime(2, 0), r32 = R_1_prime(2, 1);
  double hypotenuse = std::sqrt(r31 * r31 + r32 * r32);
  if (hypotenuse < 1e-100) {
    r31 = 1;
    r32 = 0;
    hypotenuse = 1;
  }
  Mat3 R_z;
  R_z << r31 / hypotenuse, -r32 / hypotenuse, 0,  //
      r32 / hypotenuse, r31 / hypotenuse, 0,      //
      0, 0, 1;

  // 3. The parameters of the error as a function of the remaining angle.
  const Mat3 R_trans = R_1_prime * R_z;
  const double sin_gamma = -R_trans(0, 1), cos_gamma = R_trans(1, 1);
  Mat3 R_gamma;
  R_gamma << cos_gamma, -sin_gamma, 0,  //
      sin_gamma, cos_gamma, 0,          //
      0, 0, 1;
  const double sin_beta = -R_trans(2, 0), cos_beta = R_trans(2, 2);
  const double t_initial = std::atan2(sin_beta, cos_beta);

  std::array<Vec3, kPoints> p_trans;
  std::array<Mat3, kPoints> F_trans;
  Mat3 avg_F_trans = Mat3::Zero();
  for (int i = 0; i < kPoints; ++i) {
    p_trans[i] = R_z.transpose() * p[i];
    F_trans[i] = projection(R_t * v[i]);
    avg_F_trans += F_trans[i];
  }
  avg_F_trans *= 1.0 / kPoints;
  const Mat3 G = (I3 - avg_F_trans).inverse() * (1.0 / kPoints);

  Mat3 M1, M2;
  M1 << 0, 0, 2,  //
      0, 0, 0,    //
      -2, 0, 0;
  M2 << -1, 0, 0,  //
      0, 1, 0,     //
      0, 0, -1;

  Vec3 b0 = Vec3::Zero(), b1 = Vec3::Zero(), b2 = Vec3::Zero();
  for (int i = 0; i < kPoints; ++i) {
    const Mat3 A = (F_trans[i] - I3) * R_gamma;
    b0 += A * p_trans[i];
    b1 += A * (M1 * p_trans[i]);
    b2 += A * (M2 * p_trans[i]);
  }
  const Vec3 b0_ = G * b0, b1_ = G * b1, b2_ = G * b2;

  double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0;
  for (int i = 0; i < kPoints; ++i) {
    const Mat3 B = I3 - F_trans[i];
    const Vec3 c0 = B * (R_gamma * p_trans[i] + b0_);
    const Vec3 c1 = B * (R_gamma * (M1 * p_trans[i]) + b1_);
    const Vec3 c2 = B * (R_gamma * (M2 * p_trans[i]) + b2_);
    a0 += c0.dot(c0);
    a1 += 2 * c0.dot(c1);
    a2 += c1.dot(c1) + 2 * c0.dot(c2);
    a3 += 2 * c1.dot(c2);
    a4 += c2.dot(c2);
  }

  // 4. The minima of the error: roots of its derivative.
  const double poly[5] = {a1, 2 * a2 - 4 * a0, 3 * a3 - 3 * a1, 4 * a4 - 2 * a2, -a3};
  double roots[4];
  int n_roots = 0;
  solve_poly_approx(poly, 4, roots, n_roots);
  double minima[4];
  int n_minima = 0;
  for (int i = 0; i < n_roots; ++i) {
    const double t1 = roots[i], t2 = t1 * t1, t3 = t1 * t2, t4 = t1 * t3, t5 = t1 * t4;
    if (a2 - 2 * a0 + (3 * a3 - 6 * a1) * t1 + (6 * a4 - 8 * a2 + 10 * a0) * t2 +
            (-8 * a3 + 6 * a1) * t3 + (-6 * a4 + 3 * a2) * t4 + a3 * t5 >=
        0) {
      // A minimum, at an angle qualitatively different from the known one.
      const double t_cur = 2 * std::atan(roots[i]);
      if (std::fabs(t_cur - t_initial) > 0.1) minima[n_minima++] = roots[i];
    }
  }
  if (n_minima != 1) return false;  // none, or more than one (a poor first estimate)

  // 5. Its rotation.
  const double t_cur = minima[0];
  const Mat3 R_beta = ((M2 * t_cur + M1) * t_cur + I3) * (1 / (1 + t_cur * t_cur));
  out = R_t.transpose() * R_gamma * R_beta * R_z.transpose();
  return true;
}

}  // namespace

TagPose estimate_tag_pose(const TagPoseInput& in) {
  const double scale = in.tag_size / 2.0;
  const std::array<Vec3, kPoints> p{Vec3(-scale, scale, 0), Vec3(scale, scale, 0),
                                    Vec3(scale, -scale, 0), Vec3(-scale, -scale, 0)};
  std::array<Vec3, kPoints> v;
  for (int i = 0; i < kPoints; ++i)
    v[i] = Vec3((in.corners[i][0] - in.cx) / in.fx, (in.corners[i][1] - in.cy) / in.fy, 1);

  TagPose first;
  pose_from_homography(in, first.R, first.t);
  first.error = orthogonal_iteration(v, p, first.t, first.R);
  TagPose second;
  if (!other_minimum(v, p, first.t, first.R, second.R)) return first;
  second.t = Vec3::Zero();
  second.error = orthogonal_iteration(v, p, second.t, second.R);
  return first.error <= second.error ? first : second;
}

}  // namespace sar::sensors

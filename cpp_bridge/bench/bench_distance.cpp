// Micro-benchmark: capsule vs convex polytope distance, the bridge's ConvexObstacle (its own GJK,
// and libccd's through distanceToCapsuleLibccd) vs plain FCL.
#include "safe_teleop_core/collision.hpp"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/distance.h>

#include <chrono>
#include <cstdio>
#include <random>

using namespace safe_teleop;

int main() {
  std::mt19937 rng(1);
  std::normal_distribution<double> N(0.0, 1.0);
  // An icosahedron-like hull: 12 vertices of an icosahedron, scaled (a convex obstacle ~10 cm).
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> V = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : V) v *= 0.05;
  std::vector<Eigen::Vector3i> F = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  ConvexObstacle ob(V, F);
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>(V.begin(), V.end());
  auto faces = std::make_shared<std::vector<int>>();
  for (auto& f : F) {
    faces->push_back(3);
    for (int k = 0; k < 3; ++k) faces->push_back(f[k]);
  }
  fcl::Convexd convex(verts, static_cast<int>(F.size()), faces, false);
  const int n = 20000;
  std::vector<Eigen::Vector3d> a0(n), a1(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d c(N(rng), N(rng), N(rng));
    c = c.normalized() * (0.25 + 0.1 * std::abs(N(rng)));  // separated: 0.25+ from the centre
    Eigen::Vector3d d(N(rng), N(rng), N(rng));
    a0[i] = c - 0.1 * d.normalized();
    a1[i] = c + 0.1 * d.normalized();
  }
  using Clock = std::chrono::steady_clock;
  double sum = 0;
  auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) sum += ob.distanceToCapsule(a0[i], a1[i], 0.05).distance;
  const double ours = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
  double sum_ccd = 0;
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) sum_ccd += ob.distanceToCapsuleLibccd(a0[i], a1[i], 0.05).distance;
  const double ccd = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
  for (double tol : {1e-6, 1e-12}) {
    for (bool sign : {false}) {  // signed (EPA) can abort on an assert in FCL 0.7
      t0 = Clock::now();
      double sum2 = 0;
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d ax = a1[i] - a0[i];
        fcl::Capsuled cap(0.05, ax.norm());
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), ax.normalized())
                          .toRotationMatrix();
        tf.translation() = 0.5 * (a0[i] + a1[i]);
        fcl::DistanceRequestd req(true, sign);
        req.distance_tolerance = tol;
        req.gjk_solver_type = fcl::GST_LIBCCD;
        fcl::DistanceResultd res;
        fcl::distance(&cap, tf, &convex, fcl::Transform3d::Identity(), req, res);
        sum2 += res.min_distance;
      }
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
      std::printf("fcl::distance tol %g signed %d: %.3f us/call\n", tol, sign, us);
    }
  }
  std::printf("ConvexObstacle::distanceToCapsule: %.3f us/call (checksum %g)\n", ours, sum);
  std::printf("ConvexObstacle::distanceToCapsuleLibccd (libccd's GJK): %.3f us/call (checksum %g)\n",
              ccd, sum_ccd);
  return 0;
}

#include "safe_teleop_core/stack/damping_rows.hpp"

#include <algorithm>
#include <cmath>

namespace safe_teleop {

void appendDampingRows(const StackContext& ctx, bool obstacles, Eigen::MatrixXd& G,
                       Eigen::VectorXd& h, int& rows, std::vector<ConstraintRow>& info,
                       std::vector<ConstraintNote>& notes, Matrix3Xd& Ja, Matrix3Xd& Jb,
                       Eigen::RowVectorXd& g_full) {
  const ControllerParams& p = ctx.params;
  const CollisionModel& cm = ctx.collision;
  const auto& kept = cm.kept();
  const auto& caps = cm.capsules();
  const auto& pairs = cm.pairs();
  const int na = static_cast<int>(ctx.active.size());
  rows = 0;
  info.clear();
  notes.clear();
  int count = 0;
  for (const auto& row : kept) count += (row.capsule_b < 0) == obstacles;
  if (G.rows() < count || G.cols() != na) G.resize(std::max<Eigen::Index>(count, G.rows()), na);
  if (h.size() < count) h.resize(count);
  for (size_t r = 0; r < kept.size(); ++r) {
    const auto& row = kept[r];
    if ((row.capsule_b < 0) != obstacles) continue;
    const PairInfo& pair = pairs[row.pair_index];
    ctx.model.pointJacobianLinear(caps[row.capsule_a].link, row.point_a, Ja);
    g_full.noalias() = row.normal.transpose() * Ja;
    if (row.capsule_b >= 0) {
      ctx.model.pointJacobianLinear(caps[row.capsule_b].link, row.point_b, Jb);
      g_full.noalias() -= row.normal.transpose() * Jb;
    }
    double rhs = p.epsilon * (row.distance - row.d_safety) / ctx.horizon;
    const bool recoverable = row.distance >= -p.max_recovery_depth_m;
    if (recoverable) rhs = std::max(rhs, -p.max_separation_velocity_mps);
    if (!recoverable) {
      rhs = 0.0;
      notes.push_back({ConstraintNote::kDeep, static_cast<double>(r),
                       pair.a + "|" + pair.b + " is " +
                           std::to_string(static_cast<int>(std::round(-row.distance * 1000))) +
                           " mm inside (deeper than max_recovery_depth_m: only motions that do "
                           "not approach are allowed)"});
    }
    double norm2 = 0.0;
    for (int j = 0; j < na; ++j) {
      const double v = g_full[ctx.active[j]];
      G(rows, j) = v;
      norm2 += v * v;
    }
    if (std::sqrt(norm2) < 1e-9) {
      // The pair cannot move relative to each other with the active dofs: nothing to constrain.
      if (rhs < 0) notes.push_back({ConstraintNote::kImmovable, static_cast<double>(r),
                                    pair.a + "|" + pair.b});
      continue;
    }
    h[rows] = rhs;
    ConstraintRow ri;
    ri.rank = static_cast<double>(r);
    ri.relaxable = recoverable && rhs < 0;
    ri.label = &cm.pairLabel(row.pair_index);
    ri.pair_index = static_cast<int>(row.pair_index);
    info.push_back(std::move(ri));
    ++rows;
  }
}

}  // namespace safe_teleop

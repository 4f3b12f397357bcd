// Fast mode, the step: hinge motor and stop rows, contact rows, islands of trees joined by
// contacts, the velocity-space LCP with the legs' soles, auto-disable (world_fast.hpp).
#include "sim/world_fast.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>

#include "sim/world_fast_lcp.hpp"
#include "sim/world_fast_tree.hpp"

namespace gaitswarm::sim::detail {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using fast::hinge_dof;
using fast::v3;
using fast::Vec6;
using fast::Work;

/// How far inside its range a joint on a stop is pulled back (see hinge_rows), rad.
constexpr double kStopRelease = 1e-6;

struct Rows {
  MatrixXd j;
  VectorXd c, cfm, lo, hi;
  std::vector<int> unit_col;  // column of a row that is a unit vector (hinge rows), else -1
  RowPattern pattern;         // nonzero columns per hinge row / per contact's rows
  int m = 0;
  void reset(int rows, int cols) {
    j.setZero(rows, cols);
    pattern.clear();
    unit_col.assign(static_cast<std::size_t>(rows), -1);
    c.setZero(rows);
    cfm.setZero(rows);
    lo.setConstant(rows, -dInfinity);
    hi.setConstant(rows, dInfinity);
    m = 0;
  }
};

/// Adds sign * (row of the velocity of point p of body `body` along d) to row r.
void add_point_row(Rows& rows, int r, const Work& w, int body, const Vector3d& p, const Vector3d& d, double sign) {
  Vec6 f;
  f.head<3>() = (p - w.o).cross(d);
  f.tail<3>() = d;
  rows.j.block<1, 6>(r, w.offset) += sign * f.transpose();
  for (int i = body; i >= 1; i = w.tree->parent[static_cast<std::size_t>(i)])
    rows.j(r, w.offset + hinge_dof(i)) += sign * w.s[static_cast<std::size_t>(i)].dot(f);
}

int hinge_rows(Work& w, Rows& rows, const FastParams& prm, double world_cfm, bool count_only) {
  const FastTree& t = *w.tree;
  int added = 0;
  for (int i = 1; i < w.n; ++i) {
    const FastHinge& hg = t.hinges[static_cast<std::size_t>(i) - 1];
    const double angle = w.angle[static_cast<std::size_t>(i)];
    int limit = 0;
    double err = 0;
    if ((hg.lo >= -std::numbers::pi || hg.hi <= std::numbers::pi) && hg.lo <= hg.hi) {
      if (angle <= hg.lo) {
        limit = 1;
        err = angle - hg.lo;
      } else if (angle >= hg.hi) {
        limit = 2;
        err = angle - hg.hi;
      }
    }
    bool powered = hg.fmax > 0;
    if (!powered && limit == 0) continue;
    ++added;
    if (count_only) continue;
    const int r = rows.m++;
    const int col = w.offset + hinge_dof(i);
    rows.j(r, col) = 1.0;
    rows.unit_col[static_cast<std::size_t>(r)] = col;
    rows.pattern.cols.push_back(col);
    rows.pattern.close_group(1);
    rows.cfm[r] = world_cfm;
    if (limit != 0 && hg.lo == hg.hi) powered = false;
    const double vel = dJointGetHingeParam(hg.joint, dParamVel);
    if (powered) {
      rows.cfm[r] = hg.cfm;
      if (limit == 0) {
        rows.c[r] = vel;
        rows.lo[r] = -hg.fmax;
        rows.hi[r] = hg.fmax;
      } else {
        double fm = hg.fmax;
        if (vel > 0 || (vel == 0 && limit == 2)) fm = -fm;
        if ((limit == 1 && vel > 0) || (limit == 2 && vel < 0)) fm *= hg.fudge;
        w.tau[hinge_dof(i)] += -fm;  // -fm on body 1 (child), +fm on body 2 about the axis
      }
    }
    if (limit != 0) {
      // The stop pulls the joint back to kStopRelease inside its range, not exactly onto it. In
      // ODE's step the soft hinge rows let a stopped joint read slightly inside its range within
      // a few steps; here the joint is an exact coordinate and would converge onto the stop from
      // outside and stay there, and the hinge effector ignores every command for a joint that is
      // not strictly inside its range: the joint would be stuck with its last velocity.
      err += limit == 1 ? -kStopRelease : kStopRelease;
      rows.c[r] = -(hg.stop_erp / prm.step) * err;
      rows.cfm[r] = hg.stop_cfm;
      if (hg.lo == hg.hi) {
        rows.lo[r] = -dInfinity;
        rows.hi[r] = dInfinity;
      } else {
        const double rate = w.qd[hinge_dof(i)];
        if (limit == 1) {
          rows.lo[r] = 0;
          rows.hi[r] = dInfinity;
          if (hg.bounce > 0 && rate < 0) rows.c[r] = std::max(rows.c[r], -hg.bounce * rate);
        } else {
          rows.lo[r] = -dInfinity;
          rows.hi[r] = 0;
          if (hg.bounce > 0 && rate > 0) rows.c[r] = std::min(rows.c[r], -hg.bounce * rate);
        }
      }
    }
  }
  return added;
}

int friction_rows(const dSurfaceParameters& s) {
  const double mu2 = (s.mode & dContactMu2) != 0 ? s.mu2 : s.mu;
  return (s.mu > 0 ? 1 : 0) + (mu2 > 0 ? 1 : 0);
}

struct Island {
  std::vector<Work*> works;
  std::vector<FastContact*> contacts;
};

thread_local std::vector<Work> t_works;
/// fast_step's per-step bookkeeping, kept between steps so that a step allocates nothing.
struct StepScratch {
  std::vector<char> touched, awake, island_awake;
  std::vector<std::array<int, 2>> ctree;
  std::vector<int> up, island_of;
  std::vector<Island> islands;  // the first `count` are this step's
  std::size_t count = 0;
};
thread_local StepScratch t_scratch;
thread_local Rows t_rows;
thread_local Soles t_soles;

/// Which of the island's soles the ground contacts of `body` (> 0) act through: one per branch of
/// the tree (a leg), at the deepest body that all of its contacts this step hang from.
/// Why: ODE's hinge rows are soft within a step too (u = CFM * force per row), and the rows in
/// series between a foot and the torso, 6 * 1e-5 m/s per N, are more compliant than the foot's
/// four contacts (1e-4 / 4). Where the load moves between the feet (a landing) that decides the
/// split in the step; the joint sag (FastTree::sag) gives the same yield, but one step later.
struct SoleOf {
  const Work* w;
  int top, at;
};
int sole_of(std::vector<SoleOf>& soles, const Work& w, int body) {
  const std::vector<int>& parent = w.tree->parent;
  auto up = [&](int i) { return parent[static_cast<std::size_t>(i)]; };
  int top = body;
  while (up(top) > 0) top = up(top);
  for (std::size_t s = 0; s < soles.size(); ++s) {
    SoleOf& so = soles[s];
    if (so.w != &w || so.top != top) continue;
    auto depth = [&](int i) {
      int d = 0;
      for (; i > 0; i = up(i)) ++d;
      return d;
    };
    int a = so.at, b = body, da = depth(a), db = depth(b);
    for (; da > db; --da) a = up(a);
    for (; db > da; --db) b = up(b);
    while (a != b) {
      a = up(a);
      b = up(b);
    }
    so.at = a;
    return static_cast<int>(s);
  }
  soles.push_back({&w, top, body});
  return static_cast<int>(soles.size()) - 1;
}

/// The tie of each sole: CFM of the hinge rows in series (world CFM each, linear rows; the angular
/// rows' share, CFM times the lever arm squared, is left out) and the sag's change that the
/// contacts do not decide, sum over the chain of -ERP e / h - CFM F_rest (FastTree::sag_load).
void sole_ties(const std::vector<SoleOf>& in, Soles& soles, const FastParams& prm) {
  for (const SoleOf& so : in) {
    const FastTree& t = *so.w->tree;
    Vector3d c(0, 0, 0);
    int hinges = 0;
    for (int k = so.at; k >= 1; k = t.parent[static_cast<std::size_t>(k)], ++hinges) {
      const auto ku = static_cast<std::size_t>(k);
      const Matrix3d& rp = so.w->rot[static_cast<std::size_t>(t.parent[ku])];
      c -= prm.world_erp / prm.step * (rp * t.sag[ku - 1]) + prm.world_cfm * t.sag_load[ku - 1];
    }
    soles.cfm.push_back(hinges * prm.world_cfm);
    soles.c.push_back(c);
  }
}

const FastBodyRef* ref_of(dBodyID b) { return b == nullptr ? nullptr : static_cast<const FastBodyRef*>(dBodyGetData(b)); }

/// The rows of one contact: their first row, count and directions, and the trees of b1 and b2 in
/// this island (null: static geometry).
struct ContactRows {
  FastContact* c;
  int first;
  int count;
  Vector3d dir[3];
  Work* work[2];
};

/// step_island's buffers, kept between steps so that a step allocates nothing.
struct IslandScratch {
  std::vector<SoleOf> soles;
  std::vector<ContactRows> crow;
  VectorXd lambda, qd, p;
  MatrixXd hm;
};
thread_local IslandScratch t_island;

/// The hinge rows of every tree of the island; sets each tree's column offset. Returns the row
/// count of hinges and contacts and the column count, with `rows` sized for them.
std::pair<int, int> hinge_rows_of(Island& isl, Rows& rows, const FastParams& prm, double world_cfm) {
  int cols = 0;
  int m = 0;
  for (Work* w : isl.works) {
    w->offset = cols;
    cols += w->dof;
    m += hinge_rows(*w, rows, prm, world_cfm, true);
  }
  for (FastContact* c : isl.contacts) m += 1 + friction_rows(c->surface);
  rows.reset(m, cols);
  for (Work* w : isl.works) hinge_rows(*w, rows, prm, world_cfm, false);
  return {m, cols};
}

/// The held bodies' integration drift at contact point `p` (FastTree::drift_pos), to be taken back.
Vector3d contact_drift(const Work* w1, const FastBodyRef* r1, const Work* w2, const FastBodyRef* r2, const Vector3d& p) {
  Vector3d drift(0, 0, 0);
  auto at_point = [&](const Work* w, const FastBodyRef* ref) -> Vector3d {
    const auto i = static_cast<std::size_t>(ref->index);
    return ref->tree->drift_pos[i] + ref->tree->drift_rot[i].cross(p - w->x[i]);
  };
  if (w1 != nullptr) drift += at_point(w1, r1);
  if (w2 != nullptr) drift -= at_point(w2, r2);
  return drift;
}

/// The contact's rows touch the root coordinates and the hinges up the chain of `body`.
void add_chain(Rows& rows, const Work* w, int body) {
  std::vector<int>& pc = rows.pattern.cols;
  const auto first = static_cast<std::ptrdiff_t>(rows.pattern.col_begin.back());
  auto add = [&](int col) {
    if (std::find(pc.begin() + first, pc.end(), col) == pc.end()) pc.push_back(col);
  };
  for (int k = 0; k < 6; ++k) add(w->offset + k);
  for (int i = body; i >= 1; i = w->tree->parent[static_cast<std::size_t>(i)]) add(w->offset + hinge_dof(i));
}

/// Bounds, CFM and correction of contact row `r` in direction `d` (0 normal, 1-2 friction).
void contact_row_terms(Rows& rows, int r, int d, const FastContact& fc, const Island& isl, const Vector3d& dir,
                       const Vector3d& drift, double mu2, const FastParams& prm, double world_cfm, double world_erp) {
  const dSurfaceParameters& s = fc.surface;
  const double h = prm.step;
  if (d == 0) {
    const double erp = (s.mode & dContactSoftERP) != 0 ? s.soft_erp : world_erp;
    const double depth = std::max(fc.geom.depth - prm.surface_layer, 0.0);
    double c = std::min(erp / h * depth, prm.max_correcting_vel);
    if ((s.mode & dContactBounce) != 0 && s.bounce_vel >= 0) {
      // outgoing velocity from the velocities at the start of the step
      double outgoing = 0;
      for (const Work* w : isl.works)
        outgoing += rows.j.row(r).segment(w->offset, w->dof).dot(w->qd);
      if (-outgoing > s.bounce_vel) c = std::max(c, s.bounce * -outgoing);
    }
    rows.c[r] = c - dir.dot(drift) / h;
    rows.cfm[r] = (s.mode & dContactSoftCFM) != 0 ? s.soft_cfm : world_cfm;
    rows.lo[r] = 0;
    rows.hi[r] = dInfinity;
  } else {
    rows.c[r] = -dir.dot(drift) / h;
    const bool slip = (s.mode & (d == 1 ? dContactSlip1 : dContactSlip2)) != 0;
    rows.cfm[r] = slip ? (d == 1 ? s.slip1 : s.slip2) : world_cfm;
    const double mu = d == 1 ? s.mu : mu2;
    rows.lo[r] = -mu;
    rows.hi[r] = mu;
  }
}

/// The rows of contact `fc`: the normal and the frictions its surface has.
ContactRows contact_rows(FastContact* fc, Island& isl, Rows& rows, const FastParams& prm, double world_cfm,
                         double world_erp) {
  const dSurfaceParameters& s = fc->surface;
  const Vector3d n = v3(fc->geom.normal);
  const Vector3d p = v3(fc->geom.pos);
  Vector3d t1, t2;
  dVector3 nn{n.x(), n.y(), n.z(), 0}, a1, a2;
  dPlaneSpace(nn, a1, a2);
  t1 = v3(a1);
  t2 = v3(a2);
  const FastBodyRef* r1 = ref_of(fc->b1);
  const FastBodyRef* r2 = ref_of(fc->b2);
  Work* w1 = nullptr;
  Work* w2 = nullptr;
  for (Work* w : isl.works) {
    if (r1 != nullptr && w->tree == r1->tree) w1 = w;
    if (r2 != nullptr && w->tree == r2->tree) w2 = w;
  }
  const Vector3d drift = prm.contact_drift ? contact_drift(w1, r1, w2, r2, p) : Vector3d(0, 0, 0);
  ContactRows cr{fc, rows.m, 1 + friction_rows(s), {n, t1, t2}, {w1, w2}};
  if (w1 != nullptr) add_chain(rows, w1, r1->index);
  if (w2 != nullptr) add_chain(rows, w2, r2->index);
  const double mu2 = (s.mode & dContactMu2) != 0 ? s.mu2 : s.mu;
  Vector3d dirs[3] = {n, t1, t2};
  int k = 0;
  for (int d = 0; d < 3; ++d) {
    if (d == 1 && !(s.mu > 0)) continue;
    if (d == 2 && !(mu2 > 0)) continue;
    const int r = rows.m++;
    cr.dir[k++] = dirs[d];
    if (w1 != nullptr) add_point_row(rows, r, *w1, r1->index, p, dirs[d], 1.0);
    if (w2 != nullptr) add_point_row(rows, r, *w2, r2->index, p, dirs[d], -1.0);
    contact_row_terms(rows, r, d, *fc, isl, dirs[d], drift, mu2, prm, world_cfm, world_erp);
  }
  rows.pattern.close_group(k);
  return cr;
}

/// The island's new velocities `sc.qd` and row forces `sc.lambda`: the LCP in velocity space
/// when every row is soft, else ODE's dense LCP on J H^-1 J^T.
void solve_island(Island& isl, const Rows& rows, int m, int cols, const FastParams& prm, IslandScratch& sc) {
  const double h = prm.step;
  sc.qd.resize(cols);
  const bool soft = m > 0 && (rows.cfm.head(m).array() > 0.0).all();
  if (soft) {
    // Every row is soft: the LCP in velocity space, one cols x cols solve per pivot.
    sc.hm.setZero(cols, cols);
    sc.p.resize(cols);
    for (Work* w : isl.works) {
      sc.hm.block(w->offset, w->offset, w->dof, w->dof) = w->h_mat;
      sc.p.segment(w->offset, w->dof).noalias() = w->h_mat * w->qd + h * w->tau;
    }
    if (!sc.soles.empty()) sole_ties(sc.soles, t_soles, prm);
    solve_velocity_lcp(sc.hm, sc.p, rows.j, rows.pattern, rows.c, rows.cfm, rows.lo, rows.hi, h, sc.qd, sc.lambda,
                       sc.soles.empty() ? nullptr : &t_soles);
    return;
  }
  for (Work* w : isl.works) {
    w->llt.compute(w->h_mat);
    sc.qd.segment(w->offset, w->dof) = w->qd + h * w->llt.solve(w->tau);
  }
  if (m == 0) return;
  MatrixXd y(cols, m);
  for (Work* w : isl.works)
    y.middleRows(w->offset, w->dof) = w->llt.solve(rows.j.middleCols(w->offset, w->dof).transpose());
  MatrixXd a(m, m);
  for (int r = 0; r < m; ++r) {
    const int col = rows.unit_col[static_cast<std::size_t>(r)];
    if (col >= 0)
      a.row(r) = y.row(col);
    else
      a.row(r).noalias() = rows.j.row(r) * y;
  }
  a.diagonal() += rows.cfm / h;
  const VectorXd b = (rows.c - rows.j * sc.qd) / h;
  solve_box_lcp(a, b, rows.lo, rows.hi, sc.lambda);
  sc.qd += h * (y * sc.lambda);
}

/// Each contact's force on its trees' bodies (and into its feedback, when asked for).
void apply_contact_forces(const std::vector<ContactRows>& crow, const VectorXd& lambda) {
  for (const ContactRows& cr : crow) {
    Vector3d f(0, 0, 0);
    for (int k = 0; k < cr.count; ++k) f += cr.dir[k] * lambda[cr.first + k];
    for (int side = 0; side < 2; ++side) {  // the force on b1, and its reaction on b2
      if (cr.work[side] == nullptr) continue;
      const FastBodyRef* ref = ref_of(side == 0 ? cr.c->b1 : cr.c->b2);
      cr.work[side]->f_cont[static_cast<std::size_t>(ref->index)] += side == 0 ? f : Vector3d(-f);
    }
    if (cr.c->feedback == nullptr) continue;
    cr.c->feedback->f1[0] = f.x();
    cr.c->feedback->f1[1] = f.y();
    cr.c->feedback->f1[2] = f.z();
  }
}

/// One step of one island: its hinge and contact rows, the LCP, the contact forces, integration.
void step_island(Island& isl, const FastParams& prm, double world_cfm, double world_erp) {
  Rows& rows = t_rows;
  IslandScratch& sc = t_island;
  const auto [m, cols] = hinge_rows_of(isl, rows, prm, world_cfm);
  const bool with_soles = prm.leg_compliance && prm.joint_sag && world_cfm > 0;
  sc.soles.clear();
  if (with_soles) t_soles.reset(m);
  sc.crow.clear();
  for (FastContact* fc : isl.contacts) {
    const ContactRows cr = contact_rows(fc, isl, rows, prm, world_cfm, world_erp);
    const FastBodyRef* r1 = ref_of(fc->b1);
    if (with_soles && cr.work[0] != nullptr && cr.work[1] == nullptr && r1->index > 0) {
      const int so = sole_of(sc.soles, *cr.work[0], r1->index);
      for (int q = 0; q < cr.count; ++q) {
        t_soles.of_row[static_cast<std::size_t>(cr.first + q)] = so;
        t_soles.dir[static_cast<std::size_t>(cr.first + q)] = cr.dir[q];
      }
    }
    sc.crow.push_back(cr);
  }
  solve_island(isl, rows, m, cols, prm, sc);
  apply_contact_forces(sc.crow, sc.lambda);
  for (Work* w : isl.works) {
    w->qd = sc.qd.segment(w->offset, w->dof);
    fast::integrate(*w, prm);
  }
}

int find_root(std::vector<int>& up, int i) {
  while (up[static_cast<std::size_t>(i)] != i) i = up[static_cast<std::size_t>(i)] = up[static_cast<std::size_t>(up[static_cast<std::size_t>(i)])];
  return i;
}

}  // namespace

void fast_step(const FastParams& prm, const std::vector<FastTree*>& trees, std::vector<FastContact>& contacts) {
  const std::size_t nt = trees.size();
  if (t_works.size() < nt) t_works.resize(nt);
  StepScratch& sc = t_scratch;
  std::vector<char>& touched = sc.touched;
  touched.assign(nt, 0);
  auto tree_index = [&](const FastBodyRef* r) -> int {
    if (r == nullptr) return -1;
    for (std::size_t i = 0; i < nt; ++i)
      if (trees[i] == r->tree) return static_cast<int>(i);
    return -1;
  };
  // Contacts: body 1 never static (dJointAttach swaps and reverses the normal).
  std::vector<std::array<int, 2>>& ctree = sc.ctree;
  ctree.resize(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    FastContact& c = contacts[k];
    if (c.b1 == nullptr) {
      std::swap(c.b1, c.b2);
      for (int i = 0; i < 3; ++i) c.geom.normal[i] = -c.geom.normal[i];
    }
    ctree[k] = {tree_index(ref_of(c.b1)), tree_index(ref_of(c.b2))};
    for (int t : ctree[k])
      if (t >= 0) touched[static_cast<std::size_t>(t)] = 1;
  }
  // Auto-disable (before stepping, with the velocities of the last step).
  std::vector<char>& awake = sc.awake;
  awake.assign(nt, 0);
  for (std::size_t ti = 0; ti < nt; ++ti) {
    FastTree& t = *trees[ti];
    const bool has_joints = t.bodies.size() > 1 || touched[ti] != 0;
    for (std::size_t i = 0; i < t.bodies.size(); ++i) {
      dBodyID b = t.bodies[i];
      if (dBodyIsEnabled(b) == 0) continue;
      if (t.disabled_by_us[i] != 0) {  // woken from outside (dBodyEnable resets the countdown)
        t.disabled_by_us[i] = 0;
        t.steps_left[i] = t.idle_steps;
      }
      if (dBodyGetAutoDisableFlag(b) == 0 || !has_joints) {
        awake[ti] = 1;
        continue;
      }
      const bool idle = v3(dBodyGetLinearVel(b)).squaredNorm() <= t.lin_threshold_sq &&
                        v3(dBodyGetAngularVel(b)).squaredNorm() <= t.ang_threshold_sq;
      t.steps_left[i] = idle ? t.steps_left[i] - 1 : t.idle_steps;
      if (t.steps_left[i] > 0) awake[ti] = 1;
    }
  }
  // Islands: trees joined by contacts; an island is stepped if any of its trees is awake.
  std::vector<int>& up = sc.up;
  up.resize(nt);
  std::iota(up.begin(), up.end(), 0);
  for (const auto& ct : ctree)
    if (ct[0] >= 0 && ct[1] >= 0) up[static_cast<std::size_t>(find_root(up, ct[0]))] = find_root(up, ct[1]);
  std::vector<char>& island_awake = sc.island_awake;
  island_awake.assign(nt, 0);
  for (std::size_t ti = 0; ti < nt; ++ti)
    if (awake[ti] != 0) island_awake[static_cast<std::size_t>(find_root(up, static_cast<int>(ti)))] = 1;
  std::vector<Island>& islands = sc.islands;
  sc.count = 0;
  std::vector<int>& island_of = sc.island_of;
  island_of.assign(nt, -1);
  for (std::size_t ti = 0; ti < nt; ++ti) {
    FastTree& t = *trees[ti];
    const auto root = static_cast<std::size_t>(find_root(up, static_cast<int>(ti)));
    if (island_awake[root] == 0) {
      for (std::size_t i = 0; i < t.bodies.size(); ++i) {
        dBodySetLinearVel(t.bodies[i], 0, 0, 0);
        dBodySetAngularVel(t.bodies[i], 0, 0, 0);
        dBodyDisable(t.bodies[i]);
        t.disabled_by_us[i] = 1;
      }
      t.warm = false;  // velocities zeroed here: read them back on waking
      continue;
    }
    for (std::size_t i = 0; i < t.bodies.size(); ++i) {
      if (dBodyIsEnabled(t.bodies[i]) == 0) {
        dBodyEnable(t.bodies[i]);  // island auto-enable; our countdown is kept, as ODE keeps its own
      }
      t.disabled_by_us[i] = 0;
    }
    if (island_of[root] < 0) {
      island_of[root] = static_cast<int>(sc.count++);
      if (islands.size() < sc.count) islands.emplace_back();
      islands[sc.count - 1].works.clear();
      islands[sc.count - 1].contacts.clear();
    }
    Work& w = t_works[ti];
    w.tree = &t;
    fast::prepare(w, prm);
    islands[static_cast<std::size_t>(island_of[root])].works.push_back(&w);
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const int t = ctree[k][0] >= 0 ? ctree[k][0] : ctree[k][1];
    if (t < 0) continue;
    const int isl = island_of[static_cast<std::size_t>(find_root(up, t))];
    if (isl >= 0) islands[static_cast<std::size_t>(isl)].contacts.push_back(&contacts[k]);
  }
  for (std::size_t i = 0; i < sc.count; ++i) step_island(islands[i], prm, prm.world_cfm, prm.world_erp);
}

}  // namespace gaitswarm::sim::detail

#include "controller/robot_model.h"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <vector>

#include "robot/limits.h"

#ifndef DAVIL_MODELS_DIR
#define DAVIL_MODELS_DIR "models"
#endif

namespace davil {

namespace {

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

KDL::RigidBodyInertia to_kdl(const urdf::InertialSharedPtr& in) {
  if (!in) return KDL::RigidBodyInertia::Zero();
  KDL::RigidBodyInertia at_com(in->mass, KDL::Vector::Zero(),
                               KDL::RotationalInertia(in->ixx, in->iyy, in->izz, in->ixy, in->ixz, in->iyz));
  return to_kdl(in->origin) * at_com;
}

// Pose of a joint's child frame in its parent frame at joint value v.
KDL::Frame joint_frame(const urdf::Joint& j, double v) {
  KDL::Frame o = to_kdl(j.parent_to_joint_origin_transform);
  KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
  switch (j.type) {
    case urdf::Joint::PRISMATIC: return o * KDL::Frame(axis * v);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: return o * KDL::Frame(KDL::Rotation::Rot(axis, v));
    default: return o;
  }
}

Eigen::Isometry3d to_eigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    t.translation()[r] = f.p[r];
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
  }
  return t;
}

// A link hanging off the chain (a finger), lumped into the chain link it is attached to.
struct OffChainLink {
  urdf::JointConstSharedPtr joint;
  KDL::RigidBodyInertia inertia;  // in the off-chain link's own frame
};

}  // namespace

struct RobotModel::Impl {
  KDL::Chain chain;
  std::vector<std::string> segment_links;
  ArmLimits limits;
  Eigen::Isometry3d base;
  Eigen::Matrix3d R;
  int lump_segment = -1;               // chain segment that carries the fingers
  KDL::RigidBodyInertia lump_base;     // its own inertia, fingers excluded
  std::vector<OffChainLink> off_chain;
  double lumped_width = std::nan("");
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::unique_ptr<KDL::ChainJntToJacDotSolver> jacdot;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainIdSolver_RNE> rne;
  // Buffers reused by compute().
  KDL::JntArray q{7}, qd{7}, qdd{7}, tau{7};
  KDL::JntArrayVel qv{7};  // q and qd again for JntToJacDot (a temporary would allocate)
  KDL::JntSpaceInertiaMatrix M{7};
  KDL::Jacobian J{7};
  KDL::Wrenches wrenches;
  KDL::Frame frame;
  KDL::Twist twist;

  void set_fingers(double width) {
    if (lump_segment < 0 || width == lumped_width) return;
    KDL::RigidBodyInertia I = lump_base;
    for (const auto& o : off_chain) {
      double v = o.joint->type == urdf::Joint::PRISMATIC ? width / 2 : 0.0;
      I = I + joint_frame(*o.joint, v) * o.inertia;
    }
    chain.segments[lump_segment].setInertia(I);
    lumped_width = width;
  }

  void load(const Vector7d& qv, const Vector7d& qdv) {
    for (int i = 0; i < 7; ++i) {
      q(i) = qv[i];
      qd(i) = qdv[i];
      this->qv.q(i) = qv[i];
      this->qv.qdot(i) = qdv[i];
    }
  }
};

RobotModel::RobotModel(const std::string& urdf_path, const Eigen::Isometry3d& base_in_world,
                       const std::string& base_link, const std::string& tip_link)
    : impl_(std::make_unique<Impl>()) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error("cannot read URDF '" + urdf_path + "' (missing or malformed)");
  urdf::LinkConstSharedPtr tip = model->getLink(tip_link);
  if (!tip) throw std::runtime_error("URDF '" + urdf_path + "' has no link '" + tip_link + "'");
  if (!model->getLink(base_link)) throw std::runtime_error("URDF '" + urdf_path + "' has no link '" + base_link + "'");

  // Walk from the tip up to the base, then build the chain base -> tip.
  std::vector<urdf::LinkConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr l = tip; l && l->name != base_link; l = l->getParent()) {
    if (!l->getParent()) throw std::runtime_error("link '" + tip_link + "' is not below '" + base_link + "'");
    path.insert(path.begin(), l);
  }
  std::set<std::string> on_chain{base_link};
  for (auto& l : path) on_chain.insert(l->name);

  Impl& m = *impl_;
  int n_joints = 0;
  for (size_t s = 0; s < path.size(); ++s) {
    const urdf::Link& link = *path[s];
    const urdf::Joint& j = *link.parent_joint;
    KDL::Frame origin = to_kdl(j.parent_to_joint_origin_transform);
    KDL::Vector axis = origin.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    KDL::Joint kj(j.name, KDL::Joint::None);
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      kj = KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
      if (n_joints >= 7) throw std::runtime_error("URDF chain has more than 7 joints");
      if (!j.limits) throw std::runtime_error("joint '" + j.name + "' has no <limit>");
      m.limits.q_min[n_joints] = j.limits->lower;
      m.limits.q_max[n_joints] = j.limits->upper;
      m.limits.qd_max[n_joints] = j.limits->velocity;
      m.limits.tau_max[n_joints] = j.limits->effort;
      ++n_joints;
    } else if (j.type != urdf::Joint::FIXED) {
      throw std::runtime_error("joint '" + j.name + "' on the arm chain is neither revolute nor fixed");
    }
    KDL::RigidBodyInertia I = to_kdl(link.inertial);
    // Children that are not on the chain are lumped into this segment.
    for (const auto& cj : link.child_joints) {
      if (on_chain.count(cj->child_link_name)) continue;
      urdf::LinkConstSharedPtr child = model->getLink(cj->child_link_name);
      if (!child->child_joints.empty())
        throw std::runtime_error("off-chain link '" + child->name + "' has children: not supported");
      m.off_chain.push_back({cj, to_kdl(child->inertial)});
      if (m.lump_segment >= 0 && m.lump_segment != int(s))
        throw std::runtime_error("off-chain links on more than one chain link: not supported");
      m.lump_segment = int(s);
    }
    if (m.lump_segment == int(s)) m.lump_base = I;
    m.chain.addSegment(KDL::Segment(link.name, kj, origin, I));
    m.segment_links.push_back(link.name);
  }
  if (n_joints != 7) throw std::runtime_error("URDF chain '" + base_link + "' -> '" + tip_link + "' does not have 7 joints");

  m.base = base_in_world;
  m.R = base_in_world.linear();
  Eigen::Vector3d g_base = m.R.transpose() * Eigen::Vector3d(0, 0, -kGravity);
  KDL::Vector g(g_base.x(), g_base.y(), g_base.z());
  m.set_fingers(0.0);
  m.fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(m.chain);
  m.jac = std::make_unique<KDL::ChainJntToJacSolver>(m.chain);
  m.jacdot = std::make_unique<KDL::ChainJntToJacDotSolver>(m.chain);
  m.dyn = std::make_unique<KDL::ChainDynParam>(m.chain, g);
  m.rne = std::make_unique<KDL::ChainIdSolver_RNE>(m.chain, g);
  m.wrenches.assign(m.chain.getNrOfSegments(), KDL::Wrench::Zero());
}

RobotModel::~RobotModel() = default;
RobotModel::RobotModel(RobotModel&&) noexcept = default;
RobotModel& RobotModel::operator=(RobotModel&&) noexcept = default;

const ArmLimits& RobotModel::limits() const { return impl_->limits; }
const Eigen::Isometry3d& RobotModel::base() const { return impl_->base; }

Eigen::Isometry3d RobotModel::tool_pose(const Vector7d& q) const {
  Impl& m = *impl_;
  m.load(q, Vector7d::Zero());
  m.fk->JntToCart(m.q, m.frame);
  return m.base * to_eigen(m.frame);
}

Eigen::Isometry3d RobotModel::link_pose(const Vector7d& q, const std::string& link) const {
  Impl& m = *impl_;
  for (size_t s = 0; s < m.segment_links.size(); ++s) {
    if (m.segment_links[s] != link) continue;
    m.load(q, Vector7d::Zero());
    m.fk->JntToCart(m.q, m.frame, int(s) + 1);
    return m.base * to_eigen(m.frame);
  }
  throw std::invalid_argument("link '" + link + "' is not on the arm chain");
}

Vector7d RobotModel::gravity(const Vector7d& q, double finger_width) const {
  Impl& m = *impl_;
  m.set_fingers(finger_width);
  m.load(q, Vector7d::Zero());
  m.dyn->JntToGravity(m.q, m.tau);
  Vector7d g;
  for (int i = 0; i < 7; ++i) g[i] = m.tau(i);
  return g;
}

Vector7d RobotModel::bias(const Vector7d& q, const Vector7d& qd, double finger_width) const {
  Impl& m = *impl_;
  m.set_fingers(finger_width);
  m.load(q, qd);
  m.rne->CartToJnt(m.q, m.qd, m.qdd, m.wrenches, m.tau);
  Vector7d h;
  for (int i = 0; i < 7; ++i) h[i] = m.tau(i);
  return h;
}

void RobotModel::compute(const Vector7d& q, const Vector7d& qd, double finger_width, ArmDynamics* out) const {
  Impl& m = *impl_;
  m.set_fingers(finger_width);
  m.load(q, qd);
  m.fk->JntToCart(m.q, m.frame);
  out->tool = m.base * to_eigen(m.frame);

  m.jac->JntToJac(m.q, m.J);
  for (int c = 0; c < 7; ++c) {
    Eigen::Vector3d v(m.J(0, c), m.J(1, c), m.J(2, c)), w(m.J(3, c), m.J(4, c), m.J(5, c));
    out->J.block<3, 1>(0, c) = m.R * v;
    out->J.block<3, 1>(3, c) = m.R * w;
  }
  m.jacdot->JntToJacDot(m.qv, m.twist);
  out->Jdqd.head<3>() = m.R * Eigen::Vector3d(m.twist.vel.x(), m.twist.vel.y(), m.twist.vel.z());
  out->Jdqd.tail<3>() = m.R * Eigen::Vector3d(m.twist.rot.x(), m.twist.rot.y(), m.twist.rot.z());

  m.dyn->JntToMass(m.q, m.M);
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 7; ++c) out->M(r, c) = m.M(r, c) + (r == c ? kArmature : 0.0);
  // h = C qd + g in one Newton-Euler pass with zero acceleration and no external wrench.
  m.rne->CartToJnt(m.q, m.qd, m.qdd, m.wrenches, m.tau);
  for (int i = 0; i < 7; ++i) out->h[i] = m.tau(i);
}

Eigen::Isometry3d default_base(int arm) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.0, arm == 0 ? 0.45 : -0.45, 0.0);
  return t;
}

std::string default_urdf_path() {
  const char* env = std::getenv("DAVIL_MODELS_DIR");
  return std::string(env && *env ? env : DAVIL_MODELS_DIR) + "/panda.urdf";
}

}  // namespace davil

// KDL chain from the RobotDescription, mirroring what kdl_parser does from a URDF: one segment
// per joint, the joint at the joint origin with its axis in the parent frame, the segment tip at
// the child link frame.
#include "agarre/sim/arm_kinematics.hpp"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <Eigen/SVD>
#include <algorithm>

namespace agarre::sim {
namespace {

KDL::Frame to_kdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

Eigen::Isometry3d from_kdl(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    t.translation()(i) = f.p(i);
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = f.M(i, j);
  }
  return t;
}

}  // namespace

struct ArmKinematics::Impl {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::vector<std::string> names;
  Eigen::VectorXd lower, upper, velocity, effort;
  mutable KDL::JntArray q_kdl;
  mutable KDL::Jacobian j_kdl;
};

std::optional<ArmKinematics> ArmKinematics::create(const RobotDescription& robot, const std::string& base_link,
                                                   const std::string& tip_link, std::string* error) {
  std::string path_error;
  const std::vector<int> path = robot.joint_path(base_link, tip_link, &path_error);
  if (path.empty() && base_link != tip_link) {
    if (error) *error = path_error;
    return std::nullopt;
  }
  auto impl = std::make_unique<Impl>();
  std::vector<double> lower, upper, velocity, effort;
  for (const int index : path) {
    const JointDescription& j = robot.joints[static_cast<std::size_t>(index)];
    const KDL::Frame origin = to_kdl(j.origin);
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    KDL::Joint joint(j.name, KDL::Joint::None);
    if (j.type == JointType::revolute) joint = KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
    if (j.type == JointType::prismatic) joint = KDL::Joint(j.name, origin.p, axis, KDL::Joint::TransAxis);
    impl->chain.addSegment(KDL::Segment(robot.links[static_cast<std::size_t>(j.child_link)].name, joint, origin));
    if (j.type == JointType::fixed) continue;
    impl->names.push_back(j.name);
    lower.push_back(j.lower);
    upper.push_back(j.upper);
    velocity.push_back(j.velocity_limit);
    effort.push_back(j.effort_limit);
  }
  const auto to_vector = [](const std::vector<double>& v) {
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  impl->lower = to_vector(lower);
  impl->upper = to_vector(upper);
  impl->velocity = to_vector(velocity);
  impl->effort = to_vector(effort);
  impl->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(impl->chain);
  impl->jac = std::make_unique<KDL::ChainJntToJacSolver>(impl->chain);
  impl->q_kdl.resize(impl->chain.getNrOfJoints());
  impl->j_kdl.resize(impl->chain.getNrOfJoints());
  return ArmKinematics(std::move(impl));
}

ArmKinematics::ArmKinematics(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ArmKinematics::ArmKinematics(ArmKinematics&&) noexcept = default;
ArmKinematics& ArmKinematics::operator=(ArmKinematics&&) noexcept = default;
ArmKinematics::~ArmKinematics() = default;

int ArmKinematics::joint_count() const { return static_cast<int>(impl_->names.size()); }
const std::vector<std::string>& ArmKinematics::joint_names() const { return impl_->names; }
const Eigen::VectorXd& ArmKinematics::lower_limits() const { return impl_->lower; }
const Eigen::VectorXd& ArmKinematics::upper_limits() const { return impl_->upper; }
const Eigen::VectorXd& ArmKinematics::velocity_limits() const { return impl_->velocity; }
const Eigen::VectorXd& ArmKinematics::effort_limits() const { return impl_->effort; }

Eigen::Isometry3d ArmKinematics::forward(const Eigen::VectorXd& q) const {
  impl_->q_kdl.data = q;
  KDL::Frame tip;
  impl_->fk->JntToCart(impl_->q_kdl, tip);
  return from_kdl(tip);
}

Jacobian ArmKinematics::jacobian(const Eigen::VectorXd& q) const {
  impl_->q_kdl.data = q;
  impl_->jac->JntToJac(impl_->q_kdl, impl_->j_kdl);
  return impl_->j_kdl.data;  // KDL's rows are [v; ω] with the reference point at the tip
}

bool ArmKinematics::inverse(const Eigen::Isometry3d& target_in_base, Eigen::VectorXd* q, int max_iterations) const {
  constexpr double kDamping2 = 1e-4;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::Matrix<double, 6, 1> e = pose_error(target_in_base, forward(*q));
    if (e.head<3>().norm() < 1e-6 && e.tail<3>().norm() < 1e-6) return true;
    const Jacobian j = jacobian(*q);
    const Eigen::MatrixXd jjt = j * j.transpose() + kDamping2 * Eigen::MatrixXd::Identity(6, 6);
    Eigen::VectorXd step = j.transpose() * jjt.ldlt().solve(e);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.3) step *= 0.3 / largest;  // stay in the region where the linearisation holds
    *q = (*q + step).cwiseMax(impl_->lower).cwiseMin(impl_->upper);
  }
  return false;
}

Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& target, const Eigen::Isometry3d& pose) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - pose.translation();
  const Eigen::AngleAxisd rotation(target.linear() * pose.linear().transpose());
  e.tail<3>() = rotation.angle() * rotation.axis();
  return e;
}

}  // namespace agarre::sim

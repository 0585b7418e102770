#include "gpgstack/game/dynamics.hpp"

#include <gtest/gtest.h>

namespace gpgstack::game {
namespace {

TEST(Dynamics, BicycleRk4MatchesTheHandComputedStep) {
  // The reference's check value: red from [3, 3, 0, 5] with u = [1, −0.1], Ts = 0.2.
  const DynamicsParameters p{.lr = 2, .lf = 2, .friction = 0};
  const Eigen::Vector4d x(3, 3, 0, 5);
  const double u[2] = {1.0, -0.1};
  const Eigen::Vector4d next = rk4_step<double>(DynamicsModel::KinematicBicycle, p, 0.2, x, u);
  EXPECT_NEAR(next[0], 4.017955, 5e-7);
  EXPECT_NEAR(next[1], 2.935884, 5e-7);
  EXPECT_NEAR(next[2], -0.025553, 5e-7);
  EXPECT_NEAR(next[3], 5.2, 1e-12);
}

TEST(Dynamics, DoubleIntegratorRk4IsExact) {
  const DynamicsParameters p;
  const Eigen::Vector4d x(0, 0, 0, 5);
  const double a = -1.5, ts = 0.2;
  const Eigen::Vector4d next = rk4_step<double>(DynamicsModel::DoubleIntegrator, p, ts, x, &a);
  EXPECT_NEAR(next[0], ts * 5 + 0.5 * ts * ts * a, 1e-14);
  EXPECT_EQ(next[1], 0.0);
  EXPECT_EQ(next[2], 0.0);
  EXPECT_NEAR(next[3], 5 + ts * a, 1e-14);
}

TEST(Dynamics, FrictionSlowsTheVehicleExponentially) {
  // v̇ = −μv with a = 0: RK4 reproduces exp(−μ·Ts) to fourth order.
  const DynamicsParameters p{.friction = 0.5};
  const Eigen::Vector4d x(0, 0, 0, 10);
  const double a = 0;
  const Eigen::Vector4d next = rk4_step<double>(DynamicsModel::DoubleIntegrator, p, 0.2, x, &a);
  EXPECT_NEAR(next[3], 10 * std::exp(-0.1), 1e-6);
}

TEST(Dynamics, ConstantVelocityAndStationaryObstacles) {
  const DynamicsParameters p;
  const Eigen::Vector4d x(7, 0, 0.3, 5);
  const Eigen::Vector4d cv = rk4_step<double>(DynamicsModel::ConstantVelocity, p, 0.2, x, nullptr);
  EXPECT_NEAR(cv[0], 7 + std::cos(0.3), 1e-14);
  EXPECT_NEAR(cv[1], std::sin(0.3), 1e-14);
  EXPECT_EQ(cv[3], 5.0);
  const Eigen::Vector4d st = rk4_step<double>(DynamicsModel::Stationary, p, 0.2, x, nullptr);
  EXPECT_EQ(st, x);
}

TEST(Dynamics, LinearizedStepMatchesFiniteDifferences) {
  const DynamicsParameters p{.lr = 1.5, .lf = 2.5, .friction = 0.1};
  const Eigen::Vector4d x(1, 2, 0.4, 6);
  const double u[2] = {0.7, 0.2};
  const LinearizedStep step = linearized_rk4_step(DynamicsModel::KinematicBicycle, p, 0.2, x, u);
  EXPECT_EQ(step.next, rk4_step<double>(DynamicsModel::KinematicBicycle, p, 0.2, x, u));
  const double h = 1e-6;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector4d xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const Eigen::Vector4d fd = (rk4_step<double>(DynamicsModel::KinematicBicycle, p, 0.2, xp, u) -
                                rk4_step<double>(DynamicsModel::KinematicBicycle, p, 0.2, xm, u)) /
                               (2 * h);
    EXPECT_LT((fd - step.A.col(i)).norm(), 1e-8) << "A column " << i;
  }
  for (int i = 0; i < 2; ++i) {
    double up[2] = {u[0], u[1]}, um[2] = {u[0], u[1]};
    up[i] += h;
    um[i] -= h;
    const Eigen::Vector4d fd = (rk4_step<double>(DynamicsModel::KinematicBicycle, p, 0.2, x, up) -
                                rk4_step<double>(DynamicsModel::KinematicBicycle, p, 0.2, x, um)) /
                               (2 * h);
    EXPECT_LT((fd - step.B.col(i)).norm(), 1e-8) << "B column " << i;
  }
}

TEST(Dynamics, ModelNamesRoundTripAndUnknownNamesAreRejected) {
  for (DynamicsModel m : {DynamicsModel::KinematicBicycle, DynamicsModel::DoubleIntegrator,
                          DynamicsModel::ConstantVelocity, DynamicsModel::Stationary})
    EXPECT_EQ(parse_dynamics_model(to_string(m)), m);
  EXPECT_EQ(input_size(DynamicsModel::KinematicBicycle), 2);
  EXPECT_EQ(input_size(DynamicsModel::DoubleIntegrator), 1);
  EXPECT_THROW(parse_dynamics_model("unicycle"), std::invalid_argument);
}

}  // namespace
}  // namespace gpgstack::game

namespace gpgstack::game {
namespace {

// The adjoint through RK4 must equal Aᵀλ and Bᵀλ of the exact linearization.
TEST(Dynamics, Rk4VectorJacobianProductMatchesTheLinearization) {
  const DynamicsParameters p{.lr = 1.5, .lf = 2.5, .friction = 0.1};
  const Eigen::Vector4d x(1, 2, 0.4, 6), lambda(0.3, -1.2, 2.0, 0.7);
  const double u[2] = {0.7, 0.2};
  for (DynamicsModel m : {DynamicsModel::KinematicBicycle, DynamicsModel::DoubleIntegrator,
                          DynamicsModel::ConstantVelocity, DynamicsModel::Stationary}) {
    const LinearizedStep step = linearized_rk4_step(m, p, 0.2, x, u);
    State<double> x_bar;
    double u_bar[2] = {0, 0};
    rk4_vjp<double>(m, p, 0.2, x, u, lambda, x_bar, u_bar);
    EXPECT_LT((x_bar - step.A.transpose() * lambda).norm(), 1e-13) << to_string(m);
    const Eigen::Vector2d bt = step.B.transpose() * lambda;
    EXPECT_NEAR(u_bar[0], bt[0], 1e-13) << to_string(m);
    EXPECT_NEAR(u_bar[1], bt[1], 1e-13) << to_string(m);
  }
}

}  // namespace
}  // namespace gpgstack::game
